"""The dam-break validation metrics (issue 4), shared by the study and its test.

Pressure is read on the review's axes: t* = t sqrt(g/H), p* = p/(rho g H); the
surge front on Koshizuka & Oka's: T = t sqrt(2g/L), Z = x/L.
"""
import csv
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
