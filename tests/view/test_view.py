"""`eyeplant view` in headless Chromium: a cable known to go slack is drawn in the slack colour and one that never
does is not; the gaze marker on the tangent screen moves as the plan's end orientation says (computed here from the
rotation vector, independently of the page); the page reports the frames it received; the live mode shows the robot
bridge's states from DDS; bad input ends with a sentence."""
import json
import math
import os
import re
import shutil
import signal
import subprocess
import time

import pytest
from PIL import Image

BIN = os.environ["EYEPLANT_BIN"]
DDS = os.environ["EYEPLANT_DDS_CONFIG"]
SOURCE = os.environ["EYEPLANT_SOURCE_DIR"]
WIDTH, HEIGHT, PANEL = 1100, 700, 290  # the window, and the page's side panel (view.css)
SLACK = (255, 0, 255)
GAZE = (0, 255, 0)


def chromium():
    path = shutil.which("chromium")
    assert path, "Debian's chromium is not installed (deploy/install-deps.sh installs it)"
    return path


def browse(url, tmp_path, *what, live=False):
    """Runs headless Chromium on `url` (WebGL in SwiftShader); `what`: --screenshot=F or --dump-dom. A replay is taken
    after 4 s of page time; a live page, which never idles, after 7 s of real time."""
    wait = "--timeout=7000" if live else "--virtual-time-budget=4000"
    out = subprocess.run([chromium(), "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                          f"--window-size={WIDTH},{HEIGHT}", "--force-device-scale-factor=1", "--hide-scrollbars",
                          f"--user-data-dir={tmp_path / 'chromium'}", wait, *what, url],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout


class View:
    """`eyeplant view ARGS --port 0`, stopped by SIGTERM; its output is kept for the checks."""

    def __init__(self, tmp_path, *args):
        self.log_path = tmp_path / f"view-{time.monotonic_ns()}.log"
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([BIN, "view", *args, "--port", "0"], stdout=self.log, stderr=subprocess.STDOUT)
        end = time.monotonic() + 60
        while time.monotonic() < end and self.proc.poll() is None:
            m = re.search(r"http://127\.0\.0\.1:(\d+)/", self.log_path.read_text())
            if m:
                self.url = m.group(0)
                return
            time.sleep(0.05)
        raise AssertionError("eyeplant view did not start: " + self.log_path.read_text())

    def text(self):
        return self.log_path.read_text()

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        assert self.proc.wait(timeout=10) == 0, self.text()
        return self.text()


def pixels(path, colour, left=0, right=WIDTH):
    """(x, y) of every pixel of exactly `colour` between columns left and right."""
    im = Image.open(path).convert("RGB")
    px, (w, h) = im.load(), im.size
    return [(x, y) for x in range(left, min(right, w)) for y in range(h) if px[x, y] == colour]


def simulate(tmp_path, name, lr_after_50ms):
    """A 300 ms run at the seeds' resting command of 2 rad, LR changed to `lr_after_50ms` at 50 ms."""
    commands = tmp_path / f"{name}-commands.csv"
    rows = ["t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO"] + [f"{t},2,2,2,{2 if t < 50 else lr_after_50ms},2,2" for t in range(300)]
    commands.write_text("\n".join(rows) + "\n")
    out = tmp_path / f"{name}.csv"
    subprocess.run([BIN, "simulate", "--commands", str(commands), "--out", str(out)], check=True, capture_output=True)
    return out


def slack_samples(path):
    lines = path.read_text().splitlines()
    col = lines[0].split(",").index("slack")
    return sum(line.split(",")[col] == "1" for line in lines[1:])


def test_a_slack_cable_is_drawn_in_the_slack_colour_and_a_taut_one_is_not(tmp_path):
    slack_run, taut_run = simulate(tmp_path, "slack", -1.0), simulate(tmp_path, "taut", 2.5)
    assert slack_samples(slack_run) > 200 and slack_samples(taut_run) == 0  # what the physics did, as the file says
    counts = {}
    for name, run in (("slack", slack_run), ("taut", taut_run)):
        view = View(tmp_path, "--trajectory", str(run))
        shot = tmp_path / f"{name}.png"
        browse(view.url + "?t=200", tmp_path, f"--screenshot={shot}")
        log = view.stop()
        counts[name] = len(pixels(shot, SLACK, right=WIDTH - PANEL))
        said = [json.loads(m) for m in re.findall(r"a page shows (\{.*\})", log)]
        assert said and said[-1] == {"frames": 301, "t_ms": 200}, log  # every state of the file arrived, at the asked time
    assert counts["slack"] > 100, counts
    assert counts["taut"] == 0, counts


def gaze_on_screen(r):
    """Where the page's tangent screen puts the gaze of rotation vector r: the eye's x axis rotated by r, through a
    flat screen one unit ahead, 130 px per unit (rightward = -y, upward = +z)."""
    n = math.sqrt(1 + sum(c * c for c in r))
    w, x, y, z = 1 / n, r[0] / n, r[1] / n, r[2] / n
    g = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))  # the rotation matrix's first column
    return (-g[1] / g[0] * 130, -g[2] / g[0] * 130)


