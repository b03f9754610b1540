// The figures of the stimulation experiments (001 Fig. 15, 002 Figs. S8-S10) and of the plant's preferred
// torsion and of motor noise, drawn from their results as the experiments return them; data files are written
// beside them.
#pragma once

#include <filesystem>
#include <string>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

// DIR/stimulation_lr_mr.png: Delta r_x against r_y with the fits and the seeds' lines, and the r_x traces of
// `traces_csv` (the runs' samples, relative to DIR).
void plot_stimulation_lr_mr(const FigureFolder& dir, const StimulationLrMrResult& result,
                            const std::string& traces_csv);
// DIR/stimulation_so.png
void plot_stimulation_so(const FigureFolder& dir, const StimulationSoResult& result);
// DIR/half_angle.png
void plot_half_angle(const FigureFolder& dir, const HalfAngleResult& result);
// DIR/preferred_torsion.png: the preferred r_x of every gaze of the grid against r_y, the plane's fit and the seeds'.
void plot_preferred_torsion(const FigureFolder& dir, const PreferredTorsionResult& result);
// DIR/motor_noise_profiles.png: the speed profiles of the horizontal saccades on the noise-free physics, planned
// knowing the motor noise (left) and not (right), one curve per amplitude, time from onset.
void plot_speed_profiles(const FigureFolder& dir, const MotorNoiseResult& result);

}  // namespace eyeplant
