"""What a converged SPH code gets at H/40 and H/80: TrixiParticles' own runs against the converged 2D
solution (the mean of its WCSPH and EDAC at H/400, dam_break_metrics.converged_reference), with the
issue-26 metrics at the four wall sensors and the front; and, beside it, the issue-4 metrics of every
series against Buchner's P1 (data/reference/buchner_2002/buchner_2002_P1.csv).

The solvers' wall-pressure histories are those distributed with TrixiParticles.jl
(github.com/trixi-framework/TrixiParticles.jl, validation/dam_break_2d/, read at commit a720b1d54):
its WCSPH and EDAC runs at H/40, H/80, H/400 (validation_reference_<method>_<res>.json) and the
incompressible delta-SPH of De Courcy et al. (2024, CMAME 420:116700) at H/400, digitised
(decourcy_pressure_sensor_P<k>.csv). Sensors on the right wall, centred at 6, 30, 60 and 160 mm
above the floor (setup_marrone_2011.jl: top edge (y + 4.2)/600 H, 8.4 mm high); ours are S6, S30, S60,
S160 (case.json). The files are copied, with their attribution, in data/reference/trixi_dam_break_2d/
(its README); that is the default folder.

trixi_rows() and reference_readings() are the rows study.py prints beside ours (one function for both).

usage: python3 converged_reference.py [FOLDER]   (FOLDER: e.g. a checkout's validation/dam_break_2d)
"""
import os
import sys

import numpy as np

import dam_break_metrics as metrics

H, G, RHO = metrics.H, metrics.G, metrics.RHO
SENSOR_HEIGHT_MM = {"P1": 6, "P2": 30, "P3": 60, "P4": 160}
TRIXI_RESOLUTIONS = (40, 80)     # the coarse runs compared with the H/400 reference
TRIXI_END_TSTAR = 7.0            # TrixiParticles' runs end here: that is their completion


def trixi_series(folder, method, resolution, probe):
    """(t*, p*) of one TrixiParticles sensor (its own name, P1..P4)."""
    sensor = next(s for s, (name, _) in metrics.SENSORS.items() if name == probe)
    return metrics.trixi_run(method, resolution, folder)[sensor]


def decourcy_series(folder, probe):
    data = np.genfromtxt(os.path.join(folder, f"decourcy_pressure_sensor_{probe}.csv"), delimiter=",",
                         skip_header=1)
    data = data[np.argsort(data[:, 0], kind="stable")]
    return data[:, 0], data[:, 1]


def reference_readings(reference):
    """The H/400 reference's own readings at each sensor (signal_metrics)."""
    return {sensor: metrics.signal_metrics(*reference[sensor]) for sensor in metrics.SENSORS}


def trixi_rows(reference=None, folder=metrics.TRIXI_DAM_BREAK_2D):
    """{"WCSPH H/40": {sensor: sensor_metrics against the reference, "front": converged_front_metrics}, ...}
    for TRIXI_RESOLUTIONS, with the observed order (H/40 -> H/80) of the plateau error, RMS and front."""
    reference = reference if reference is not None else metrics.converged_reference(folder)
    rows = {}
    for method in metrics.REFERENCE_METHODS:
        previous = None
        for resolution in TRIXI_RESOLUTIONS:
            run = metrics.trixi_run(method, resolution, folder)
            row = {sensor: metrics.sensor_metrics(*run[sensor], reference[sensor], complete_tstar=TRIXI_END_TSTAR)
                   for sensor in metrics.SENSORS}
            row["front"] = metrics.converged_front_metrics(*run["front"], reference["front"])
            if previous is not None:
                for sensor in metrics.SENSORS:
                    c, f = previous[sensor], row[sensor]
                    cf, ff = metrics.plateau_floor(c), metrics.plateau_floor(f)
                    f["order_plateau"] = metrics.observed_order(
                        c["plateau_relative_error"] * c["reference_plateau_pstar"],
                        f["plateau_relative_error"] * f["reference_plateau_pstar"], cf, ff)
                    f["order_rms"] = metrics.observed_order(c["rms_pstar"], f["rms_pstar"], cf, ff)
                row["front"]["order"] = metrics.observed_order(
                    previous["front"]["front_converged_rms_relative_error"],
                    row["front"]["front_converged_rms_relative_error"], 0.0, 0.0)
            rows[f"{method.upper()} H/{resolution}"] = row
            previous = row
    return rows


