"""eyeplant: the six-cable robotic eye's plant, planners, surrogate, experiments and analyses, from Python.

    import eyeplant
    s = eyeplant.plan(goal_deg=(10, 5), planner="linear")
    s["duration_ms"], s["final_error_deg"], s["commands"].shape, s["trajectory"]["r"].shape

Angles given by hand are in degrees (azimuth, elevation); rotation vectors r are in half-radians (tan of half
the angle, the seeds' r); motor angles in rad, order IR MR SR LR IO SO. Everything a C++ call refuses arrives
as ValueError (bad input) or RuntimeError, with the command-line tool's sentence. See the README's Python section.
"""

from ._eyeplant import (  # noqa: F401
    __version__,
    __isa__,
    Plant,
    Planners,
    Surrogate,
    experiment,
    experiment_names,
    fit_line,
    fit_listing_plane,
    linearize,
    measure_saccade,
    plan,
    pretension,
    remote,
    simulate,
    train_surrogate,
)

CABLES = ("IR", "MR", "SR", "LR", "IO", "SO")


def read_saccades(directory):
    """The saccades.csv of an experiment, batch or sweep cell directory as a dict of numpy columns
    (text columns as arrays of str). A robot's corrective saccades are rows of kind "corrective" (column
    primary: their primary's index); the main sequence and accuracy are the primaries'."""
    import csv
    import os

    import numpy as np

    with open(os.path.join(directory, "saccades.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    columns = {}
    for name in rows[0]:
        values = [r[name] for r in rows]
        try:
            columns[name] = np.array([float(v) for v in values])
        except ValueError:
            columns[name] = np.array(values)
    return columns


def read_sweep(directory):
    """A sweep directory's sweep.json as a list of rows: each cell's parameters and headline figures in one dict."""
    import json
    import os

    with open(os.path.join(directory, "sweep.json")) as f:
        sweep = json.load(f)
    table = []
    for cell in sweep["cells"]:
        row = {"cell": cell.get("cell")}
        row.update(cell.get("params", {}))
        row.update(cell.get("figures", {}))
        table.append(row)
    return table
