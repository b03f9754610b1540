#include "experiments/stimulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/regression.hpp"
#include "common/atomic_file.hpp"
#include "integrate/integrator.hpp"
#include "report/experiment_figures.hpp"
#include "sim/simulation.hpp"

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

nlohmann::json fit_json(const LineFit& f) { return {{"intercept", f.a}, {"slope", f.b}, {"r2", f.r2}, {"n", f.n}}; }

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

nlohmann::json stimulation_lr_mr(const PretensionSolver& pre, const PhysicsRun& run, const std::filesystem::path& dir,
                                 const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  nlohmann::json j;
  for (int muscle : {LR, MR}) {
    std::vector<double> ry, drx, horizontal;
    for (const Vec3& r : elevations()) {
      const Response x = stimulate(pre, run, r, muscle, o, csv, std::string(kCableNames[muscle]));
      ry.push_back(r.y());
      drx.push_back(x.delta_rx);
      horizontal.push_back(x.delta_az_deg);
    }
    j[std::string(kCableNames[muscle])] = {{"delta_rx_vs_ry", fit_json(fit_line(ry, drx))},
                                           {"start_ry", ry},
                                           {"delta_rx", drx},
                                           {"horizontal_movement_deg_at_primary", horizontal[ry.size() / 2]}};
  }
  j["seeds"] = {{"LR_slope", 0.16}, {"MR_slope", -0.23}, {"r2", 0.995}};
  write_csv(dir, "stimulation.csv", csv);
  plot_stimulation_lr_mr(dir / "figures", j, "../stimulation.csv");
  return j;
}

nlohmann::json stimulation_so(const PretensionSolver& pre, const PhysicsRun& run, const std::filesystem::path& dir,
                              const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  std::vector<double> rz, drx;
  for (int i = 0; i < 10; ++i) {
    const Vec3 r = rvec_from_az_el_deg(-22.5 + 5.0 * i, 0.0);
    // the SO's own torsion needs no horizontal movement: take Delta r_x over the pulse and its return
    const Response x = stimulate(pre, run, r, SO, o, csv, "SO");
    rz.push_back(r.z());
    drx.push_back(x.delta_rx);
  }
  const nlohmann::json j = {
      {"SO", {{"delta_rx_vs_rz", fit_json(fit_line(rz, drx))}, {"start_rz", rz}, {"delta_rx", drx}}},
      {"seeds", {{"intercept", -0.04}, {"slope", 0.15}, {"r2", 0.992}}}};
  write_csv(dir, "stimulation.csv", csv);
  plot_stimulation_so(dir / "figures", j);
  return j;
}

nlohmann::json half_angle(const PretensionSolver& pre, const PhysicsRun& run, const std::filesystem::path& dir,
                          const StimulationOptions& o) {
  std::ostringstream csv = csv_with_header();
  nlohmann::json j;
  for (int muscle : {LR, MR}) {
    std::vector<double> ry, wx, tilt;
    for (const Vec3& r : elevations()) {
      const Response x = stimulate(pre, run, r, muscle, o, csv, std::string(kCableNames[muscle]));
      ry.push_back(r.y());
      wx.push_back(x.peak_torsional_w);
      tilt.push_back(x.axis_tilt);
    }
    // the half-angle rule (Listing's law for a movement from an elevated position): tan(tilt) = w_x / w_z = r_y,
    // the velocity axis tilted by half the elevation, slope 1; an axis fixed in the head: slope 0
    j[std::string(kCableNames[muscle])] = {{"peak_wx_vs_ry", fit_json(fit_line(ry, wx))},
                                           {"axis_tilt_vs_ry", fit_json(fit_line(ry, tilt))},
                                           {"start_ry", ry},
                                           {"peak_wx", wx},
                                           {"axis_tilt", tilt}};
  }
  j["seeds"] = {{"rightward", {{"intercept", 0.099}, {"slope", -7.626}}},
                {"leftward", {{"intercept", -0.095}, {"slope", 3.416}}}};
  write_csv(dir, "half_angle.csv", csv);
  plot_half_angle(dir / "figures", j);
  return j;
}

nlohmann::json compare_stimulation_with_seeds(const nlohmann::json& j, const std::string& name) {
  nlohmann::json rows = nlohmann::json::array();
  auto row = [&](const std::string& what, const nlohmann::json& ours, double seeds) {
    rows.push_back({{"property", what},
                    {"ours", ours.get<double>()},
                    {"seeds", seeds},
                    {"gap", ours.get<double>() - seeds},
                    {"unit", ""}});
  };
  if (name == "stimulation-lr-mr") {
    row("LR: slope of delta r_x on r_y (001 Fig. 15)", j["LR"]["delta_rx_vs_ry"]["slope"], 0.16);
    row("LR: r^2", j["LR"]["delta_rx_vs_ry"]["r2"], 0.995);
    row("MR: slope of delta r_x on r_y", j["MR"]["delta_rx_vs_ry"]["slope"], -0.23);
    row("MR: r^2", j["MR"]["delta_rx_vs_ry"]["r2"], 0.995);
  } else if (name == "stimulation-so") {
    row("SO: intercept of delta r_x on r_z (002 Fig. S8)", j["SO"]["delta_rx_vs_rz"]["intercept"], -0.04);
    row("SO: slope", j["SO"]["delta_rx_vs_rz"]["slope"], 0.15);
    row("SO: r^2", j["SO"]["delta_rx_vs_rz"]["r2"], 0.992);
  } else if (name == "half-angle") {  // the MR pulse moves the eye the way the seeds' leftward saccades go
    row("MR pulse: slope of peak w_x on r_y (002 Fig. S10, leftward)", j["MR"]["peak_wx_vs_ry"]["slope"], 3.416);
    row("LR pulse: slope of peak w_x on r_y (rightward)", j["LR"]["peak_wx_vs_ry"]["slope"], -7.626);
    row("MR pulse: slope of w_x/w_z on r_y (the rule, not the seeds: 1)", j["MR"]["axis_tilt_vs_ry"]["slope"], 1.0);
    row("LR pulse: slope of w_x/w_z on r_y (the rule: 1)", j["LR"]["axis_tilt_vs_ry"]["slope"], 1.0);
  }
  return rows;
}

}  // namespace eyeplant