def fmt(v, spec):
    return "n/a" if v is None or not np.isfinite(v) else format(v, spec)


def print_converged(folder):
    reference = metrics.converged_reference(folder)
    own = reference_readings(reference)
    print("TrixiParticles at H/40, H/80 against the H/400 reference (WCSPH/EDAC mean); order: H/40 -> H/80")
    print("| sensor | run | arrival t* (err) | peak p* (t*) | plateau p* (err) | RMS p* | noise p* | order plateau "
          "| order RMS |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = trixi_rows(reference, folder)
    for sensor, (_, height) in metrics.SENSORS.items():
        r = own[sensor]
        print(f"| {sensor} ({1000 * height:.0f} mm) | reference H/400 | {r['arrival_tstar']:.2f} | "
              f"{r['peak_pstar']:.2f} ({r['peak_tstar']:.2f}) | {r['plateau_pstar']:.3f} | | "
              f"{r['noise_index_pstar']:.3f} | | |")
        for label, row in rows.items():
            m = row[sensor]
            print(f"| {sensor} ({1000 * height:.0f} mm) | {label} | {m['arrival_tstar']:.2f} "
                  f"({m['arrival_error_tstar']:+.2f}) | {m['peak_pstar']:.2f} ({m['peak_tstar']:.2f}) | "
                  f"{m['plateau_pstar']:.3f} ({100 * m['plateau_relative_error']:+.1f} %) | {m['rms_pstar']:.3f} | "
                  f"{m['noise_index_pstar']:.3f} | {fmt(m.get('order_plateau'), '.2f')} | "
                  f"{fmt(m.get('order_rms'), '.2f')} |")
    print()
    print("| run | front RMS vs H/400 (mean) | order |")
    print("|---|---|---|")
    for label, row in rows.items():
        f = row["front"]
        print(f"| {label} | {100 * f['front_converged_rms_relative_error']:.2f} % "
              f"({100 * f['front_converged_mean_relative_error']:+.2f} %) | {fmt(f.get('order'), '.2f')} |")


def row(label, probe, tstar, pstar, experiment):
    m = metrics.pressure_metrics(tstar, pstar, experiment)
    print(f"| {label} | {probe} ({SENSOR_HEIGHT_MM[probe]} mm) | {m['arrival_tstar']:.2f} "
          f"({m['arrival_error_tstar']:+.2f}) | {m['plateau_mean_pstar']:.3f} "
          f"({100 * m['plateau_relative_error']:+.0f} %) |")


def print_experiment(folder):
    """The issue-4 metrics (dam_break_metrics.pressure_metrics) of every series against Buchner's P1."""
    experiment = metrics.read_reference(metrics.BUCHNER_P1)
    print("Against Buchner's P1 (experiment, beside; issue-4 metrics)")
    print("| solver | sensor (height) | arrival t* (error) | plateau p* (error) |")
    print("|---|---|---|---|")
    for method in ("wcsph", "edac"):
        for resolution in (40, 80, 400):
            for probe in SENSOR_HEIGHT_MM:
                row(f"TrixiParticles {method} H/{resolution}", probe,
                    *trixi_series(folder, method, resolution, probe), experiment)
    for probe in SENSOR_HEIGHT_MM:
        row("De Courcy et al. 2024, H/400", probe, *decourcy_series(folder, probe), experiment)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else metrics.TRIXI_DAM_BREAK_2D
    print_converged(folder)
    print()
    print_experiment(folder)


if __name__ == "__main__":
    main()
