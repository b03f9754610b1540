#include "experiments/experiment.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/cross_coupling.hpp"
#include "io/csv.hpp"
#include "io/gnuplot.hpp"
#include "io/mat_file.hpp"

namespace eyeplant {

namespace {
SaccadeRecord record_from(const std::string& name, const PlanRequest& req, const PlanResult& r) {
  return {name, req.start, req.goal, r.execution.trajectory.samples, r.commands};
}

SaccadeRecord read_record(const std::filesystem::path& dir, std::size_t index, const std::string& name, const Vec3& goal) {
  SaccadeRecord rec;
  rec.name = name;
  rec.goal = goal;
  const CsvTable t = read_csv((dir / "trajectories" / (std::to_string(index) + ".csv")).string());
  const int u0 = t.column("u_IR");
  for (const auto& row : t.rows) {
    Sample s;
    s.t_ms = row[0];
    s.r = Vec3(row[1], row[2], row[3]);
    s.omega = Vec3(row[4], row[5], row[6]);
    for (int m = 0; m < kCables; ++m) s.tension(m) = row[7 + m];
    if (row[13] != 0.0) s.slack_mask = 1;
    rec.samples.push_back(s);
    if (u0 >= 0) rec.commands.push_back(Eigen::Map<const Vec6>(&row[u0]));
  }
  if (rec.samples.empty()) throw std::runtime_error("the trajectory of saccade " + std::to_string(index) + " in " + dir.string() + " is empty");
  rec.start = rec.samples.front().r;
  return rec;
}
}  // namespace

std::vector<SaccadeRecord> load_records(const std::filesystem::path& dir) {
  std::ifstream in(dir / "saccades.csv");
  if (!in) throw std::runtime_error("no saccades.csv in " + dir.string());
  std::string line;
  std::getline(in, line);
  std::map<std::size_t, SaccadeRecord> by_index;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::string cell;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) c.push_back(cell);
    if (c.size() != 19 || c[2] != "ok") continue;  // failed plans have no trajectory to analyse
    const std::size_t i = std::stoul(c[0]);
    by_index[i] = read_record(dir, i, c[1], rvec_from_az_el_deg(std::stod(c[5]), std::stod(c[6])));
  }
  std::vector<SaccadeRecord> out;
  for (auto& [i, r] : by_index) out.push_back(std::move(r));
  return out;
}

std::vector<SaccadeRecord> run_paradigm(const Planner& planner, const Paradigm& p, const std::filesystem::path& dir,
                                        const ExperimentProgress& progress) {
  return run_paradigm([&](const PlanRequest& req) { return planner.plan(req); }, planner.name(), p, dir, progress);
}

std::vector<SaccadeRecord> run_paradigm(const SaccadeRunner& run, const std::string& source, const Paradigm& p,
                                        const std::filesystem::path& dir, const ExperimentProgress& progress) {
  SaccadeTable table(dir);
  std::vector<SaccadeRecord> records;
  Vec3 start = Vec3::Zero();
  for (std::size_t i = 0; i < p.goals.size(); ++i) {
    if (table.done().count(i)) {  // resumed: read back what the earlier run wrote (failed plans have no trajectory)
      if (std::filesystem::exists(dir / "trajectories" / (std::to_string(i) + ".csv"))) {
        records.push_back(read_record(dir, i, p.goals[i].name, p.goals[i].goal));
        if (p.continuous) start = records.back().samples.back().r;
      }
      if (progress) progress(i, p.goals[i].name, nullptr);
      continue;
    }
    PlanRequest req;
    req.start = p.continuous ? start : Vec3::Zero();
    req.goal = p.goals[i].goal;
    const PlanResult r = run(req);
    table.add(i, p.goals[i].name, req, r, source);
    if (progress) progress(i, p.goals[i].name, &r);
    // a failed plan is recorded and left out of the analyses; in a chain the eye stays where it was
    if (!r.ok()) continue;
    records.push_back(record_from(p.goals[i].name, req, r));
    if (p.continuous) start = r.execution.trajectory.samples.back().r;
  }
  return records;
}

