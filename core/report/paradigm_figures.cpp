#include "eyeplant/report/paradigm_figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

namespace {
// Numbers as `std::ostream << double` prints them (printf's %g, 6 significant digits), through std::to_chars, which
// gives the same text without the stream's and printf's costs: the data files hold every sample of a run.
class DataWriter {
 public:
  DataWriter& operator<<(double v) {
    char buf[32];
    text_.append(buf, static_cast<std::size_t>(
                          std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6).ptr - buf));
    return *this;
  }
  DataWriter& operator<<(std::string_view t) {
    text_ += t;
    return *this;
  }
  std::string_view view() const { return text_; }

 private:
  std::string text_;
};

// Listing's plane's dots leave out a sample within this of the last one drawn in each of its three angles (deg): a
// sixth of the PNG's pixel, a thousandth of an inch in the PDF, so the figure is the same; a saccade's fixation,
// the same point drawn again and again, was half of them and most of the PDF's drawing (a dot is a path there).
constexpr double kDotSpacingDeg = 0.01;

// Per-saccade measures, the samples of Listing's plane (torsion, vertical and horizontal in degrees, 2 atan(r_i):
// plain columns, as gnuplot evaluates an expression per point slowly), the speed profiles from onset, and the
// commands of the largest saccade.
void write_data(const std::filesystem::path& fig, const std::vector<SaccadeRecord>& records) {
  DataWriter m, s, v;
  m << "# target_az target_el end_az end_el amplitude duration_ms peak_deg_s curvature direction_deg dh dv peak_h "
       "peak_v start_h\n";
  s << "# torsion vertical horizontal (deg) of every saccade's samples but those within 0.01 deg of the last one "
       "kept (trajectories/ holds them all)\n";
  std::vector<double> amplitudes;
  for (const SaccadeRecord& r : records) {
    const SaccadeMeasures x = measure_saccade(r.samples);
    amplitudes.push_back(x.amplitude_deg);
    const Vec3 end = r.samples.back().r;
    m << azimuth_deg(r.goal) << " " << elevation_deg(r.goal) << " " << azimuth_deg(end) << " " << elevation_deg(end)
      << " " << x.amplitude_deg << " " << x.duration_ms << " " << x.peak_velocity_deg_s << " " << x.curvature << " "
      << x.direction_deg << " " << x.dh_deg << " " << x.dv_deg << " " << x.peak_h_deg_s << " " << x.peak_v_deg_s << " "
      << x.start_h_deg << "\n";
    Vec3 drawn = Vec3::Constant(std::numeric_limits<double>::infinity());
    for (const Sample& p : r.samples) {
      const Vec3 deg = 2.0 * kDegPerRad * p.r.array().atan().matrix();
      if ((deg - drawn).cwiseAbs().maxCoeff() < kDotSpacingDeg) continue;
      drawn = deg;
      s << deg.x() << " " << deg.y() << " " << deg.z() << "\n";
    }
    for (int k = x.onset - 10; k <= x.offset + 20; ++k)
      if (k >= 0 && k < static_cast<int>(r.samples.size()))
        v << static_cast<double>(k - x.onset) << " " << r.samples[k].omega.norm() * kDegPerRad << " " << x.amplitude_deg
          << "\n";
    v << "\n";
  }
  write_file_atomically(fig / "measures.dat", m.view());
  write_file_atomically(fig / "samples.dat", s.view());
  write_file_atomically(fig / "velocity.dat", v.view());
  DataWriter c;
  if (!records.empty()) {
    const SaccadeRecord& big = records[std::max_element(amplitudes.begin(), amplitudes.end()) - amplitudes.begin()];
    for (std::size_t k = 0; k < big.commands.size(); ++k) {
      c << static_cast<double>(k);
      for (int ch = 0; ch < kCables; ++ch) c << " " << big.commands[k](ch) - big.commands.front()(ch);
      c << "\n";
    }
  }
  write_file_atomically(fig / "commands.dat", c.view());
}
}  // namespace

