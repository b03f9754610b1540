"""Run the zero-initial paradigm (199 goals from primary position) and draw its main sequence with the fits of
summary.json (001 eqs. 7-8) and their 95 % intervals.

    PYTHONPATH=build/python python3 examples/python/main_sequence.py [OUT_DIR] [PLANNER]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import eyeplant

out = sys.argv[1] if len(sys.argv) > 1 else "."
planner = sys.argv[2] if len(sys.argv) > 2 else "linear"
run = os.path.join(out, "zero-initial")
summary = eyeplant.experiment("zero-initial", run, planner=planner)
table = eyeplant.read_saccades(run)
ok = table["status"] == "ok"
# the analysis's amplitudes, durations and peak velocities (10 % of peak speed), measured on each trajectory
measures = []
for i in table["index"][ok]:
    d = np.genfromtxt(os.path.join(run, "trajectories", f"{int(i)}.csv"), delimiter=",", skip_header=1)
    measures.append(eyeplant.measure_saccade(d[:, 1:4], d[:, 4:7]))  # columns r_x..r_z, w_x..w_z
amp = np.array([m["amplitude_deg"] for m in measures])
dur = np.array([m["duration_ms"] for m in measures])
vpk = np.array([m["peak_velocity_deg_s"] for m in measures])
d = summary["main_sequence"]["duration_ms"]
v = summary["main_sequence"]["vpk_times_d_deg"]
print(f"{len(amp)} saccades; D = {d['e']:.1f} + {d['f']:.2f} R ms (f in [{d['ci95_f'][0]:.2f}, {d['ci95_f'][1]:.2f}]); "
      f"Vpk D = {v['k']:.2f} + {v['m']:.3f} R (m in [{v['ci95_m'][0]:.3f}, {v['ci95_m'][1]:.3f}])")

x = np.linspace(0, amp.max() * 1.05, 100)
fig, ax = plt.subplots(1, 2, figsize=(11, 4))
ax[0].plot(amp, dur, ".", alpha=0.6, label="saccades")
ax[0].plot(x, d["e"] + d["f"] * x, label=f"D = e + f R (f = {d['f']:.2f} ms/deg)")
ax[0].set(xlabel="amplitude (deg)", ylabel="duration (ms)")
ax[1].plot(amp, vpk, ".", alpha=0.6, label="saccades")
ax[1].plot(x[1:], (v["k"] + v["m"] * x[1:]) / (d["e"] + d["f"] * x[1:]) * 1e3, label="(k + m R) / (e + f R) (eq. 8)")
ax[1].set(xlabel="amplitude (deg)", ylabel="peak velocity (deg/s)")
for a in ax:
    a.legend()
fig.suptitle(f"Main sequence, zero-initial, {planner} planner")
fig.tight_layout()
path = os.path.join(out, "main_sequence.png")
fig.savefig(path, dpi=100)
print("figure:", path)
