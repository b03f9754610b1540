"""Read a sweep directory (eyeplant sweep) into a table: one row per cell, its parameters and headline figures.

    PYTHONPATH=build/python python3 examples/python/read_sweep.py SWEEP_DIR
"""
import sys

import eyeplant

rows = eyeplant.read_sweep(sys.argv[1])
columns = sorted({k for r in rows for k in r}, key=lambda k: (k != "cell", k))
print(" ".join(f"{c:>14.14}" for c in columns))
for r in rows:
    print(" ".join(f"{r.get(c, ''):>14.6g}" if isinstance(r.get(c), (int, float)) else f"{str(r.get(c, '')):>14.14}" for c in columns))
print(f"{len(rows)} cells")
