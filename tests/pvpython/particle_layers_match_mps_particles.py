"""pv.particle_layers_match_mps_particles: MPSParticleLayers on ParaView's Sphere
(radius R = 0.1 m, L0 = 0.01 m, 2 wall and 2 dummy layers) gives wall particles
at depth [0, 2 L0] below the sphere and dummies at [2 L0, 4 L0], and the very
particles that `mps particles` writes for the same sphere saved as STL; an open
surface (a Plane, a half sphere), L0 = 0 and an L0 past the run limits give an
error and an empty output, and Repair=1 mends the half sphere.

    pvpython --dr particle_layers_match_mps_particles.py PLUGIN MPS OUTDIR
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import paraview.simple as pv
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "vtk_filters" / "pvpython"))
import mps_pipeline  # noqa: E402

R, L0, RESOLUTION = 0.1, 0.01, 128


def check(condition, message):
    if not condition:
        raise SystemExit("FAILED: " + message)


def arrays(data):
    """(points, type, normal) of a particles polydata as numpy arrays."""
    pd = data.GetPointData()
    if data.GetNumberOfPoints() == 0:
        return np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3))
    return (vtk_to_numpy(data.GetPoints().GetData()).astype(float), vtk_to_numpy(pd.GetArray("type")),
            vtk_to_numpy(pd.GetArray("normal")))


def facet_sag(surface):
    """R minus the least distance from the centre to a facet's plane: the faceted sphere
    (vertices on the sphere, convex) holds the ball of radius R - sag and lies in the ball
    of radius R, so a depth below the facets and one below the sphere differ by at most sag."""
    x = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    a, b, c = x[cells[:, 0]], x[cells[:, 1]], x[cells[:, 2]]
    n = np.cross(b - a, c - a)
    area = np.linalg.norm(n, axis=1)
    keep = area > 0  # the poles' fans have no degenerate faces, but be safe
    plane = np.abs(np.einsum("ij,ij->i", n[keep], a[keep])) / area[keep]
    return R - plane.min()


plugin, mps, out = sys.argv[1:4]
out = Path(out)
out.mkdir(parents=True, exist_ok=True)
mps_pipeline.load_plugin(plugin)

sphere = pv.Sphere(Radius=R, ThetaResolution=RESOLUTION, PhiResolution=RESOLUTION)
layers = pv.MPSParticleLayers(Input=sphere, L0=L0, WallLayers=2, DummyLayers=2)
layers.UpdatePipeline()
x, kind, normal = arrays(servermanager.Fetch(layers))
sag = facet_sag(servermanager.Fetch(sphere))
# The sphere's points are single precision: their rounding (R 2^-24 = 6e-9 m) adds to the sag.
tolerance = sag + 1e-7
check(sag < 1e-4, f"facet sag {sag:.3g} m: the sphere is too coarse for the test")
print(f"{np.sum(kind == 1)} wall and {np.sum(kind == 2)} dummy particles; facet sag {sag:.2e} m")

depth = R - np.linalg.norm(x, axis=1)
wall, dummy = depth[kind == 1], depth[kind == 2]
check(len(wall) > 1000 and len(dummy) > 500, f"{len(wall)} wall, {len(dummy)} dummy particles")
check(set(np.unique(kind)) == {1, 2}, f"types {np.unique(kind)}")
check(wall.min() >= -1e-7 and wall.max() <= 2 * L0 + tolerance,
      f"wall depths [{wall.min():.6g}, {wall.max():.6g}] not in [0, 2 l0]")
check(dummy.min() >= 2 * L0 - 1e-7 and dummy.max() <= 4 * L0 + tolerance,
      f"dummy depths [{dummy.min():.6g}, {dummy.max():.6g}] not in [2 l0, 4 l0]")
radial = x / np.linalg.norm(x, axis=1)[:, None]
check(np.all(np.einsum("ij,ij->i", normal, radial) > 0.99), "a wall normal does not point outward")

# The same sphere as binary STL (single precision, as the sphere's points are) through `mps particles`.
stl, vtp = out / "sphere.stl", out / "sphere_layers.vtp"
pv.SaveData(str(stl), proxy=sphere, FileType="Binary")
subprocess.run([mps, "particles", str(stl), "--l0", str(L0), "--layers", "2,2", "--out", str(vtp)], check=True)
reader = pv.XMLPolyDataReader(FileName=[str(vtp)])
y, kind_y, normal_y = arrays(servermanager.Fetch(reader))
check(len(y) == len(x), f"MPSParticleLayers gives {len(x)} particles, mps particles {len(y)}")
order_x, order_y = np.lexsort(x.T), np.lexsort(y.T)
check(np.array_equal(x[order_x], y[order_y]), "the particles' positions differ from mps particles'")
check(np.array_equal(kind[order_x], kind_y[order_y]), "the particles' types differ from mps particles'")
# Normals of points equidistant from two facets may come from either: they differ by a facet angle at most.
check(np.abs(normal[order_x] - normal_y[order_y]).max() < 0.1, "the normals differ from mps particles'")


def refused(source, expected, **settings):
    """The filter on source (with settings) gives an empty output and an error line containing expected."""
    # vtkErrorMacro writes to the output window; pvpython's own print goes there too, so
    # a string window stands in only while the filter runs.
    console, errors = vtkOutputWindow.GetInstance(), vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(errors)
    try:
        bad = pv.MPSParticleLayers(Input=source, **{"L0": L0, **settings})
        bad.UpdatePipeline()
        n = servermanager.Fetch(bad).GetNumberOfPoints()
    finally:
        vtkOutputWindow.SetInstance(console)
    message = errors.GetOutput()
    check(n == 0, f"{expected}: {n} particles, expected an empty output")
    check(expected in message, f"no error '{expected}' reported; the output window had: {message!r}")
    print("refused as expected:", [line for line in message.splitlines() if expected in line][0].strip())
    pv.Delete(bad)


half_sphere = pv.Sphere(Radius=R, ThetaResolution=32, PhiResolution=32, EndPhi=90)
refused(pv.Plane(), "not closed")
refused(half_sphere, "not closed")
refused(sphere, "the particle spacing must be positive", L0=0.0)
# The run limits of `mps run`: 0.1 m at L0 = 1e-5 m is some 1e12 lattice points (refused before any is made).
refused(sphere, "limits.max_particles", L0=1e-5)
# Repair=1 closes the half sphere's hole (CGAL, with a warning) and gives its particles.
mended = pv.MPSParticleLayers(Input=half_sphere, L0=L0, Repair=1)
mended.UpdatePipeline()
check(servermanager.Fetch(mended).GetNumberOfPoints() > 0, "Repair=1 gave no particles for the half sphere")
# The session goes on: the good filter still gives its particles.
layers.L0 = 2 * L0
layers.UpdatePipeline()
check(servermanager.Fetch(layers).GetNumberOfPoints() > 0, "no particles after the refusals")
print("particle_layers_match_mps_particles: passed")
