"""The dam-break validation metrics, shared by the study, its test and converged_reference.py.

Two yardsticks:
- the converged 2D solution (issue 26): the mean of TrixiParticles' WCSPH and EDAC at H/400 at the De Courcy
  et al. (2024) wall sensors (S6, S30, S60, S160) and its front `max_x_coord`: sensor_metrics,
  converged_front_metrics, converged_reference();
- the experiments (issue 4), shown beside it: Buchner's P1 (pressure_metrics) and Koshizuka & Oka's
  surge front (front_metrics).

Pressure is read on the review's axes: t* = t sqrt(g/H), p* = p/(rho g H); the
surge front on Koshizuka & Oka's: T = t sqrt(2g/L), Z = x/L; the dam-break front in metres.
"""
import csv
import json
import math
import os

import numpy as np

H, G, RHO = 0.6, 9.81, 1000.0  # column height, gravity, density of case.json: t* and p* scales
# The repository's reference series, one folder per source (data/reference/README.md).
REFERENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "reference")
BUCHNER_P1 = os.path.join(REFERENCE, "buchner_2002", "buchner_2002_P1.csv")
KOSHIZUKA_OKA_FRONT = os.path.join(REFERENCE, "koshizuka_oka_1996", "koshizuka_oka_1996_front.csv")
MARTIN_MOYCE_FRONT = os.path.join(REFERENCE, "martin_moyce_1952", "martin_moyce_1952_front.csv")
TRIXI_DAM_BREAK_2D = os.path.join(REFERENCE, "trixi_dam_break_2d")

# The experiment's sensor integrates over about 9 mm; a particle signal is also
# compared after a centred moving average of this width in t*.
SMOOTHING_TSTAR = 0.1


