#include "eyeplant/report/held_out_figure.hpp"

#include <cstdio>
#include <sstream>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

void write_held_out_figure(const std::filesystem::path& dir, const HeldOutSeries& s, double rms_nominal_deg,
                           double rms_identified_deg) {
  if (s.t_ms.empty()) return;
  std::filesystem::create_directories(dir);
  std::ostringstream dat;
  dat << "# t_ms, then azimuth elevation torsion (deg): measured, nominal plant, identified plant\n";
  char buf[64];
  for (std::size_t i = 0; i < s.t_ms.size(); ++i) {
    if (i > 0 && s.run_start[i]) dat << "\n";  // gnuplot: a new line per run
    std::snprintf(buf, sizeof buf, "%.1f", s.t_ms[i]);
    dat << buf;
    for (const Vec3* r : {&s.measured[i], &s.nominal[i], &s.identified[i]}) {
      std::snprintf(buf, sizeof buf, " %.5f %.5f %.5f", azimuth_deg(*r), elevation_deg(*r), torsion_deg(*r));
      dat << buf;
    }
    dat << "\n";
  }
  write_file_atomically(dir / "held_out.dat", dat.view());
  std::ostringstream gp;
  std::snprintf(buf, sizeof buf, "RMS nominal %.3g deg, identified %.3g deg", rms_nominal_deg, rms_identified_deg);
  gp << "set termoption noenhanced\nset multiplot layout 3,1 title 'held-out part: measured against simulated, " << buf
     << "'\nset key font ',8' top left\nset xlabel 't (ms)'\n";
  const char* names[3] = {"azimuth", "elevation", "torsion"};
  for (int a = 0; a < 3; ++a) {
    gp << "set ylabel '" << names[a] << " (deg)'\nplot 'held_out.dat' u 1:" << 2 + a
       << " w l lc rgb 'gray40' lw 2 t 'measured', '' u 1:" << 5 + a
       << " w l lc rgb 'red' dt 2 t 'nominal plant', '' u 1:" << 8 + a << " w l lc rgb 'blue' t 'identified plant'\n";
  }
  gp << "unset multiplot\n";
  plot_figure(dir, "held_out", gp.str(), 1000, 900, 10);
}

}  // namespace eyeplant