nlohmann::json write_results(const std::filesystem::path& dir, const std::vector<SaccadeRecord>& recs, const std::string& paradigm) {
  nlohmann::json summary = analyze_saccades(recs);
  summary["paradigm"] = paradigm;
  summary["comparison"] = compare_with_seeds(summary, paradigm);
  std::ofstream(dir / "summary.json") << summary.dump(2) << "\n";
  std::vector<std::vector<double>> table;
  for (const SaccadeRecord& r : recs) {
    const SaccadeMeasures x = measure_saccade(r.samples);
    const Vec3 st = r.start, end = r.samples.back().r;
    table.push_back({azimuth_deg(st), elevation_deg(st), azimuth_deg(r.goal), elevation_deg(r.goal), azimuth_deg(end), elevation_deg(end),
                     2.0 * std::atan(end.x()) * kDegPerRad, x.amplitude_deg, x.direction_deg, x.duration_ms, x.peak_velocity_deg_s,
                     x.time_to_peak_ms, x.curvature, x.hv_velocity_correlation});
  }
  write_mat((dir / "results.mat").string(), summary,
            {"start_az_deg", "start_el_deg", "goal_az_deg", "goal_el_deg", "end_az_deg", "end_el_deg", "end_torsion_deg", "amplitude_deg",
             "direction_deg", "duration_ms", "peak_velocity_deg_s", "time_to_peak_ms", "curvature", "hv_velocity_correlation"},
            table);

  const std::filesystem::path fig = dir / "figures";
  std::filesystem::create_directories(fig);
  {  // per-saccade measures and every sample, for the plots
    std::ofstream m(fig / "measures.dat"), s(fig / "samples.dat"), v(fig / "velocity.dat");
    m << "# target_az target_el end_az end_el amplitude duration_ms peak_deg_s curvature direction_deg dh dv peak_h peak_v start_h\n";
    for (const SaccadeRecord& r : recs) {
      const SaccadeMeasures x = measure_saccade(r.samples);
      const Vec3 end = r.samples.back().r;
      m << azimuth_deg(r.goal) << " " << elevation_deg(r.goal) << " " << azimuth_deg(end) << " " << elevation_deg(end) << " "
        << x.amplitude_deg << " " << x.duration_ms << " " << x.peak_velocity_deg_s << " " << x.curvature << " " << x.direction_deg << " "
        << x.dh_deg << " " << x.dv_deg << " " << x.peak_h_deg_s << " " << x.peak_v_deg_s << " " << x.start_h_deg << "\n";
      for (const Sample& p : r.samples) s << p.r.x() << " " << p.r.y() << " " << p.r.z() << "\n";
      for (int k = x.onset - 10; k <= x.offset + 20; ++k)
        if (k >= 0 && k < static_cast<int>(r.samples.size())) v << k - x.onset << " " << r.samples[k].omega.norm() * kDegPerRad << "\n";
      v << "\n";
    }
    std::ofstream c(fig / "commands.dat");
    if (!recs.empty()) {
      const SaccadeRecord& big = *std::max_element(recs.begin(), recs.end(), [](const auto& a, const auto& b) {
        return measure_saccade(a.samples).amplitude_deg < measure_saccade(b.samples).amplitude_deg;
      });
      for (std::size_t k = 0; k < big.commands.size(); ++k) {
        c << k;
        for (int ch = 0; ch < kCables; ++ch) c << " " << big.commands[k](ch) - big.commands.front()(ch);
        c << "\n";
      }
    }
  }
  plot_figure(fig, "endpoints", "set title 'End points (o) and targets (+), deg'\nset xlabel 'azimuth (deg)'\nset ylabel 'elevation (deg)'\nset size ratio -1\n"
                         "plot '@measures.dat' u 1:2 w p pt 1 ps 1.5 t 'target', '' u 3:4 w p pt 6 t 'end point'\n");
  plot_figure(fig, "main_sequence", "set multiplot layout 1,2 title 'Main sequence (velocity threshold 10 % of peak)'\nset xlabel 'amplitude (deg)'\n"
                             "set ylabel 'duration (ms)'\nplot '@measures.dat' u 5:6 w p pt 7 notitle\nset ylabel 'peak velocity (deg/s)'\n"
                             "plot '@measures.dat' u 5:7 w p pt 7 notitle\nunset multiplot\n");
  plot_figure(fig, "listing_plane", "set multiplot layout 1,2 title \"Listing's plane: torsion against vertical and horizontal (rad/2)\"\n"
                             "set xlabel 'r_y'\nset ylabel 'r_x'\nplot '@samples.dat' u 2:1 w d notitle\nset xlabel 'r_z'\n"
                             "plot '@samples.dat' u 3:1 w d notitle\nunset multiplot\n");
  plot_figure(fig, "curvature", "set title 'Curvature C (eq. 10)'\nset xlabel 'C'\nset ylabel 'saccades'\nbin(x)=0.05*floor(x/0.05)+0.025\n"
                         "set boxwidth 0.045\nset style fill solid 0.6\nplot '@measures.dat' u (bin($8)):(1) smooth freq w boxes notitle\n");
  plot_figure(fig, "velocity_profiles", "set title 'Speed profiles from onset'\nset xlabel 'time from onset (ms)'\nset ylabel '|omega| (deg/s)'\n"
                                 "plot '@velocity.dat' u 1:2 w l lc rgb '#60306090' notitle\n");
  {  // eq. 12: component peak velocity over the independent model's, against direction; the cos / sin law of the common source
    const auto& ms = summary["main_sequence"];
    char vpk[256];
    std::snprintf(vpk, sizeof vpk, "V(r) = (%.6g + %.6g * r) / (%.6g + %.6g * r)\n", ms["vpk_times_d_deg"]["k"].get<double>(),
                  ms["vpk_times_d_deg"]["m"].get<double>(), ms["duration_ms"]["e"].get<double>() * 1e-3, ms["duration_ms"]["f"].get<double>() * 1e-3);
    plot_figure(fig, "cross_coupling",
                std::string(vpk) +
                    "set multiplot layout 1,2 title 'Cross-coupling (eq. 12): component peak velocity / Vpk(component)'\nset xlabel 'direction (deg)'\n"
                    "set xrange [-180:180]\nset xtics 90\nset yrange [0:1.4]\nset samples 400\nset key bottom center\n"
                    "set ylabel 'horizontal'\nplot '@measures.dat' u 9:(abs($10) >= 2 && abs(cos($9*pi/180)) > 0.17 ? $12 / V(abs($10)) : 1/0) w p pt 7 ps 0.6 t 'saccades', "
                    "abs(cos(x*pi/180)) w l lw 2 t 'common source, eq. 12 as printed', 1 w l dt 2 lw 2 t 'independent'\n"
                    "set ylabel 'vertical'\nplot '@measures.dat' u 9:(abs($11) >= 2 && abs(sin($9*pi/180)) > 0.17 ? $13 / V(abs($11)) : 1/0) w p pt 7 ps 0.6 t 'saccades', "
                    "abs(sin(x*pi/180)) w l lw 2 t 'common source, eq. 12 as printed', 1 w l dt 2 lw 2 t 'independent'\nunset multiplot\n");
  }
  plot_figure(fig, "by_direction", "set title 'Peak velocity by direction (001 Fig. 11), colour = amplitude (deg)'\nset xlabel 'direction (deg)'\n"
                                   "set ylabel 'peak velocity (deg/s)'\nset xrange [-180:180]\nset xtics 45\nset palette rgb 33,13,10\n"
                                   "plot '@measures.dat' u 9:7:5 w p pt 7 palette notitle\n");
  if (!summary["initial_position"].is_null())  // eq. 16: horizontal saccades of >= 6 deg, start signed against the movement
    plot_figure(fig, "initial_position",
                "set title 'Initial position (eq. 16): horizontal saccades >= 6 deg, colour = amplitude (deg)'\n"
                "set xlabel 'start position, positive away from the movement (deg)'\nset ylabel 'peak velocity (deg/s)'\nset palette rgb 33,13,10\n"
                "plot '@measures.dat' u ($10 >= 0 ? -$14 : $14):(abs(sin($9*pi/180)) < 0.17 && $5 >= 6 ? $7 : 1/0):5 w p pt 7 palette notitle\n");
  plot_figure(fig, "commands", "set title 'Motor commands of the largest saccade, change from rest (rad)'\nset xlabel 'time (ms)'\nset ylabel 'u - u_0 (rad)'\n"
                        "plot for [c=2:7] '@commands.dat' u 1:c w l t word('IR MR SR LR IO SO', c-1)\n");
  return summary;
}

}  // namespace eyeplant