def centroid(points):
    return (sum(p[0] for p in points) / len(points), sum(p[1] for p in points) / len(points))


def test_the_gaze_marker_follows_a_planned_saccade(tmp_path):
    view = View(tmp_path, "--goal-deg", "15,10", "--planner", "linear")
    shots = {t: tmp_path / f"gaze-{t}.png" for t in (0, 100000)}
    for t, shot in shots.items():
        browse(view.url + f"?t={t}", tmp_path, f"--screenshot={shot}")
    log = view.stop()
    said = [json.loads(m) for m in re.findall(r"a page shows (\{.*\})", log)]
    assert len(said) == 2 and said[0]["t_ms"] == 0 and said[1]["t_ms"] == said[1]["frames"] - 1, log
    start, end = (centroid(pixels(shots[t], GAZE, left=WIDTH - PANEL)) for t in (0, 100000))
    # the plan ends within 0.1 deg of (15, 10) deg with zero torsion: the rotation vector of that gaze
    r_end = (0.0, -math.tan(math.radians(10) / 2), -math.tan(math.radians(15) / 2))
    expected = gaze_on_screen(r_end)
    moved = (end[0] - start[0], end[1] - start[1])
    assert moved[0] > 0 and moved[1] < 0, moved  # rightward and upward
    assert abs(moved[0] - expected[0]) < 1.5 and abs(moved[1] - expected[1]) < 1.5, (moved, expected)


def test_the_live_view_shows_the_robot_bridges_states(tmp_path):
    domain = "172"
    bridge = subprocess.Popen([BIN, "bridge", "--robot", "emulated", "--domain", domain, "--dds-config", DDS],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        view = View(tmp_path, "--live", "--domain", domain, "--dds-config", DDS)
        time.sleep(1.0)  # discovery
        shot = tmp_path / "live.png"
        browse(view.url, tmp_path, f"--screenshot={shot}", live=True)
        log = view.stop()
    finally:
        bridge.send_signal(signal.SIGTERM)
        bridge.wait(timeout=10)
    said = [json.loads(m) for m in re.findall(r"a page shows (\{.*\})", log)]
    assert said and said[-1]["source"] == "robot" and said[-1]["states"] >= 10, log
    assert len(pixels(shot, GAZE, left=WIDTH - PANEL)) > 20  # the gaze marker, drawn from the robot's state


@pytest.mark.parametrize("args, sentence", [
    (["--trajectory", "no-such-file.csv"], "no-such-file.csv"),
    (["--trajectory", os.path.join(SOURCE, "examples", "pulse-step.csv")], "is not a trajectory"),
    ([], "give one of --trajectory FILE, --goal-deg AZ,EL"),
    (["--goal-deg", "80,0", "--planner", "linear"], "goal"),
])
def test_bad_input_ends_with_a_sentence(args, sentence):
    out = subprocess.run([BIN, "view", *args, "--port", "0"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 1 and sentence in out.stdout + out.stderr, out


def test_a_port_in_use_is_refused(tmp_path):
    view = View(tmp_path, "--trajectory", str(simulate(tmp_path, "port", 2.0)))
    port = view.url.rsplit(":", 1)[1].strip("/")
    out = subprocess.run([BIN, "view", "--trajectory", str(tmp_path / "port.csv"), "--port", port], capture_output=True, text=True, timeout=60)
    view.stop()
    assert out.returncode == 1 and f"cannot listen on 127.0.0.1:{port}" in out.stderr, out
