"""Reading what `mps run` writes into a run folder: the frames that particles.pvd
lists and the points and point arrays of one frame (VTK's XML reader)."""
import os
import xml.etree.ElementTree as ET

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def frames(out):
    """(time, path) of every frame particles.pvd lists, in order."""
    index = ET.parse(os.path.join(out, "particles.pvd")).getroot().find("Collection")
    return [(float(d.get("timestep")), os.path.join(out, d.get("file"))) for d in index.findall("DataSet")]


def read_frame(path):
    """The frame's points (N x 3) and its point arrays by name."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    pd = data.GetPointData()
    return vtk_to_numpy(data.GetPoints().GetData()), {
        pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}
