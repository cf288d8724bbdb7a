"""The SPHERIC Test 2 metrics (Kleefsman et al. 2005), shared by compare.py and the CTest check.

The experiment is data/reference/spheric_test2/test_case_2_exp_data.dat (its README: the file's H1 and
H3 columns are swapped relative to the paper's names; EXPERIMENT_COLUMNS below maps them by position).
A run is its probes.csv: P1..P8 and P1_sensor..P8_sensor [Pa], H1..H4 [m] (paper names).
Pressures are compared after a centred moving average of SMOOTHING_S on both sides (the 2D study's
0.1 t*, dam_break_metrics.SMOOTHING_TSTAR, with t* = t sqrt(g/H)); onsets and heights on raw readings.
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "dam_break_2d"))
import dam_break_metrics  # noqa: E402
from dam_break_metrics import moving_average, window  # noqa: E402,F401  (shared helpers)

H, G, RHO = 0.55, 9.81, 1000.0          # the water column's depth: rho g H = 5395.5 Pa
EXPERIMENT = os.path.join(HERE, "..", "..", "data", "reference", "spheric_test2", "test_case_2_exp_data.dat")
# Paper name -> column of the file (README: the file's H1 is x = 1.488, its H3 is x = 0.496).
EXPERIMENT_COLUMNS = {**{f"P{k}": k for k in range(1, 9)}, "H3": 9, "H2": 10, "H1": 11, "H4": 12}
SMOOTHING_S = dam_break_metrics.SMOOTHING_TSTAR * math.sqrt(H / G)   # 23.7 ms
ONSET_PA = 500.0                         # P1 first impact: first raw reading above this (README)
PEAK_WINDOW_S = 0.2                      # the first-impact peak: within this long after the onset
PLATEAU_S = (1.0, 2.0)                   # P1's quasi-steady mean (experiment 0.533 rho g H)
RMS_S = (0.0, 2.0)                       # H2 and H4 RMS error window
ARRIVAL_M = 0.01                         # water at a gauge: its first reading above 1 cm
PRESSURE_COLUMN = "{}_sensor"            # the sensor face's mean (case.json: 9 mm faces)


def read_experiment(path=EXPERIMENT):
    """{"time": t, "P1": ..., "H4": ...} by paper name (numpy skips the blank last line)."""
    data = np.loadtxt(path, skiprows=1)
    return {"time": data[:, 0], **{name: data[:, c] for name, c in EXPERIMENT_COLUMNS.items()}}


def read_probes(run_dir):
    """probes.csv of a run as {column: array}; P1.. are the sensor faces' means (PRESSURE_COLUMN)."""
    data = np.genfromtxt(os.path.join(run_dir, "probes.csv"), delimiter=",", names=True)
    series = {"time": data["time"]}
    for name in data.dtype.names:
        if name.startswith("H"):
            series[name] = data[name]
    for k in range(1, 9):
        series[f"P{k}"] = data[PRESSURE_COLUMN.format(f"P{k}")]
    return series


def first_time(t, values, level):
    above = np.nonzero(values > level)[0]
    return float(t[above[0]]) if len(above) else math.nan


def pressure_metrics(t, p):
    """P1's onset, raw and smoothed first-impact peak (value, time) and its mean over PLATEAU_S (or the
    part of it the series covers: plateau_until_s)."""
    onset = first_time(t, p, ONSET_PA)
    m = {"onset_s": onset, "peak_pa": math.nan, "peak_s": math.nan, "peak_smoothed_pa": math.nan,
         "peak_smoothed_s": math.nan}
    if math.isfinite(onset):
        smooth = moving_average(t, p, SMOOTHING_S)
        early = window(t, onset, onset + PEAK_WINDOW_S)
        k, j = np.argmax(p[early]), np.argmax(smooth[early])
        m.update(peak_pa=float(p[early][k]), peak_s=float(t[early][k]), peak_smoothed_pa=float(smooth[early][j]),
                 peak_smoothed_s=float(t[early][j]))
    until = min(PLATEAU_S[1], float(t[-1]))
    plateau = window(t, PLATEAU_S[0], until)
    m["plateau_mean_pa"] = float(p[plateau].mean()) if until > PLATEAU_S[0] and plateau.any() else math.nan
    m["plateau_until_s"] = until
    return m


def height_metrics(t, h, experiment_t, experiment_h):
    """Arrival (> 1 cm) and the RMS error of h against the experiment over RMS_S (on the experiment's samples,
    h interpolated, over the part both cover: rms_until_s), also as a share of the experiment's range there."""
    until = min(RMS_S[1], float(t[-1]))
    picked = window(experiment_t, RMS_S[0], until)
    error = np.interp(experiment_t[picked], t, h) - experiment_h[picked]
    full = window(experiment_t, *RMS_S)
    span = float(experiment_h[full].max() - experiment_h[full].min())
    rms = float(np.sqrt(np.mean(error ** 2))) if picked.any() else math.nan
    return {"arrival_s": first_time(t, h, ARRIVAL_M), "rms_m": rms, "rms_share_of_range": rms / span,
            "experiment_range_m": span, "rms_until_s": until}


def run_metrics(series, experiment):
    """Every metric of one run (probes.csv series) and the experiment's own, by probe."""
    t = series["time"]
    return {"P1": pressure_metrics(t, series["P1"]),
            **{name: height_metrics(t, series[name], experiment["time"], experiment[name]) for name in ("H2", "H4")}}


def experiment_metrics(experiment, until=None):
    """The experiment's own P1 readings (over the same windows as a run reaching `until`) and H2's arrival."""
    t = experiment["time"]
    keep = t <= (until if until is not None else t[-1])
    return {"P1": pressure_metrics(t[keep], experiment["P1"][keep]),
            "H2": {"arrival_s": first_time(t, experiment["H2"], ARRIVAL_M)}}
