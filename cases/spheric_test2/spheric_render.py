"""3D pictures of a SPHERIC Test 2 run (ParaView; needs a display: scripts/with_display.sh).

The box and the tank's floor are drawn as surfaces from the case's geometry (not their wall particles), the
water as points coloured by pressure on a fixed scale, the tank's inner box as an outline; a perspective
view from the water's side of the box."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from run_folder import frames  # noqa: E402

TANK = ((0.0, 0.0, 0.0), (3.22, 1.0, 1.0))
PRESSURE_RANGE_PA = (0.0, 8000.0)  # about 1.5 rho g H: the first impact on the box saturates, the rest reads
SIZE = [1200, 700]


def box_source(simple, lo, hi):
    return simple.Box(XLength=hi[0] - lo[0], YLength=hi[1] - lo[1], ZLength=hi[2] - lo[2],
                      Center=[(a + b) / 2 for a, b in zip(lo, hi)])


def render(path, box, png, title=None):
    """One frame (a .vtp of the run) to png."""
    from paraview import simple
    view = simple.CreateRenderView(ViewSize=SIZE, OrientationAxesVisibility=0, Background=[1, 1, 1])
    view.UseColorPaletteForBackground = 0
    reader = simple.XMLPolyDataReader(FileName=[path])
    water = simple.Threshold(Input=reader, Scalars=["POINTS", "type"], LowerThreshold=0, UpperThreshold=0)
    shown = simple.Show(water, view, Representation="Points", PointSize=3, RenderPointsAsSpheres=1)
    simple.ColorBy(shown, ("POINTS", "pressure"))
    lut = simple.GetColorTransferFunction("pressure")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(*PRESSURE_RANGE_PA)
    bar = simple.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle, bar.TitleColor, bar.LabelColor = "p [Pa]", "", [0, 0, 0], [0, 0, 0]
    shown.SetScalarBarVisibility(view, True)
    solid = simple.Show(box_source(simple, *box), view, Representation="Surface")
    solid.DiffuseColor = [0.55, 0.55, 0.6]
    floor = simple.Show(simple.Plane(Origin=[0, 0, 0], Point1=[3.22, 0, 0], Point2=[0, 1, 0]), view)
    floor.DiffuseColor = [0.85, 0.85, 0.8]
    outline = simple.Show(box_source(simple, *TANK), view, Representation="Outline")
    outline.AmbientColor = outline.DiffuseColor = [0.3, 0.3, 0.3]
    if title:
        text = simple.Show(simple.Text(Text=title), view)
        text.Color, text.FontSize = [0, 0, 0], 14
    view.CameraPosition = [2.0, -2.5, 1.7]
    view.CameraFocalPoint = [1.55, 0.5, 0.05]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 42
    simple.SaveScreenshot(png, view, ImageResolution=SIZE)
    simple.Delete(view)


def nearest_frame(out, t):
    return min(frames(out), key=lambda f: abs(f[0] - t))


def impact(out, t, box, png):
    time, path = nearest_frame(out, t)
    render(path, box, png, f"t = {time:.2f} s")


def strip(out, times, box, png):
    """The frames nearest `times`, tiled two a row."""
    shots = []
    for t in times:
        time, path = nearest_frame(out, t)
        shot = os.path.splitext(png)[0] + f"_{time:.2f}.png"
        render(path, box, shot)
        shots.append((time, shot))
    rows = (len(shots) + 1) // 2
    figure, axes = plt.subplots(rows, 2, figsize=(14, 4.2 * rows))
    for ax, (time, shot) in zip(axes.flat, shots):
        ax.imshow(plt.imread(shot))
        ax.set_title(f"t = {time:.2f} s", fontsize=10)
        ax.axis("off")
    figure.suptitle("SPHERIC Test 2: water coloured by pressure (0-8 kPa), the box and floor as surfaces")
    figure.tight_layout()
    figure.savefig(png, dpi=90)
    plt.close(figure)