def read_reference(path, series=None):
    """Columns of a reference CSV (comment lines start with #), optionally one series."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    if series is not None:
        rows = [r for r in rows if r["series"] == series]
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "series"}


def moving_average(t, p, width):
    """Centred moving average over a window of `width` (same units as t)."""
    out = np.empty_like(p)
    lo = np.searchsorted(t, t - width / 2, side="left")
    hi = np.searchsorted(t, t + width / 2, side="right")
    cumulative = np.concatenate([[0.0], np.cumsum(p)])
    out[:] = (cumulative[hi] - cumulative[lo]) / (hi - lo)
    return out


def window(t, lo, hi):
    return (t >= lo) & (t <= hi)


def pressure_metrics(tstar, pstar, experiment):
    """Arrival, first peak, plateau, RMS error against the experiment and noise index."""
    smooth = moving_average(tstar, pstar, SMOOTHING_TSTAR)
    above = np.nonzero(smooth > 0.1)[0]
    arrival = float(tstar[above[0]]) if len(above) else math.nan
    first_peak = math.nan
    if len(above):
        early = window(tstar, arrival, arrival + 0.5)
        first_peak = float(pstar[early].max())
    plateau = window(tstar, 3.0, 5.3)
    compared = window(tstar, 2.4, 7.3) & (tstar >= experiment["tstar"][0]) & (tstar <= experiment["tstar"][-1])
    exp_on_sim = np.interp(tstar[compared], experiment["tstar"], experiment["pstar"])
    exp_arrival = float(experiment["tstar"][np.nonzero(moving_average(
        experiment["tstar"], experiment["pstar"], SMOOTHING_TSTAR) > 0.1)[0][0]])
    exp_plateau = experiment["pstar"][window(experiment["tstar"], 3.0, 5.3)].mean()
    return {
        "arrival_tstar": arrival,
        "arrival_error_tstar": arrival - exp_arrival,
        "first_peak_pstar": first_peak,
        "plateau_mean_pstar": float(pstar[plateau].mean()) if plateau.any() else math.nan,
        "plateau_relative_error": float(pstar[plateau].mean() / exp_plateau - 1.0) if plateau.any() else math.nan,
        "rms_error_smoothed_pstar": float(np.sqrt(np.mean((smooth[compared] - exp_on_sim) ** 2)))
        if compared.any() else math.nan,
        "noise_index_pstar": float(np.sqrt(np.mean((pstar[plateau] - smooth[plateau]) ** 2)))
        if plateau.any() else math.nan,
        # Readings of exactly 0 in the plateau: the wall particle flagged free surface (eq. 31) or
        # its negative pressure clipped, while water covers it. Their share moves from run to run
        # (9-28 % at P, paper-original, l0 0.024, dt changed by 1e-7 or 1 %) while the mean of the
        # other readings stays put (0.410-0.418 p*): it carries most of the plateau's scatter.
        "plateau_zero_share": float(np.mean(pstar[plateau] == 0.0)) if plateau.any() else math.nan,
        "plateau_mean_nonzero_pstar": float(pstar[plateau][pstar[plateau] != 0.0].mean())
        if (pstar[plateau] != 0.0).any() else math.nan,
        "experiment_arrival_tstar": exp_arrival,
        "experiment_plateau_pstar": float(exp_plateau),
    }


def front_metrics(T, Z, experiment, max_shift=0.3):
    """RMS relative error of the front over T in [0.5, 3.1], and after the best shift |dT| <= max_shift."""
    picked = window(experiment["T"], 0.5, 3.1) & (experiment["T"] <= T[-1])

    def rms(shift):
        z = np.interp(experiment["T"][picked] + shift, T, Z)
        return float(np.sqrt(np.mean(((z - experiment["Z"][picked]) / experiment["Z"][picked]) ** 2)))

    shifts = np.linspace(-max_shift, max_shift, 61)
    errors = [rms(s) for s in shifts]
    best = int(np.argmin(errors))
    z0 = np.interp(experiment["T"][picked], T, Z)
    bias = float(np.mean((z0 - experiment["Z"][picked]) / experiment["Z"][picked]))
    return {"front_rms_relative_error": rms(0.0), "front_mean_relative_error": bias,
            "front_best_shift_T": float(shifts[best]), "front_rms_relative_error_best_shift": errors[best]}


def front_position(x, y, fluid, l0):
    """The leading edge of the fluid on the floor: the largest x of fluid particles in the
    lowest 3 l0 that have another fluid particle within 2 l0 (lone spray does not count),
    plus l0/2, the half-cell that particle stands for (Z = 1 at t = 0)."""
    low = fluid & (y < y[fluid].min() + 3 * l0)
    px, py = x[low], y[low]
    order = np.argsort(-px)
    for k in order:
        d2 = (px - px[k]) ** 2 + (py - py[k]) ** 2
        if np.count_nonzero(d2 < (2 * l0) ** 2) >= 2:
            return float(px[k]) + 0.5 * l0
    return float(px.max()) + 0.5 * l0


# ---------------------------------------------------------------------------------------------------------
# Against the converged 2D solution (issue 26).

# Our sensor columns (case.json's probes, read as NAME_sensor: the 8.4 mm face's mean) and TrixiParticles'
# names of the same sensors (data/reference/trixi_dam_break_2d/README.md), centre heights in m.
SENSORS = {"S6": ("P1", 0.006), "S30": ("P2", 0.030), "S60": ("P3", 0.060), "S160": ("P4", 0.160)}
ARRIVAL_LEVEL = 0.1           # p*: the smoothed pressure that counts as the water having arrived
ARRIVAL_AFTER_TSTAR = 1.5     # arrival is looked for after this t* (before it no water can be there)
ARRIVAL_HOLD_TSTAR = 0.1      # ... and must stay above ARRIVAL_LEVEL this long
PEAK_WINDOW_TSTAR = 0.5       # the first-impact peak: within this long after arrival
PLATEAU_TSTAR = (3.5, 5.5)    # the plateau: mean of the moving average over this window
RMS_TSTAR = (2.0, 7.0)        # the moving average against the reference's over this window (it ends at 7.0)
COMPLETE_TSTAR = 7.5          # a run that stops before this has failed the comparison
REFERENCE_RESOLUTION = 400    # H/400
REFERENCE_METHODS = ("wcsph", "edac")
TANK_LENGTH = 3.22            # our right wall's face (case.json)
# The front is compared while the reference's leading edge is short of the right wall by more than this:
# the last 5 cm (two of our particles at l0 0.024), where the tongue meets the wall, are left out.
FRONT_WALL_MARGIN = 0.05


def trixi_file(method, resolution, folder=TRIXI_DAM_BREAK_2D):
    return os.path.join(folder, f"validation_reference_{method}_{resolution}.json")


def trixi_run(method, resolution, folder=TRIXI_DAM_BREAK_2D):
    """One TrixiParticles run: {sensor: (t*, p*)} for our sensor names, "front": (t [s], x [m]) and "dp".
    The front is `max_x_coord_fluid_1` (the largest x of a fluid particle's centre: 1.2 - dp/2 at t = 0, so
    it includes the initial 1.2 m column) plus dp/2, the leading edge as front_position reads ours."""
    with open(trixi_file(method, resolution, folder)) as f:
        data = json.load(f)
    dp = float(data["meta"]["system_data"]["fluid_1"]["particle_spacing"])
    run = {"dp": dp}
    for sensor, (name, _) in SENSORS.items():
        series = data[f"pressure_{name}_fluid_1"]
        run[sensor] = (np.array(series["time"]) * math.sqrt(G / H),
                       np.nan_to_num(np.array(series["values"], dtype=float)) / (RHO * G * H))
    front = data["max_x_coord_fluid_1"]
    run["front"] = (np.array(front["time"], dtype=float), np.array(front["values"], dtype=float) + 0.5 * dp)
    return run


def converged_reference(folder=TRIXI_DAM_BREAK_2D):
    """The yardstick: the sample-by-sample mean of the WCSPH and EDAC runs at H/400 (the same output times)."""
    runs = [trixi_run(m, REFERENCE_RESOLUTION, folder) for m in REFERENCE_METHODS]
    reference = {}
    for key in list(SENSORS) + ["front"]:
        t = runs[0][key][0]
        for r in runs[1:]:
            if not np.array_equal(r[key][0], t):
                raise ValueError(f"converged reference: the H/{REFERENCE_RESOLUTION} runs' {key} times differ")
        reference[key] = (t, np.mean([r[key][1] for r in runs], axis=0))
    return reference


def arrival_time(tstar, smooth):
    """The first t* > ARRIVAL_AFTER_TSTAR at which the moving average is above ARRIVAL_LEVEL and stays above
    it at every sample of the next ARRIVAL_HOLD_TSTAR (that sample included): a crossing followed by a dip
    back below within 0.1 t* (a passing jet) does not count, the next crossing is tried. NaN if none."""
    above = smooth > ARRIVAL_LEVEL
    below = np.nonzero(~above)[0]
    for i in np.nonzero(above & (tstar > ARRIVAL_AFTER_TSTAR))[0]:
        if tstar[i] + ARRIVAL_HOLD_TSTAR > tstar[-1]:
            break  # the series ends before the hold could be seen
        k = np.searchsorted(below, i)  # the first sample at or below the level after i
        if k == len(below) or tstar[below[k]] > tstar[i] + ARRIVAL_HOLD_TSTAR:
            return float(tstar[i])
    return math.nan


def signal_metrics(tstar, pstar, complete_tstar=COMPLETE_TSTAR):
    """The issue-26 readings of one wall-pressure history (t*, p*) by itself; `complete`: it reaches
    complete_tstar."""
    smooth = moving_average(tstar, pstar, SMOOTHING_TSTAR)
    arrival = arrival_time(tstar, smooth)
    m = {"arrival_tstar": arrival, "peak_pstar": math.nan, "peak_tstar": math.nan,
         "peak_smoothed_pstar": math.nan, "peak_smoothed_tstar": math.nan,
         "plateau_pstar": math.nan, "noise_index_pstar": math.nan,
         "simulated_tstar": float(tstar[-1]) if len(tstar) else 0.0}
    if not math.isnan(arrival):
        early = window(tstar, arrival, arrival + PEAK_WINDOW_TSTAR)
        k, j = np.argmax(pstar[early]), np.argmax(smooth[early])
        m.update(peak_pstar=float(pstar[early][k]), peak_tstar=float(tstar[early][k]),
                 peak_smoothed_pstar=float(smooth[early][j]), peak_smoothed_tstar=float(tstar[early][j]))
    plateau = window(tstar, *PLATEAU_TSTAR)
    if plateau.any():
        m["plateau_pstar"] = float(smooth[plateau].mean())
        m["noise_index_pstar"] = float(np.sqrt(np.mean((pstar[plateau] - smooth[plateau]) ** 2)))
    m["complete"] = bool(len(tstar) and tstar[-1] >= complete_tstar - 1e-6)
    return m


def sensor_metrics(tstar, pstar, reference, complete_tstar=COMPLETE_TSTAR):
    """signal_metrics of (t*, p*) and its errors against the reference history (t*, p*):
    arrival difference in t*, plateau relative error, first-peak relative error, and the RMS (p*) of the
    moving average against the reference's moving average over RMS_TSTAR (on the reference's samples, ours
    interpolated; over the part both cover, whose end is recorded). `complete`: the run reached complete_tstar
    (TrixiParticles' own runs end at t* 7.0: they are judged with complete_tstar 7.0)."""
    m = signal_metrics(tstar, pstar, complete_tstar)
    r = signal_metrics(*reference)
    rt, rp = reference
    r_smooth = moving_average(rt, rp, SMOOTHING_TSTAR)
    smooth = moving_average(tstar, pstar, SMOOTHING_TSTAR)
    end = min(RMS_TSTAR[1], float(tstar[-1]), float(rt[-1]))
    compared = window(rt, RMS_TSTAR[0], end)
    rms = math.nan
    if compared.any() and end > RMS_TSTAR[0]:
        rms = float(np.sqrt(np.mean((np.interp(rt[compared], tstar, smooth) - r_smooth[compared]) ** 2)))
    m.update(
        arrival_error_tstar=m["arrival_tstar"] - r["arrival_tstar"],
        plateau_relative_error=m["plateau_pstar"] / r["plateau_pstar"] - 1.0,
        peak_relative_error=m["peak_pstar"] / r["peak_pstar"] - 1.0,
        rms_pstar=rms, rms_until_tstar=end,
        reference_arrival_tstar=r["arrival_tstar"], reference_plateau_pstar=r["plateau_pstar"],
        reference_peak_pstar=r["peak_pstar"], reference_peak_tstar=r["peak_tstar"])
    m["plateau_floor_pstar"] = plateau_floor(m)
    return m


def plateau_floor(m):
    """The plateau mean's own scatter, in p*: the noise index over the sqrt of the number of independent
    0.1-t* windows in the plateau window (20). An error or an RMS smaller than this is within noise."""
    n = (PLATEAU_TSTAR[1] - PLATEAU_TSTAR[0]) / SMOOTHING_TSTAR
    return m["noise_index_pstar"] / math.sqrt(n)


def observed_order(coarse, fine, coarse_floor, fine_floor, ratio=2.0):
    """log_ratio(|e_coarse| / |e_fine|) for l0 divided by `ratio`; None (n/a) where the error changes sign,
    is within noise (|e| below its run's floor, same units) or is missing."""
    if any(v is None or not math.isfinite(v) for v in (coarse, fine)):
        return None
    if coarse * fine <= 0 or abs(coarse) < coarse_floor or abs(fine) < fine_floor:
        return None
    return math.log(abs(coarse) / abs(fine)) / math.log(ratio)


def converged_front_metrics(t, x, reference, tank_length=TANK_LENGTH):
    """Our dam-break front (t [s], x [m]: front_position of each frame) against the converged runs' front
    (t, x), while the reference's front is short of the right wall by more than FRONT_WALL_MARGIN:
    RMS and mean of (x - x_ref) / x_ref over our frames with 0 < t <= that time (x includes the initial
    1.2 m column, so the relative error is of the position, not of the distance travelled)."""
    rt, rx = reference
    reach = np.nonzero(rx >= tank_length - FRONT_WALL_MARGIN)[0]
    t_end = float(rt[reach[0]]) if len(reach) else float(rt[-1])
    t, x = np.asarray(t), np.asarray(x)
    picked = (t > 0) & (t <= t_end)
    out = {"front_window_end_s": t_end, "front_frames_compared": int(picked.sum()),
           "front_converged_rms_relative_error": math.nan, "front_converged_mean_relative_error": math.nan}
    if picked.any():
        rel = (x[picked] - np.interp(t[picked], rt, rx)) / np.interp(t[picked], rt, rx)
        out.update(front_converged_rms_relative_error=float(np.sqrt(np.mean(rel ** 2))),
                   front_converged_mean_relative_error=float(np.mean(rel)))
    return out
