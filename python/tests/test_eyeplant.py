"""The Python module against independent computations: the command-line tool run as its own process, finite
differences of the physics, hand-computed fits, a server over loopback DDS."""
import json
import math
import subprocess
import threading

import numpy as np
import pytest

import eyeplant


def run_cli(eyeplant_bin, *args):
    out = subprocess.run([eyeplant_bin, *args], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def rest_commands(n):
    return np.tile(eyeplant.pretension()["u"], (n, 1))


def test_plant_configuration_overrides_and_refusals(tmp_path):
    seeds = eyeplant.Plant()
    assert seeds.to_dict()["spindle_radius_m"] > 0
    wide = eyeplant.Plant({"spindle_radius_m": 0.012})
    assert wide.to_dict()["spindle_radius_m"] == 0.012
    assert wide.hash != seeds.hash
    path = tmp_path / "plant.json"
    path.write_text(wide.json())
    assert eyeplant.Plant(str(path)).hash == wide.hash
    with pytest.raises(ValueError, match=r"eye.damping_N_m_s\[1\]"):
        eyeplant.Plant({"eye": {"damping_N_m_s": [0.04, -1, 0.04]}})
    with pytest.raises(Exception, match="nonexistent.json"):
        eyeplant.Plant("/nonexistent.json")
    with pytest.raises(ValueError, match="dict of configuration fields"):
        eyeplant.Plant(3)


def test_simulate_equals_the_command_line_tool(tmp_path, eyeplant_bin):
    u = rest_commands(120)
    u[10:40, 1] -= 0.9  # MR relaxes, LR pulls: a rightward pulse
    u[10:40, 3] += 0.7
    commands = tmp_path / "commands.csv"
    np.savetxt(commands, np.column_stack([np.arange(len(u)), u]), delimiter=",", comments="",
               header="t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO", fmt="%.17g")
    run_cli(eyeplant_bin, "simulate", "--commands", str(commands), "--out", str(tmp_path / "cli.csv"))
    cli = np.genfromtxt(tmp_path / "cli.csv", delimiter=",", names=True)
    t = eyeplant.simulate(u)
    assert t["ok"] and t["r"].shape == (121, 3) and t["tension"].shape == (121, 6)
    np.testing.assert_allclose(t["r"][:, 2], cli["r_z"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(t["omega"][:, 0], cli["w_x"], rtol=0, atol=1e-9)
    assert t["r"][-1, 2] < -0.01  # went right
    with pytest.raises(ValueError, match=r"\(N, 6\) array"):
        eyeplant.simulate(np.zeros((5, 4)))
    bad = u.copy()
    bad[3, 2] = np.nan
    with pytest.raises(ValueError, match="row 3"):
        eyeplant.simulate(bad)


def test_pretension_holds_the_eye_within_its_bounds():
    p = eyeplant.pretension(rvec=(0, 0.05, -0.1), theta=2.0)
    assert np.linalg.norm(p["residual_torque"]) < 1e-8
    for a, b in ((1, 3), (0, 2), (4, 5)):  # MR-LR, IR-SR, IO-SO
        assert p["u"][a] + p["u"][b] >= 4.0 - 1e-6
    t = eyeplant.simulate(np.tile(p["u"], (200, 1)), initial_rvec=p["rvec"])
    assert np.abs(t["r"][-1] - p["rvec"]).max() < 1e-6  # held at rest


def test_linearization_predicts_the_physics_one_step_ahead():
    A, B = eyeplant.linearize()
    assert A.shape == (6, 6) and B.shape == (6, 6)
    dt, eps = 1e-3, 1e-4
    # x(dt) from rest under a held du: the integral of exp(A s) B du over [0, dt], by its series
    gamma = sum(np.linalg.matrix_power(A, k) * dt ** (k + 1) / math.factorial(k + 1) for k in range(8)) @ B
    rest = eyeplant.pretension()["u"]
    for j in range(6):
        du = np.zeros(6)
        du[j] = eps
        t = eyeplant.simulate(np.array([rest + du]))
        predicted = gamma @ du
        measured = np.concatenate([2 * t["r"][1], t["omega"][1]])  # eta ~ 2 r near primary position
        assert np.abs(measured - predicted).max() <= 2e-2 * np.abs(predicted).max(), j


def test_linear_plan_equals_the_command_line_tools(eyeplant_bin):
    s = eyeplant.plan(goal_deg=(10, 5), planner="linear")
    cli = json.loads(run_cli(eyeplant_bin, "plan", "--planner", "linear", "--goal-deg", "10,5", "--json"))
    assert s["status"] == "ok"
    assert s["duration_ms"] == cli["duration_ms"]
    assert s["final_error_deg"] == pytest.approx(cli["final_error_deg"], abs=1e-9)
    assert s["final_error_deg"] < 1.0
    assert s["commands"].shape[1] == 6 and s["commands"].shape[0] + 1 == s["trajectory"]["r"].shape[0]
    m = eyeplant.measure_saccade(s["trajectory"]["r"], s["trajectory"]["omega"])
    assert m["amplitude_deg"] == pytest.approx(np.hypot(10, 5), abs=1.0)
    assert m["peak_velocity_deg_s"] == pytest.approx(s["peak_velocity_deg_s"], rel=1e-6)


def test_weights_by_name_change_the_plan_and_bad_ones_are_refused():
    planners = eyeplant.Planners()
    base = planners.plan(goal_deg=(15, 0))
    slow = planners.plan(goal_deg=(15, 0), weights={"duration": 0.2})
    assert slow["weights"]["duration"] == 0.2
    assert slow["duration_ms"] > base["duration_ms"]
    with pytest.raises(ValueError, match="unknown cost term 'speed'.*accuracy"):
        planners.plan(goal_deg=(15, 0), weights={"speed": 1})
    with pytest.raises(ValueError, match="outside the goal range"):
        planners.plan(goal_deg=(50, 0))
    with pytest.raises(ValueError, match="known planners|planner"):
        planners.plan(planner="qp", goal_deg=(5, 0))


def test_a_2d_goal_ends_on_its_line_of_sight_at_the_torsion_the_costs_chose():
    planners = eyeplant.Planners()
    s = planners.plan(goal_deg=(0, 15), goal="2d")
    assert s["goal_kind"] == "2d" and s["weights"]["fixation"] > 0
    assert s["final_error_deg"] < 0.3
    assert abs(s["planned_goal_torsion_deg"]) > 0.5
    assert s["final_rotation_error_deg"] == pytest.approx(abs(s["planned_goal_torsion_deg"]), abs=0.3)
    assert planners.plan(goal_deg=(0, 15))["weights"]["fixation"] == 0
    with pytest.raises(ValueError, match="goal must be '3d'"):
        planners.plan(goal_deg=(0, 15), goal="4d")


def test_long_calls_release_the_interpreter():
    commands = rest_commands(30000)  # 30 s of physics: a long call
    ticks = []
    done = threading.Event()
    answers = []

    def simulate():
        try:
            answers.append(eyeplant.simulate(commands))
        finally:
            done.set()

    worker = threading.Thread(target=simulate)
    worker.start()
    while not done.wait(0.001):
        ticks.append(1)
    worker.join()
    assert answers and answers[0]["ok"]
    assert len(ticks) > 10  # this thread ran while the other simulated


def test_surrogate_loads_runs_and_plans(test_surrogate):
    n = eyeplant.Surrogate.load(test_surrogate)
    assert len(n.hash) == 16
    rest = np.zeros(6)
    x = n.free_run(rest, np.tile(eyeplant.pretension()["u"], (20, 1)))
    assert x.shape == (21, 6) and np.abs(x[:, :3]).max() < 0.01  # rests at rest
    s = eyeplant.Planners(surrogate=test_surrogate).plan(planner="narx", goal_deg=(10, 0))
    assert s["status"] == "ok" and s["final_error_deg"] < 3.0
    with pytest.raises(RuntimeError, match="plant"):
        eyeplant.Surrogate.load(test_surrogate, plant={"spindle_radius_m": 0.012})


def test_training_reports_its_progress_and_writes_a_loadable_surrogate(tmp_path):
    fractions = []
    t = eyeplant.train_surrogate(str(tmp_path / "narx.json"), recipe="quick", progress=fractions.append)
    assert fractions and fractions == sorted(fractions) and 0 <= fractions[0] and fractions[-1] <= 1
    assert eyeplant.Surrogate.load(t["path"]).hash == t["hash"]
    assert t["evaluation"]
    with pytest.raises(ValueError, match="quick"):
        eyeplant.train_surrogate(str(tmp_path / "x.json"), recipe="fast")


def test_fits_match_a_hand_computed_case():
    f = eyeplant.fit_line([1, 2, 3, 4, 5], [2, 4, 5, 4, 5])
    assert f["b"] == pytest.approx(0.6) and f["a"] == pytest.approx(2.2)
    assert f["se_b"] == pytest.approx(np.sqrt(0.08))
    assert f["ci95_b"][1] == pytest.approx(0.6 + 3.182446 * np.sqrt(0.08), abs=1e-5)
    y, z = np.meshgrid(np.linspace(-0.2, 0.2, 5), np.linspace(-0.2, 0.2, 5))
    r = np.column_stack([-0.116 * y.ravel() + 0.03 * z.ravel(), y.ravel(), z.ravel()])
    p = eyeplant.fit_listing_plane(r)
    assert p["alpha"] == pytest.approx(-0.116) and p["beta"] == pytest.approx(0.03) and p["width_deg"] < 1e-9


def test_experiment_writes_the_command_line_tools_files(tmp_path):
    summary = eyeplant.experiment("targets-24", str(tmp_path / "t24"), planner="linear")
    assert summary["saccades"] == 24
    assert summary["provenance"]["plant_hash"] == eyeplant.Plant().hash
    assert summary["provenance"]["isa"] == eyeplant.__isa__ != ""
    assert "ci95_m" in summary["main_sequence"]["vpk_times_d_deg"]
    table = eyeplant.read_saccades(str(tmp_path / "t24"))
    assert len(table["duration_ms"]) == 24 and set(table["status"]) == {"ok"}
    assert (tmp_path / "t24" / "results.mat").exists() and (tmp_path / "t24" / "figures" / "main_sequence.pdf").exists()
    with pytest.raises(ValueError, match="zero-initial"):
        eyeplant.experiment("foo", str(tmp_path / "foo"))
    # with 2D goals the costs choose the torsion: Listing's plane tilts as the plant prefers (docs/experiments.md)
    two = eyeplant.experiment("targets-24", str(tmp_path / "t24-2d"), planner="linear", goal="2d")
    assert two["provenance"]["goal"] == "2d" and two["provenance"]["weights"]["fixation"] > 0
    assert two["listing_plane"]["tilt_xy_deg"] < summary["listing_plane"]["tilt_xy_deg"] - 5
    with pytest.raises(ValueError, match="goal must be '3d'"):
        eyeplant.experiment("targets-24", str(tmp_path / "bad"), goal="3D")
    # the folder holds a linear run: another planner is refused naming the difference, restart=True starts over
    with pytest.raises(ValueError, match=r"other options: .*planner linear \(now physics\)"):
        eyeplant.experiment("targets-24", str(tmp_path / "t24"), planner="physics")
    again = eyeplant.experiment("targets-24", str(tmp_path / "t24"), planner="physics", restart=True)
    assert again["saccades"] == 24 and again["provenance"]["planner"] == "physics"
    assert set(eyeplant.read_saccades(str(tmp_path / "t24"))["source"]) == {"physics"}


def test_remote_plan_step_and_batch_on_a_server(server, tmp_path):
    domain, config = server
    c = eyeplant.remote.Client(domain=domain, dds_config=config, discovery_timeout_s=20)
    assert len(c.servers()) == 1
    remote = c.plan(goal_deg=(10, 5), planner="linear")
    local = eyeplant.plan(goal_deg=(10, 5), planner="linear")
    assert remote["status"] == "ok" and remote["server"] == c.servers()[0]
    np.testing.assert_allclose(remote["commands"], local["commands"], rtol=0, atol=1e-12)
    assert "feedback_gains" not in remote
    gains = c.plan(goal_deg=(10, 5), planner="linear", feedback_gains=True)["feedback_gains"]
    local_gains = eyeplant.plan(goal_deg=(10, 5), planner="linear", feedback_gains=True)["feedback_gains"]
    assert np.shape(gains) == (len(remote["commands"]), 36)
    np.testing.assert_allclose(gains, local_gains, rtol=0, atol=1e-9)
    rest = eyeplant.pretension()["u"]
    first = c.step(np.tile(rest, (10, 1)))
    assert first["status"] == "ok" and first["states"]["r"].shape == (11, 3)
    more = c.step(np.tile(rest, (5, 1)), session=first["session"], server=first["server"])
    assert more["session"] == first["session"]
    np.testing.assert_allclose(more["states"]["r"][0], first["states"]["r"][-1], atol=1e-15)
    with pytest.raises(ValueError, match=r"\(N, 6\)"):
        c.step(np.zeros((3, 2)))
    # the plan's gains, applied by the server on a session of a plant 3 % off the model it was planned on
    planned = c.plan(goal_deg=(10, 5), planner="linear", feedback_gains=True)
    robot = {"spindle_radius_m": 0.0103}
    end = planned["trajectory"]["r"][-1]
    open_loop = c.step(planned["commands"], plant=robot)
    closed = c.step(planned["commands"], plant=robot, feedback=planned)
    assert open_loop["feedback_steps"] == 0 and closed["feedback_steps"] == len(planned["commands"])
    assert np.linalg.norm(closed["states"]["r"][-1] - end) < 0.5 * np.linalg.norm(open_loop["states"]["r"][-1] - end)
    with pytest.raises(ValueError, match="feedback_gains=True"):
        c.step(planned["commands"], feedback=remote)
    summary = c.batch("targets-24", str(tmp_path / "batch"), planner="linear")
    local = eyeplant.experiment("targets-24", str(tmp_path / "local"), planner="linear")
    assert summary["saccades"] == 24 and summary["provenance"]["servers"] == c.servers()
    assert summary["main_sequence"]["duration_ms"]["f"] == pytest.approx(local["main_sequence"]["duration_ms"]["f"], abs=1e-9)


def test_bad_input_is_a_value_error_with_its_sentence_everywhere(server):
    """One error behaviour: a command outside the plant's range is refused before anything runs, by simulate, the
    surrogate and a remote step alike (not ok=False with one sample, nor a status dict), and a weight of the wrong type
    is named (not pybind's "Unable to cast Python instance to C++ type")."""
    domain, config = server
    bad = rest_commands(5)
    bad[2, 3] = 50.0  # rad, beyond the command margin
    with pytest.raises(ValueError, match=r"commands row 2: .*50"):
        eyeplant.simulate(bad)
    c = eyeplant.remote.Client(domain=domain, dds_config=config, discovery_timeout_s=20)
    with pytest.raises(ValueError, match=r"commands row 2: .*50"):
        c.step(bad)
    nan = rest_commands(3)
    nan[1, 0] = float("nan")
    for call in (eyeplant.simulate, c.step):
        with pytest.raises(ValueError, match="row 1 holds a number that is not finite"):
            call(nan)
    with pytest.raises(ValueError, match=r"initial_rvec"):
        eyeplant.simulate(rest_commands(3), initial_rvec=(0, 0, 5.0))
    with pytest.raises(ValueError, match=r"the weight of 'energy' must be a number \(got str 'a lot'\)"):
        eyeplant.plan(goal_deg=(5, 0), planner="linear", weights={"energy": "a lot"})
    with pytest.raises(ValueError, match="weights must be a dict"):
        eyeplant.plan(goal_deg=(5, 0), planner="linear", weights=[("energy", 0.1)])
    with pytest.raises(ValueError, match="durations .* must be a list of numbers"):
        eyeplant.plan(goal_deg=(5, 0), planner="linear", durations="50,70")
    with pytest.raises(ValueError, match="beta must be a number"):
        c.plan(goal_deg=(5, 0), planner="linear", beta="fast")
    assert eyeplant.plan(goal_deg=(5, 0), planner="linear", weights={"energy": np.float32(0.1)}, durations=np.array([70, 90]))["status"] == "ok"
