#include "eyeplant/experiments/stimulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "eyeplant/analysis/regression.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

namespace {
struct Response {
  Vec3 start;
  double delta_rx = 0.0;          // over the elicited movement
  double peak_torsional_w = 0.0;  // rad/s, signed, at the peak horizontal speed
  double axis_tilt = 0.0;         // w_x / w_z there: the tangent of the velocity axis's tilt out of the frontal plane
  double delta_az_deg = 0.0;
};

Response stimulate(const PretensionSolver& pre, const PhysicsRun& run, const Vec3& r, int muscle,
                   const StimulationOptions& o, std::ostream& csv, const std::string& tag) {
  const Vec6 hold = pre.solve(r).u;
  const double sigma = o.fwhm_ms / 2.355;
  std::vector<Vec6> u(o.run_ms, hold);
  for (int t = 0; t < o.run_ms; ++t)
    u[t](muscle) += o.amplitude_rad * std::exp(-0.5 * std::pow((t - o.t0_ms) / sigma, 2));
  const Trajectory tr = run(r, u);
  if (!tr.ok())
    throw std::runtime_error("the " + tag + " stimulation run from r = [" + std::to_string(r.y()) + ", " +
                             std::to_string(r.z()) + "] stopped: " + tr.message);
  const auto& s = tr.samples;
  const int on = std::max(0, static_cast<int>(std::lround(o.t0_ms - 3 * sigma)));
  std::size_t peak = on;
  for (std::size_t k = on; k < s.size(); ++k)
    if (std::abs(s[k].omega.z()) > std::abs(s[peak].omega.z())) peak = k;
  std::size_t end = peak;
  while (end + 1 < s.size() && std::abs(s[end].omega.z()) >= 0.1 * std::abs(s[peak].omega.z())) ++end;
  Response out;
  out.start = r;
  out.delta_rx = s[end].r.x() - s[on].r.x();  // the integral of dr_x/dt over [on, end]
  out.peak_torsional_w = s[peak].omega.x();
  out.axis_tilt = s[peak].omega.z() != 0.0 ? s[peak].omega.x() / s[peak].omega.z() : 0.0;
  out.delta_az_deg = azimuth_deg(s[end].r) - azimuth_deg(s[on].r);
  for (std::size_t k = 0; k < s.size(); ++k)
    csv << tag << "," << s[k].t_ms << "," << r.y() << "," << r.z() << "," << s[k].r.x() << "," << s[k].r.y() << ","
        << s[k].r.z() << "," << s[k].omega.x() << "," << s[k].omega.y() << "," << s[k].omega.z() << "\n";
  return out;
}

// The runs' samples, written whole at the end (common/atomic_file.hpp).
std::ostringstream csv_with_header() {
  std::ostringstream f;
  f << "muscle,t_ms,start_r_y,start_r_z,r_x,r_y,r_z,w_x,w_y,w_z\n";
  return f;
}

void write_csv(const std::filesystem::path& dir, const std::string& name, const std::ostringstream& csv) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / name, csv.view());
}

std::vector<Vec3> elevations() {
  std::vector<Vec3> r;
  for (int el = -30; el <= 30; el += 5) r.push_back(rvec_from_az_el_deg(0.0, el));
  return r;
}
}  // namespace

PhysicsRun local_physics(const PlantModel& model) {
  return [&model](const Vec3& start, const std::vector<Vec6>& u) {
    auto integrator = make_integrator(model);
    return simulate(*integrator, PlantState::at_rest(start), u);
  };
}

StimulationLrMrResult stimulation_lr_mr(const PretensionSolver& pre, const PhysicsRun& run,
                                        const std::filesystem::path& dir, const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  StimulationLrMrResult out;
  for (int muscle : {LR, MR}) {
    StimulationLrMrResult::Muscle& m = muscle == LR ? out.lr : out.mr;
    std::vector<double> horizontal;
    for (const Vec3& r : elevations()) {
      const Response x = stimulate(pre, run, r, muscle, o, csv, std::string(kCableNames[muscle]));
      m.start_ry.push_back(r.y());
      m.delta_rx.push_back(x.delta_rx);
      horizontal.push_back(x.delta_az_deg);
    }
    m.delta_rx_vs_ry = fit_line(m.start_ry, m.delta_rx);
    m.horizontal_movement_deg_at_primary = horizontal[m.start_ry.size() / 2];
  }
  write_csv(dir, "stimulation.csv", csv);
  return out;
}

