#!/usr/bin/env bash
# Regenerates the tool-written fixtures of this folder (not run by the tests, which use the
# committed files). Needs Debian's gmsh, tetgen, python3-vtk9 and python3-meshio.
set -euo pipefail
cd "$(dirname "$0")"
# gmsh: the spherical shell in MSH 4.1 and 2.2, ASCII and binary.
gmsh -3 shell.geo -format msh41 -o shell.msh >/dev/null
gmsh -3 shell.geo -format msh41 -bin -o shell-bin.msh >/dev/null
gmsh -3 shell.geo -format msh22 -o shell22.msh >/dev/null
gmsh -3 shell.geo -format msh22 -bin -o shell22-bin.msh >/dev/null
# TetGen: the unit cube tetrahedralised, from cube.off (points numbered from 0, with the
# boundary .face) and from cube.poly (numbered from 1).
tetgen -pq1.5a0.02Q cube.off >/dev/null
for x in node ele face; do mv cube.1.$x cube-tetgen.$x; done
rm -f cube.1.*
tetgen -pq1.5a0.05Q cube.poly >/dev/null
for x in node ele; do mv cube.1.$x cube-tetgen1.$x; done
rm -f cube.1.*
# VTK 9's own writers: the shell as ParaView saves it (.vtu, appended raw zlib-compressed
# data) and as the legacy writer does (.vtk BINARY, file version 5.1).
/usr/bin/python3 - <<'PY'
import meshio, vtk
m = meshio.read("shell.msh")
grid = vtk.vtkUnstructuredGrid()
pts = vtk.vtkPoints()
pts.SetDataTypeToDouble()
for p in m.points:
    pts.InsertNextPoint(*p)
grid.SetPoints(pts)
for block in m.cells:
    if block.type == "tetra":
        for c in block.data:
            grid.InsertNextCell(vtk.VTK_TETRA, 4, [int(i) for i in c])
w = vtk.vtkXMLUnstructuredGridWriter()
w.SetFileName("shell-appended-zlib.vtu")
w.SetInputData(grid)
w.SetDataModeToAppended()
w.EncodeAppendedDataOff()
w.SetCompressorTypeToZLib()
w.Write()
w = vtk.vtkUnstructuredGridWriter()
w.SetFileName("shell-vtk-binary.vtk")
w.SetInputData(grid)
w.SetFileTypeToBinary()
w.Write()
PY
