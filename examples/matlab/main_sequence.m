function main_sequence(dir)
% MAIN_SEQUENCE  The main sequence of an experiment's results.mat (eyeplant experiment, batch or sweep cell):
% duration and peak velocity against amplitude, the fit D = e + f R made here beside summary.json's (001 eq. 7)
% with its 95 % interval, and DIR/main_sequence_matlab.png. In GNU Octave or MATLAB:
%   octave-cli --no-history --eval "addpath('examples/matlab'); main_sequence('experiment-zero-initial')"
  s = load(fullfile(dir, 'results.mat'));
  t = s.saccade_table;  % a struct of columns, one row per analysed saccade
  use = t.amplitude_deg > 1;  % the analysis's own selection (core/analysis/population.cpp)
  p = polyfit(t.amplitude_deg(use), t.duration_ms(use), 1);
  fprintf('saccades: %d (%s, eyeplant %s)\n', numel(t.amplitude_deg), s.paradigm, s.provenance_version);
  fprintf('fit here:     D = %.6f + %.6f R ms\n', p(2), p(1));
  fprintf('summary.json: D = %.6f + %.6f R ms, f in [%.6f, %.6f] (95 %%)\n', s.main_sequence_duration_ms_e, ...
          s.main_sequence_duration_ms_f, s.main_sequence_duration_ms_ci95_f(1), s.main_sequence_duration_ms_ci95_f(2));
  if exist('OCTAVE_VERSION', 'builtin')
    graphics_toolkit('gnuplot');  % draws without a display
  end
  f = figure('visible', 'off');
  subplot(1, 2, 1);
  x = [0, max(t.amplitude_deg)];
  plot(t.amplitude_deg, t.duration_ms, '.', x, polyval(p, x), '-');
  xlabel('amplitude (deg)'); ylabel('duration (ms)'); legend('saccades', 'D = e + f R', 'location', 'northwest');
  subplot(1, 2, 2);
  plot(t.amplitude_deg, t.peak_velocity_deg_s, '.');
  xlabel('amplitude (deg)'); ylabel('peak velocity (deg/s)');
  print(f, fullfile(dir, 'main_sequence_matlab.png'), '-dpng');
  fprintf('figure: %s\n', fullfile(dir, 'main_sequence_matlab.png'));
end
