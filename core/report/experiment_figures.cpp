#include "eyeplant/report/experiment_figures.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

namespace {
// Two series of responses against the start positions, one row per position.
// `b` may be empty (then 0 in its column).
void write_series(const std::filesystem::path& file, const std::vector<double>& x, const std::vector<double>& a,
                  const std::vector<double>& b) {
  std::ostringstream f;
  for (std::size_t i = 0; i < x.size(); ++i) f << x[i] << " " << a[i] << " " << (b.empty() ? 0.0 : b[i]) << "\n";
  write_file_atomically(file, f.view());
}

std::string fit_fn(const std::string& name, const LineFit& fit) {
  return name + "(x) = " + std::to_string(fit.a) + " + " + std::to_string(fit.b) + " * x\n";
}
}  // namespace

void plot_stimulation_lr_mr(const FigureFolder& folder, const StimulationLrMrResult& j, const std::string& traces_csv) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  write_series(dir / "delta_rx.dat", j.lr.start_ry, j.lr.delta_rx, j.mr.delta_rx);
  plot_figure(
      folder, "stimulation_lr_mr",
      fit_fn("lr", j.lr.delta_rx_vs_ry) + fit_fn("mr", j.mr.delta_rx_vs_ry) +
          "set multiplot layout 1,2 title 'LR / MR stimulation from 13 elevations (001 Fig. 15)'\nset key top left\n"
          "set xlabel 'initial r_y (rad/2)'\nset ylabel 'torsion change {/Symbol D}r_x (rad/2)'\n"
          "plot 'delta_rx.dat' u 1:2 w p pt 7 lc 1 t 'LR', lr(x) w l lc 1 t 'LR fit', 0.16*x w l dt 2 lc 1 t 'LR, "
          "seeds', "
          "'' u 1:3 w p pt 5 lc 2 t 'MR', mr(x) w l lc 2 t 'MR fit', -0.23*x w l dt 2 lc 2 t 'MR, seeds'\n"
          "set datafile separator ','\nset xlabel 'time (ms)'\nset ylabel 'r_x (rad/2), one trace per elevation'\nset "
          "key top right\n"
          "plot '" +
          traces_csv +
          "' every ::1 u 2:(strcol(1) eq 'LR' ? $5 : 1/0) w d lc 1 t 'LR', '' every ::1 u 2:(strcol(1) eq 'MR' ? $5 : "
          "1/0) w d lc 2 t 'MR'\n"
          "unset multiplot\n");
}

void plot_stimulation_so(const FigureFolder& folder, const StimulationSoResult& j) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  write_series(dir / "delta_rx.dat", j.start_rz, j.delta_rx, {});
  plot_figure(folder, "stimulation_so",
              fit_fn("so", j.delta_rx_vs_rz) +
                  "set title 'SO stimulation from 10 horizontal positions (002 Fig. S8)'\nset key top left\n"
                  "set xlabel 'initial r_z (rad/2)'\nset ylabel 'torsion change {/Symbol D}r_x (rad/2)'\n"
                  "plot 'delta_rx.dat' u 1:2 w p pt 7 t 'SO', so(x) w l t 'fit', -0.04 + 0.15*x w l dt 2 t 'seeds'\n");
}

void plot_half_angle(const FigureFolder& folder, const HalfAngleResult& j) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  write_series(dir / "peak_wx.dat", j.lr.start_ry, j.lr.peak_wx, j.mr.peak_wx);
  plot_figure(
      folder, "half_angle",
      fit_fn("lr", j.lr.peak_wx_vs_ry) + fit_fn("mr", j.mr.peak_wx_vs_ry) +
          "set title 'Half-angle: peak torsional velocity of the elicited movement (002 Figs. S9-S10)'\nset key top "
          "right\n"
          "set xlabel 'initial r_y (rad/2)'\nset ylabel 'peak {/Symbol w}_x (rad/s)'\n"
          "plot 'peak_wx.dat' u 1:2 w p pt 7 lc 1 t 'LR pulse', lr(x) w l lc 1 t 'LR fit', "
          "'' u 1:3 w p pt 5 lc 2 t 'MR pulse', mr(x) w l lc 2 t 'MR fit', "
          "0.099 - 7.626*x w l dt 2 lc 3 t 'seeds, rightward', -0.095 + 3.416*x w l dt 2 lc 4 t 'seeds, leftward'\n");
}

