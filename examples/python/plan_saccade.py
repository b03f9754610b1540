"""Plan one saccade with the linear planner, execute it on the physics, and plot its path, speed and commands.

    PYTHONPATH=build/python python3 examples/python/plan_saccade.py [OUT_DIR]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import eyeplant

out = sys.argv[1] if len(sys.argv) > 1 else "."
s = eyeplant.plan(goal_deg=(15, 10), planner="linear")
print(f"{s['status']}: D = {s['duration_ms']} ms, final error {s['final_error_deg']:.3f} deg, "
      f"peak velocity {s['peak_velocity_deg_s']:.0f} deg/s")

t = s["trajectory"]
deg = np.degrees(2 * np.arctan(t["r"]))  # half-radians to degrees, per component
fig, ax = plt.subplots(1, 3, figsize=(13, 4))
azimuth, elevation = -deg[:, 2], -deg[:, 1]  # rightward and upward positive: -r_z and -r_y (core/common/rotation.hpp)
ax[0].plot(azimuth, elevation)
ax[0].plot(*s["goal_deg"], "k+", ms=12)
ax[0].set(xlabel="azimuth (deg)", ylabel="elevation (deg)", title="path", aspect="equal")
ax[1].plot(t["t_ms"], np.degrees(np.linalg.norm(t["omega"], axis=1)))
ax[1].set(xlabel="time (ms)", ylabel="speed (deg/s)", title="speed")
for k, name in enumerate(eyeplant.CABLES):
    ax[2].plot(s["commands"][:, k] - s["commands"][0, k], label=name)
ax[2].set(xlabel="time (ms)", ylabel="u - u0 (rad)", title="motor commands")
ax[2].legend()
fig.tight_layout()
path = os.path.join(out, "plan_saccade.png")
fig.savefig(path, dpi=100)
print("figure:", path)
print(f"end: azimuth {azimuth[-1]:.2f} deg, elevation {elevation[-1]:.2f} deg; goal ({s['goal_deg'][0]:.2f}, {s['goal_deg'][1]:.2f}) deg")