StimulationSoResult stimulation_so(const PretensionSolver& pre, const PhysicsRun& run, const std::filesystem::path& dir,
                                   const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  StimulationSoResult out;
  for (int i = 0; i < 10; ++i) {
    const Vec3 r = rvec_from_az_el_deg(-22.5 + 5.0 * i, 0.0);
    // the SO's own torsion needs no horizontal movement: take Delta r_x over the pulse and its return
    const Response x = stimulate(pre, run, r, SO, o, csv, "SO");
    out.start_rz.push_back(r.z());
    out.delta_rx.push_back(x.delta_rx);
  }
  out.delta_rx_vs_rz = fit_line(out.start_rz, out.delta_rx);
  write_csv(dir, "stimulation.csv", csv);
  return out;
}

HalfAngleResult half_angle(const PretensionSolver& pre, const PhysicsRun& run, const std::filesystem::path& dir,
                           const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  HalfAngleResult out;
  for (int muscle : {LR, MR}) {
    HalfAngleResult::Muscle& m = muscle == LR ? out.lr : out.mr;
    for (const Vec3& r : elevations()) {
      const Response x = stimulate(pre, run, r, muscle, o, csv, std::string(kCableNames[muscle]));
      m.start_ry.push_back(r.y());
      m.peak_wx.push_back(x.peak_torsional_w);
      m.axis_tilt.push_back(x.axis_tilt);
    }
    // the half-angle rule (Listing's law for a movement from an elevated position): tan(tilt) = w_x / w_z = r_y,
    // the velocity axis tilted by half the elevation, slope 1; an axis fixed in the head: slope 0
    m.peak_wx_vs_ry = fit_line(m.start_ry, m.peak_wx);
    m.axis_tilt_vs_ry = fit_line(m.start_ry, m.axis_tilt);
  }
  write_csv(dir, "half_angle.csv", csv);
  return out;
}

namespace {
// A row of a fit beside the seeds' figure.
SeedComparison row(const std::string& what, double ours, double seeds) { return {what, ours, seeds, "", "", ""}; }
}  // namespace

std::vector<SeedComparison> compare_stimulation_with_seeds(const StimulationLrMrResult& j) {
  return {row("LR: slope of delta r_x on r_y (001 Fig. 15)", j.lr.delta_rx_vs_ry.b, 0.16),
          row("LR: r^2", j.lr.delta_rx_vs_ry.r2, 0.995),
          row("MR: slope of delta r_x on r_y", j.mr.delta_rx_vs_ry.b, -0.23),
          row("MR: r^2", j.mr.delta_rx_vs_ry.r2, 0.995)};
}

std::vector<SeedComparison> compare_stimulation_with_seeds(const StimulationSoResult& j) {
  return {row("SO: intercept of delta r_x on r_z (002 Fig. S8)", j.delta_rx_vs_rz.a, -0.04),
          row("SO: slope", j.delta_rx_vs_rz.b, 0.15), row("SO: r^2", j.delta_rx_vs_rz.r2, 0.992)};
}

std::vector<SeedComparison> compare_stimulation_with_seeds(const HalfAngleResult& j) {
  // the MR pulse moves the eye the way the seeds' leftward saccades go
  return {row("MR pulse: slope of peak w_x on r_y (002 Fig. S10, leftward)", j.mr.peak_wx_vs_ry.b, 3.416),
          row("LR pulse: slope of peak w_x on r_y (rightward)", j.lr.peak_wx_vs_ry.b, -7.626),
          row("MR pulse: slope of w_x/w_z on r_y (the rule, not the seeds: 1)", j.mr.axis_tilt_vs_ry.b, 1.0),
          row("LR pulse: slope of w_x/w_z on r_y (the rule: 1)", j.lr.axis_tilt_vs_ry.b, 1.0)};
}

}  // namespace eyeplant
