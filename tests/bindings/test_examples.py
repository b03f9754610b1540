"""The shipped examples run as a user runs them (their own interpreter and Octave processes, headless), so they
cannot rot: each must exit 0, print its figures and write its picture."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest


def env(name):
    return os.environ[name]


def run(args, **kw):
    out = subprocess.run(args, capture_output=True, text=True, timeout=900, env={**os.environ, "MPLBACKEND": "Agg"}, **kw)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def example(name):
    return os.path.join(env("EYEPLANT_SOURCE_DIR"), "examples", name)


def test_plan_saccade_plots_the_plan(tmp_path):
    out = run([sys.executable, example("python/plan_saccade.py"), str(tmp_path)])
    assert out.startswith("ok: D = ")
    # the path the figure draws ends at the goal it marks: (15, 10) deg, rightward and upward
    end = re.search(r"end: azimuth (\S+) deg, elevation (\S+) deg; goal \((\S+), (\S+)\) deg", out)
    assert end, out
    az, el, goal_az, goal_el = map(float, end.groups())
    assert (goal_az, goal_el) == (15.0, 10.0)
    assert abs(az - goal_az) < 0.5 and abs(el - goal_el) < 0.5, out
    assert (tmp_path / "plan_saccade.png").stat().st_size > 10000


def test_main_sequence_runs_zero_initial_and_draws_the_fits(tmp_path):
    out = run([sys.executable, example("python/main_sequence.py"), str(tmp_path), "linear"])
    summary = json.loads((tmp_path / "zero-initial" / "summary.json").read_text())
    assert f"{summary['saccades']} saccades" in out
    assert f"{summary['main_sequence']['duration_ms']['f']:.2f} R ms" in out
    assert (tmp_path / "main_sequence.png").stat().st_size > 10000


def test_read_sweep_tabulates_every_cell(tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"experiment": "targets-24", "planner": "linear", "grid": {"weights.energy": [0.0, 0.2]}}))
    run([env("EYEPLANT_BIN"), "sweep", str(spec), "--out", str(tmp_path / "sweep"), "--local"])
    out = run([sys.executable, example("python/read_sweep.py"), str(tmp_path / "sweep")])
    assert out.strip().endswith("2 cells")
    assert "weights.energy" in out.splitlines()[0] or "weights.ener" in out.splitlines()[0]


def test_octave_reads_results_mat_and_fits_what_summary_json_holds(tmp_path):
    octave = shutil.which("octave-cli")
    assert octave, "octave-cli is not installed (deploy/install-deps.sh installs Debian's octave)"
    run([env("EYEPLANT_BIN"), "experiment", "targets-24", "--planner", "linear", "--out", str(tmp_path / "t24")])
    # --no-history: octave-cli saves the session's history at exit into ~/.local/share/octave/history, and where that
    # folder does not exist (a fresh machine) it ends a successful run with "error: ignoring const
    # execution_exception& while preparing to exit"; a script has no history worth keeping (README, Python and MATLAB)
    home = tmp_path / "home"  # a fresh user's, without ~/.local/share/octave
    home.mkdir()
    done = subprocess.run([octave, "--no-gui", "--quiet", "--no-history", "--eval",
                           f"addpath('{os.path.dirname(example('matlab/main_sequence.m'))}'); main_sequence('{tmp_path / 't24'}')"],
                          capture_output=True, text=True, timeout=900, env={**os.environ, "HOME": str(home)})
    assert done.returncode == 0, done.stdout + done.stderr
    assert "error:" not in done.stderr, done.stderr
    out = done.stdout
    lines = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
    here, summary = lines["fit here"].split(), lines["summary.json"].split()
    assert abs(float(here[2]) - float(summary[2])) < 1e-4 and abs(float(here[4]) - float(summary[4])) < 1e-5, out
    assert (tmp_path / "t24" / "main_sequence_matlab.png").stat().st_size > 5000
