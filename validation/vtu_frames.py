"""otmsoil's VTU output for the validation scripts: the frames of a PVD collection and the
points and point fields of one VTU file (Debian's python3-vtk9: run with /usr/bin/python3)."""
import xml.etree.ElementTree as ET


def read_frames(run_dir, name="points"):
    """[(time, path)] of the frames of RUN_DIR/NAME.pvd, in their order."""
    root = ET.parse(f"{run_dir}/{name}.pvd").getroot()
    return [(float(d.get("timestep")), f"{run_dir}/{d.get('file')}") for d in root.iter("DataSet")]


def read_points(path):
    """(xyz, {field name: array}) of one VTU file."""
    from vtk import vtkXMLUnstructuredGridReader
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    fields = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}
    return vtk_to_numpy(grid.GetPoints().GetData()), fields


def last_frame(run_dir, name="points"):
    """read_points of the last frame of RUN_DIR/NAME.pvd."""
    return read_points(read_frames(run_dir, name)[-1][1])
