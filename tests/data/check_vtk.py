#!/usr/bin/python3
"""Loads a run's ParaView output with VTK's own XML reader and prints, for the last
frame of each .pvd series, one line: series, frames, points, cells, array names.

    check_vtk.py RUN_DIR/vtk
"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def main():
    root = sys.argv[1]
    for series in ("spheres", "contacts", "walls"):
        pvd = ET.parse(os.path.join(root, series + ".pvd")).getroot()
        files = [d.get("file") for d in pvd.iter("DataSet")]
        for f in files:  # every frame must load
            reader = vtk.vtkXMLUnstructuredGridReader()
            reader.SetFileName(os.path.join(root, f))
            reader.Update()
            if reader.GetErrorCode() != 0 or reader.GetOutput() is None:
                sys.exit(f"{f}: VTK could not read it")
        grid = reader.GetOutput()
        data = grid.GetPointData() if series == "spheres" else grid.GetCellData()
        names = sorted(data.GetArrayName(k) for k in range(data.GetNumberOfArrays()))
        print(series, len(files), grid.GetNumberOfPoints(), grid.GetNumberOfCells(), ",".join(names))


if __name__ == "__main__":
    main()
