#!/usr/bin/python3
"""Opens an otmsoil PVD collection with VTK's own XML reader, frame by frame, and checks it:
every frame file exists and reads, times increase, the expected fields are there and finite.

usage: /usr/bin/python3 validation/read_pvd.py RUN_DIR/points.pvd [RUN_DIR/nodes.pvd ...]
"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from vtk import vtkXMLUnstructuredGridReader
from vtk.util.numpy_support import vtk_to_numpy

EXPECTED = {
    "points": ["displacement", "velocity", "effective_stress", "pore_pressure",
               "excess_pore_pressure", "J", "porosity", "volume"],
    "nodes": ["u", "w", "velocity_u", "velocity_w", "reaction_u", "reaction_w"],
}


def check(pvd):
    kind = os.path.splitext(os.path.basename(pvd))[0]
    frames = [(float(d.get("timestep")), os.path.join(os.path.dirname(pvd), d.get("file")))
              for d in ET.parse(pvd).getroot().iter("DataSet")]
    if not frames:
        raise SystemExit(f"{pvd}: no frames")
    times = [t for t, _ in frames]
    if any(b <= a for a, b in zip(times, times[1:])):
        raise SystemExit(f"{pvd}: frame times do not increase")
    for t, path in frames:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        if grid.GetNumberOfPoints() == 0:
            raise SystemExit(f"{path}: no points")
        data = grid.GetPointData()
        names = [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())]
        missing = [n for n in EXPECTED.get(kind, []) if n not in names]
        if missing:
            raise SystemExit(f"{path}: missing fields {missing}")
        for n in names:
            if not np.all(np.isfinite(vtk_to_numpy(data.GetArray(n)))):
                raise SystemExit(f"{path}: field {n} is not finite")
    print(f"{pvd}: {len(frames)} frames, t = {times[0]:g} .. {times[-1]:g} s, "
          f"{grid.GetNumberOfPoints()} points, fields {', '.join(names)}")


if __name__ == "__main__":
    for pvd in sys.argv[1:]:
        check(pvd)