void write_paradigm_figures(const FigureFolder& folder, const std::vector<SaccadeRecord>& records,
                            const SaccadeAnalysis& analysis, const std::string& paradigm) {
  const std::filesystem::path& fig = folder.dir;
  const LineFit &duration = analysis.main_sequence.duration_ms, &vpk_d = analysis.main_sequence.vpk_times_d_deg;
  std::filesystem::create_directories(fig);
  write_data(fig, records);
  plot_figure(folder, "endpoints",
              "set title 'End points (o) and targets (+), deg'\nset xlabel 'azimuth (deg)'\nset ylabel 'elevation "
              "(deg)'\nset size ratio -1\n"
              "plot 'measures.dat' u 1:2 w p pt 1 ps 1.5 t 'target', '' u 3:4 w p pt 6 t 'end point'\n");
  {  // eqs. 7-8: the fitted lines, and the seeds' Vpk D = m R (k ~ 0; ../shared/design/VALIDATION.md)
    const bool zero = paradigm == "zero-initial" || paradigm == "targets-24";
    char fits[512];
    std::snprintf(fits, sizeof fits,
                  "e = %.6g\nf = %.6g\nk = %.6g\nm = %.6g\nm_seeds = %.6g\nD(x) = e + f * x\nV(x) = (k + m * x) / (e + "
                  "f * x) * 1000\n",
                  duration.a, duration.b, vpk_d.a, vpk_d.b, zero ? 1.448 : 1.583);
    plot_figure(folder, "main_sequence",
                std::string(fits) +
                    "set multiplot layout 1,3 title 'Main sequence (velocity threshold 10 % of peak)'\nset xlabel "
                    "'amplitude R (deg)'\n"
                    "set key top left\nset xrange [0:*]\nset samples 200\n"
                    "set ylabel 'duration (ms)'\nplot 'measures.dat' u 5:6 w p pt 7 ps 0.6 t 'saccades', D(x) w l lw 2 "
                    "t 'D = e + f R'\n"
                    "set ylabel 'peak velocity (deg/s)'\nplot 'measures.dat' u 5:7 w p pt 7 ps 0.6 t 'saccades', V(x) "
                    "w l lw 2 t 'fits (eq. 8)'\n"
                    "set ylabel 'Vpk D (deg)'\nplot 'measures.dat' u 5:($7*$6/1000) w p pt 7 ps 0.6 t 'saccades', k + "
                    "m * x w l lw 2 t 'k + m R', "
                    "m_seeds * x w l dt 2 lw 2 t sprintf('seeds, m = %g (" +
                    (zero ? std::string("zero-initial") : std::string("continuous")) +
                    ")', m_seeds)\nunset multiplot\n",
                1500, 550);
  }
  plot_figure(
      folder, "listing_plane",
      "set multiplot layout 1,2 title \"Listing's plane: torsion against vertical and horizontal, equal scales "
      "(deg)\"\n"
      "set size ratio -1\nset xrange [-40:40]\nset yrange [-10:10]\nset xtics 10\nset "
      "ytics 5\n"
      "set grid\nset ylabel 'torsion (deg)'\nset xlabel 'vertical, r_y (deg)'\nplot 'samples.dat' u 2:1 w d notitle\n"
      "set xlabel 'horizontal, r_z (deg)'\nplot 'samples.dat' u 3:1 w d notitle\nunset multiplot\n",
      1200, 380);
  plot_figure(
      folder, "curvature",
      "set title 'Curvature C (eq. 10)'\nset xlabel 'C'\nset ylabel 'saccades'\nbin(x)=0.05*floor(x/0.05)+0.025\n"
      "set boxwidth 0.045\nset style fill solid 0.6\nplot 'measures.dat' u (bin($8)):(1) smooth freq w boxes "
      "notitle\n");
  plot_figure(folder, "velocity_profiles",
              "set title 'Speed profiles from onset, coloured by amplitude'\nset xlabel 'time from onset (ms)'\n"
              "set ylabel '|omega| (deg/s)'\nset cblabel 'amplitude (deg)'\nset palette rgb 33,13,10\n"
              "plot 'velocity.dat' u 1:2:3 w l lc palette notitle\n");
  {  // eq. 12: component peak velocity over the independent model's, against direction; the cos / sin law of the common
     // source
    char vpk[256];
    std::snprintf(vpk, sizeof vpk, "V(r) = (%.6g + %.6g * r) / (%.6g + %.6g * r)\n", vpk_d.a, vpk_d.b,
                  duration.a * 1e-3, duration.b * 1e-3);
    plot_figure(
        folder, "cross_coupling",
        std::string(vpk) +
            "set multiplot layout 1,2 title 'Cross-coupling (eq. 12): component peak velocity / Vpk(component)'\nset "
            "xlabel 'direction (deg)'\n"
            "set xrange [-180:180]\nset xtics 90\nset yrange [0:1.4]\nset samples 400\nset key bottom center\n"
            "set ylabel 'horizontal'\nplot 'measures.dat' u 9:(abs($10) >= 2 && abs(cos($9*pi/180)) > 0.17 ? $12 / "
            "V(abs($10)) : 1/0) w p pt 7 ps 0.6 t 'saccades', "
            "abs(cos(x*pi/180)) w l lw 2 t 'common source, eq. 12 as printed', 1 w l dt 2 lw 2 t 'independent'\n"
            "set ylabel 'vertical'\nplot 'measures.dat' u 9:(abs($11) >= 2 && abs(sin($9*pi/180)) > 0.17 ? $13 / "
            "V(abs($11)) : 1/0) w p pt 7 ps 0.6 t 'saccades', "
            "abs(sin(x*pi/180)) w l lw 2 t 'common source, eq. 12 as printed', 1 w l dt 2 lw 2 t 'independent'\nunset "
            "multiplot\n");
  }
  plot_figure(
      folder, "by_direction",
      "set title 'Peak velocity by direction (001 Fig. 11), colour = amplitude (deg)'\nset xlabel 'direction (deg)'\n"
      "set ylabel 'peak velocity (deg/s)'\nset xrange [-180:180]\nset xtics 45\nset palette rgb 33,13,10\n"
      "plot 'measures.dat' u 9:7:5 w p pt 7 palette notitle\n");
  if (analysis.initial_position)  // eq. 16: horizontal saccades of >= 6 deg, start signed against the movement
    plot_figure(folder, "initial_position",
                "set title 'Initial position (eq. 16): horizontal saccades >= 6 deg, colour = amplitude (deg)'\n"
                "set xlabel 'start position, positive away from the movement (deg)'\nset ylabel 'peak velocity "
                "(deg/s)'\nset palette rgb 33,13,10\n"
                "plot 'measures.dat' u ($10 >= 0 ? -$14 : $14):(abs(sin($9*pi/180)) < 0.17 && $5 >= 6 ? $7 : 1/0):5 w "
                "p pt 7 palette notitle\n");
  plot_figure(folder, "commands",
              "set title 'Motor commands of the largest saccade, change from rest (rad)'\nset xlabel 'time (ms)'\nset "
              "ylabel 'u - u_0 (rad)'\n"
              "plot for [c=2:7] 'commands.dat' u 1:c w l t word('IR MR SR LR IO SO', c-1)\n");
}

}  // namespace eyeplant