void plot_preferred_torsion(const FigureFolder& folder, const PreferredTorsionResult& j) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  {  // one gnuplot data set per elevation row
    std::ostringstream dat;
    double row = j.grid.empty() ? 0.0 : j.grid[0].elevation_deg;
    for (const PreferredTorsionResult::Gaze& g : j.grid) {
      if (g.elevation_deg != row) dat << "\n\n";
      row = g.elevation_deg;
      dat << g.r_y << " " << g.preferred_r_x << " " << g.azimuth_deg << "\n";
    }
    write_file_atomically(dir / "preferred_torsion.dat", dat.view());
  }
  char fit[160];
  std::snprintf(fit, sizeof fit, "fit(x) = %.6g*x\n", j.plane.alpha);
  plot_figure(
      folder, "preferred_torsion",
      std::string(fit) +
          "set title \"The torsion of least pretension effort at each gaze (min ||u||^2, 000 eq. 28)\"\nset key top "
          "right\n"
          "set xlabel 'r_y (rad/2), downward positive'\nset ylabel 'preferred r_x (rad/2)'\n"
          "plot 'preferred_torsion.dat' u 1:2 w p pt 7 t 'grid (rows: azimuth -20..20 deg)', fit(x) w l lw 2 t 'plane "
          "fit', "
          "-0.116*x w l dt 2 t \"seeds' saccade plane (001 Fig. 6)\", 0 w l dt 3 lc rgb 'gray' t 'zero torsion'\n");
}

namespace {
// One gnuplot data set per horizontal profile: time from onset (ms), speed (deg/s).
// Returns the sets' names, space-separated.
std::string write_profiles(const std::filesystem::path& file, const MotorNoiseResult& r, bool aware) {
  std::ostringstream dat;
  std::string names;
  for (const MotorNoiseResult::Saccade& s : r.saccades) {
    const SpeedProfile& p = aware ? s.aware : s.unaware;
    if (!p.horizontal || !p.ok) continue;
    if (!names.empty()) dat << "\n\n";
    if (!names.empty()) names += ' ';
    names += p.name;
    for (const auto& [t, v] : p.speed) dat << t << " " << v << "\n";
  }
  write_file_atomically(file, dat.view());
  return names;
}
}  // namespace

void plot_speed_profiles(const FigureFolder& folder, const MotorNoiseResult& r) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  const bool noisy = r.noise.has_value();
  const std::string names = write_profiles(dir / "profiles_aware.dat", r, true);
  write_profiles(dir / "profiles_unaware.dat", r, false);
  const std::string each = "for [i=0:words(names)-1] ";
  std::string script = "names = '";
  script += names;
  script +=
      "'\nset multiplot layout 1,2 title 'Horizontal saccades 5-30 deg on the noise-free physics'\n"
      "set xlabel 'time from onset (ms)'\nset ylabel 'speed |{/Symbol w}| (deg/s)'\nset key top right\n";
  script +=
      std::string("set title '") + (noisy ? "planned knowing the motor noise" : "planned without motor noise") + "'\n";
  script += "plot " + each + "'profiles_aware.dat' index i u 1:2 w l lw 2 lc i+1 t word(names, i+1)\n";
  script +=
      std::string("set title '") +
      (noisy ? "planned without the noise (as on a noise-free plant)" : "(the same plans: the plant has no noise)") +
      "'\n";
  script +=
      "plot " + each + "'profiles_unaware.dat' index i u 1:2 w l lw 2 lc i+1 t word(names, i+1)\nunset multiplot\n";
  plot_figure(folder, "motor_noise_profiles", script, 1200, 500);
}

}  // namespace eyeplant
