"""Pictures and plots of a ship-deck green-water run (run.sh makes them all), written to OUT:

- deck_view_T.png: the hull and deckhouse as a grey surface (the CAD's STL), the water as particles
  coloured by pressure [kPa], in perspective onto the deck, at each of --times;
- frame_strip.png: the same view at each of --strip, on one page;
- deckhouse_pressure.png / .csv: the three deckhouse-front probes [kPa] against time, raw and after a
  centred moving average of SMOOTHING_S, with the 2D centreline section's (--section) beside them;
  the CSV gives each probe's peak (raw and smoothed) and its plateau mean over PLATEAU_S;
- water_height_on_deck.png / .csv: the depth of water on the deck at STATIONS against time, from the
  frames (water_height() says how it is read).

Usage (with an X display, see run.sh):
    pvpython plot_results.py RUN_3D --geometry SHIP.stl --out DIR [--section RUN_2D] [--times T ...] [--strip T ...]
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "dam_break_2d"))
from dam_break_metrics import moving_average  # noqa: E402
from run_folder import frames, read_frame  # noqa: E402
from wall_water import contiguous_extent  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import paraview.simple as pv  # noqa: E402

DECK_Z = 0.15                     # ship_deck.geo's deck_z
TANK_MIN, TANK_MAX = (-0.7, 0.0, 0.0), (1.0, 0.3, 0.5)  # case.json's tank (inside)
FLUID = 0
# Water-height stations on the deck (x, y): the middle of the fore deck and just before the deckhouse
# front on the centreline, and beside the deckhouse in the 0.05 m gap to the tank's side wall.
STATIONS = {"fore deck x 0.35 y 0.15": (0.35, 0.15), "before deckhouse x 0.55 y 0.15": (0.55, 0.15),
            "beside deckhouse x 0.7 y 0.025": (0.7, 0.025)}
SMOOTHING_S = 0.02                # centred moving average of the pressure histories [s]
PLATEAU_S = (0.7, 1.0)            # window of the plateau mean [s]
PRESSURE_RANGE_KPA = (0.0, 4.0)   # the colour scale of every picture: 0 to about rho g 0.4 m
COLOUR_MAP = "Viridis (matplotlib)"  # ParaView's copy of matplotlib's viridis (the strip's colour bar)
# The camera: from the open side (y < 0), above and a little ahead of the deckhouse, looking down on the deck.
CAMERA = {"CameraPosition": [0.1, -1.35, 1.53], "CameraFocalPoint": [0.42, 0.15, 0.15],
          "CameraViewUp": [0.0, 0.0, 1.0], "CameraViewAngle": 30.0}


def read_probes(run):
    """probes.csv as (time, {probe: values}): a probe's sensor face where it has one (NAME_sensor), else
    its nearest wall particle."""
    with open(os.path.join(run, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    names = [c for c in rows[0] if c != "time" and not c.endswith("_sensor")]
    column = {n: n + "_sensor" if n + "_sensor" in rows[0] else n for n in names}
    return (np.array([float(r["time"]) for r in rows]),
            {n: np.array([float(r[column[n]]) for r in rows]) for n in names})


def plot_pressures(run, section, out):
    """The deckhouse probes: one panel each, raw and smoothed, the 2D section's smoothed beside them."""
    t, probes = read_probes(run)
    section_t, section_probes = read_probes(section) if section else (None, {})
    figure, axes = plt.subplots(len(probes), 1, figsize=(8, 2.4 * len(probes)), sharex=True,
                               sharey=True)
    rows = []
    for ax, (name, p), section_name in zip(axes, probes.items(), list(section_probes) or [None] * len(probes)):
        smooth = moving_average(t, p, SMOOTHING_S)
        ax.plot(t, p / 1e3, color="0.7", lw=0.6, label="3D, raw")
        ax.plot(t, smooth / 1e3, color="C0", lw=1.6, label=f"3D, {SMOOTHING_S * 1e3:.0f} ms moving average")
        if section_name:
            ax.plot(section_t, moving_average(section_t, section_probes[section_name], SMOOTHING_S) / 1e3,
                    "--", color="C3", lw=1.2, label="2D centreline section, same average")
        ax.set_ylabel("pressure [kPa]")
        ax.set_title(f"deckhouse front, centreline, {name.split('_z')[-1]} m above the tank floor "
                     f"({float(name.split('_z')[-1]) - DECK_Z:.2f} m above the deck)", fontsize=10)
        ax.grid(alpha=0.3)
        plateau = (t >= PLATEAU_S[0]) & (t <= PLATEAU_S[1])
        rows.append({"probe": name, "peak_raw_kPa": p.max() / 1e3, "peak_raw_t_s": t[p.argmax()],
                     "peak_smoothed_kPa": smooth.max() / 1e3, "peak_smoothed_t_s": t[smooth.argmax()],
                     "plateau_mean_kPa": p[plateau].mean() / 1e3 if plateau.any() else float("nan")})
    axes[0].legend(fontsize=8, loc="upper left")
    axes[-1].set_xlabel("time [s]")
    figure.suptitle("3D: the probe's sensor face (probes.csv's NAME_sensor) where it has a sensor radius, else its "
                    "nearest wall particle", fontsize=9)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "deckhouse_pressure.png"), dpi=110)
    plt.close(figure)
    with open(os.path.join(out, "deckhouse_pressure.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()} for r in rows)
    return rows


def water_height(points, fluid, station, l0):
    """The depth of water on the deck at a station: of the fluid particles within l0 (horizontally) of
    (x, y), the column that reaches up from the deck without a gap of 2 l0 or more; its top particle
    plus l0/2 (a particle stands for a cube of side l0), less the deck's height. 0 where no particle
    lies within 2 l0 above the deck (spray that does not reach down to the deck is not counted)."""
    near = fluid & (np.hypot(points[:, 0] - station[0], points[:, 1] - station[1]) < l0)
    top = contiguous_extent(points[near, 2], DECK_Z, +1, l0)
    return 0.0 if top is None else top + l0 / 2 - DECK_Z


def plot_water_heights(run, l0, out):
    times, heights = [], {name: [] for name in STATIONS}
    for t, path in frames(run):
        points, arrays = read_frame(path)
        fluid = arrays["type"] == FLUID
        times.append(t)
        for name, station in STATIONS.items():
            heights[name].append(water_height(points, fluid, station, l0))
    figure, ax = plt.subplots(figsize=(8, 3.5))
    for name, h in heights.items():
        ax.plot(times, h, marker=".", label=name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("water height above the deck [m]")
    ax.set_title(f"water on the deck (from the frames, every {times[1] - times[0]:.3g} s)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "water_height_on_deck.png"), dpi=110)
    plt.close(figure)
    with open(os.path.join(out, "water_height_on_deck.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time"] + list(STATIONS))
        for k, t in enumerate(times):
            writer.writerow([f"{t:.4g}"] + [f"{heights[n][k]:.4f}" for n in STATIONS])


def tank_walls():
    """The tank's floor, far side (y = 0.3) and aft end (x = 1.0) as planes: the near side is left out."""
    (x0, y0, z0), (x1, y1, z1) = TANK_MIN, TANK_MAX
    corners = [((x0, y0, z0), (x1, y0, z0), (x0, y1, z0)),
               ((x0, y1, z0), (x1, y1, z0), (x0, y1, z1)),
               ((x1, y0, z0), (x1, y1, z0), (x1, y0, z1))]
    return [pv.Plane(Origin=o, Point1=a, Point2=b) for o, a, b in corners]


class DeckView:
    """A render view of the scene: walls, hull and deckhouse from the STL, the water coloured by pressure."""

    def __init__(self, run, geometry, l0, size):
        self.view = pv.CreateView("RenderView")
        self.view.ViewSize = list(size)
        self.view.OrientationAxesVisibility = 0
        self.view.UseColorPaletteForBackground = 0
        self.view.Background = [1.0, 1.0, 1.0]
        for wall in tank_walls():
            display = pv.Show(wall, self.view)
            display.ColorArrayName = ["POINTS", ""]
            display.AmbientColor = display.DiffuseColor = [0.93, 0.94, 0.96]
            display.Ambient, display.Diffuse = 0.5, 0.5  # lit alike whichever way the plane faces
        ship = pv.Show(pv.STLReader(FileNames=[geometry]), self.view)
        ship.ColorArrayName = ["POINTS", ""]
        ship.AmbientColor = ship.DiffuseColor = [0.78, 0.78, 0.78]
        ship.Ambient, ship.Diffuse = 0.35, 0.65  # light grey on every face: the water stays in contrast
        self.reader = pv.PVDReader(FileName=os.path.join(run, "particles.pvd"))
        water = pv.Threshold(Input=self.reader, Scalars=["POINTS", "type"], LowerThreshold=FLUID,
                             UpperThreshold=FLUID)
        kpa = pv.Calculator(Input=water, ResultArrayName="pressure_kPa", Function="pressure/1000")
        self.water = pv.Show(kpa, self.view)
        self.water.SetRepresentationType("Point Gaussian")
        self.water.ShaderPreset = "Sphere"
        self.water.GaussianRadius = 0.5 * l0
        pv.ColorBy(self.water, ("POINTS", "pressure_kPa"))
        lut = pv.GetColorTransferFunction("pressure_kPa")
        lut.ApplyPreset(COLOUR_MAP, True)
        lut.RescaleTransferFunction(*PRESSURE_RANGE_KPA)
        lut.AutomaticRescaleRangeMode = "Never"
        bar = pv.GetScalarBar(lut, self.view)
        bar.Title = "pressure [kPa]"
        bar.ComponentTitle = ""
        bar.AddRangeLabels = 0
        bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
        bar.WindowLocation = "Lower Right Corner"
        self.label = pv.Text()
        self.label_display = pv.Show(self.label, self.view)
        self.label_display.Color = [0.1, 0.1, 0.1]
        self.label_display.FontSize = 20
        self.label_display.WindowLocation = "Upper Left Corner"
        for name, value in CAMERA.items():  # after the Show()s: the first one resets the camera
            setattr(self.view, name, value)

    def times(self, wanted):
        """The frame times nearest each wanted time within the run (none past its last frame)."""
        available = np.array(self.reader.TimestepValues)
        return [float(available[np.abs(available - t).argmin()]) for t in wanted if t <= available[-1] + 1e-9]

    def save(self, t, path, labels=True):
        """The view at time t; labels: the time and the colour bar."""
        self.view.ViewTime = t
        self.label.Text = f"t = {t:.2f} s"
        self.label_display.Visibility = int(labels)
        self.water.SetScalarBarVisibility(self.view, labels)
        pv.SaveScreenshot(path, self.view, ImageResolution=list(self.view.ViewSize))


def frame_strip(scene, times, out):
    """The view at each time, tiled on one page (2 rows), each titled with its time, with one colour bar."""
    tiles = []
    for t in times:
        path = os.path.join(out, f"strip_tile_{t:.2f}.png")
        scene.save(t, path, labels=False)
        tiles.append(plt.imread(path))
        os.remove(path)
    background = np.all(np.stack(tiles) > 0.99, axis=(0, 3))  # white in every tile: cropped away
    rows, cols = np.nonzero(~background)
    tiles = [tile[rows.min():rows.max() + 1, cols.min():cols.max() + 1] for tile in tiles]
    columns = (len(tiles) + 1) // 2
    height, width = tiles[0].shape[:2]
    figure, axes = plt.subplots(2, columns, figsize=(4.5 * columns, 2 * 4.5 * height / width + 1.0), squeeze=False)
    figure.subplots_adjust(left=0.01, right=0.9, bottom=0.01, top=0.9, wspace=0.03, hspace=0.12)
    for ax, tile, t in zip(axes.flat, tiles, times):
        ax.imshow(tile)
        ax.set_title(f"t = {t:.2f} s", fontsize=11)
    for ax in axes.flat:
        ax.axis("off")
    bar = figure.colorbar(matplotlib.cm.ScalarMappable(matplotlib.colors.Normalize(*PRESSURE_RANGE_KPA),
                                                       "viridis"), cax=figure.add_axes([0.92, 0.2, 0.012, 0.6]))
    bar.set_label("pressure [kPa]")
    figure.suptitle("green water on the deck: water particles coloured by pressure", fontsize=12)
    figure.savefig(os.path.join(out, "frame_strip.png"), dpi=100)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", help="the 3D run's folder (mps run --out)")
    parser.add_argument("--geometry", required=True, help="the hull and deckhouse as STL (gmsh ship_deck.geo -2)")
    parser.add_argument("--out", required=True, help="folder for the pictures and tables")
    parser.add_argument("--section", help="the 2D centreline section's run folder, for its pressures")
    parser.add_argument("--times", type=float, nargs="+", default=[0.42, 0.5, 0.6, 0.85],
                        help="times of the deck views [s]")
    parser.add_argument("--strip", type=float, nargs="+", default=[0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.85, 1.0],
                        help="times of the frame strip [s]")
    arguments = parser.parse_args()
    os.makedirs(arguments.out, exist_ok=True)
    with open(os.path.join(arguments.run, "case.json")) as f:  # the case as run (mps run writes it)
        l0 = json.load(f)["l0"]
    for row in plot_pressures(arguments.run, arguments.section, arguments.out):
        print(row)
    plot_water_heights(arguments.run, l0, arguments.out)
    scene = DeckView(arguments.run, arguments.geometry, l0, (1200, 800))
    for t in scene.times(arguments.times):
        scene.save(t, os.path.join(arguments.out, f"deck_view_{t:.2f}.png"))
    scene.view.ViewSize = [800, 560]
    frame_strip(scene, scene.times(arguments.strip), arguments.out)
    print("wrote", arguments.out)


if __name__ == "__main__":
    main()
