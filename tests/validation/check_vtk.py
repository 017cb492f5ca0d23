#!/usr/bin/env python3
"""Loads the sample files of vtk_sample_writer with the real VTK library and checks point counts,
array names, types and values, cells and the .pvd index. Exit status 0 only when everything
matches; any failure (including a missing VTK module) exits 1 with a message.

Usage: check_vtk.py <folder written by vtk_sample_writer>
The expected values follow the formulas in tests/validation/vtk_sample_writer.cpp.
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    import vtk
except ImportError as exc:
    print(f"check_vtk: FAILED: cannot import the VTK Python module with {sys.executable} ({exc}); "
          "install python3-vtk9 (tools/install_deps.sh)")
    sys.exit(1)

PARTICLES = 20
SKIP_EVERY = 5
FLUID = 3

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


class ErrorCatcher:
    """Records VTK error and warning events so that a reader problem cannot pass silently."""

    def __init__(self):
        self.events = []

    def __call__(self, caller, event):
        self.events.append(f"{caller.GetClassName()}: {event}")


def load_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    catcher = ErrorCatcher()
    reader.AddObserver("ErrorEvent", catcher)
    reader.AddObserver("WarningEvent", catcher)
    reader.SetFileName(path)
    reader.Update()
    check(not catcher.events, f"{path}: VTK reported {catcher.events}")
    check(reader.GetErrorCode() == 0, f"{path}: reader error code {reader.GetErrorCode()}")
    return reader.GetOutput()


def check_array(data, path, name, vtk_type, components, expected):
    arr = data.GetArray(name)
    if not check(arr is not None, f"{path}: no array {name}"):
        return
    check(arr.GetDataType() == vtk_type,
          f"{path}: {name} is {arr.GetDataTypeAsString()}, expected type code {vtk_type}")
    check(arr.GetNumberOfComponents() == components,
          f"{path}: {name} has {arr.GetNumberOfComponents()} components, expected {components}")
    check(arr.GetNumberOfTuples() == len(expected),
          f"{path}: {name} has {arr.GetNumberOfTuples()} tuples, expected {len(expected)}")
    for j, value in enumerate(expected[:arr.GetNumberOfTuples()]):
        got = arr.GetTuple(j)
        want = tuple(value) if isinstance(value, (tuple, list)) else (value,)
        if not check(got == want, f"{path}: {name}[{j}] = {got}, expected {want}"):
            break


def check_particles(path):
    out = load_vtp(path)
    kept = [i for i in range(PARTICLES) if i % SKIP_EVERY != SKIP_EVERY - 1]
    n = len(kept)
    check(out.GetNumberOfPoints() == n, f"{path}: {out.GetNumberOfPoints()} points, expected {n}")
    check(out.GetNumberOfVerts() == n, f"{path}: {out.GetNumberOfVerts()} verts, expected {n}")
    if out.GetPoints() is not None:
        check(out.GetPoints().GetDataType() == vtk.VTK_DOUBLE, f"{path}: points are not Float64")
    for j, i in enumerate(kept):
        want = (0.1 * i, 0.25, -0.5 * i + 1e-9)  # same IEEE operations as the writer
        got = out.GetPoint(j)
        if not check(got == want, f"{path}: point {j} = {got}, expected {want}"):
            break
        cell = out.GetCell(j)
        if not check(cell.GetNumberOfPoints() == 1 and cell.GetPointId(0) == j,
                     f"{path}: vertex cell {j} does not hold point {j}"):
            break
    pd = out.GetPointData()
    names = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
    check(names == sorted(["Idp", "Type", "Mk", "Vel", "Rhop", "Normal", "NormalEst", "SurfaceOffset", "Mass"]),
          f"{path}: point arrays {names}")
    check_array(pd, path, "Idp", vtk.VTK_UNSIGNED_INT, 1, [1000 + i for i in kept])
    check_array(pd, path, "Type", vtk.VTK_UNSIGNED_CHAR, 1, [i % 4 for i in kept])
    check_array(pd, path, "Mk", vtk.VTK_UNSIGNED_SHORT, 1, [2 + i % 5 for i in kept])
    check_array(pd, path, "Vel", vtk.VTK_FLOAT, 3, [(i, -0.5 * i, 0.25 * i) for i in kept])
    check_array(pd, path, "Rhop", vtk.VTK_FLOAT, 1, [1000.0 + i for i in kept])
    check_array(pd, path, "Normal", vtk.VTK_FLOAT, 3,
                [(0, 0, 0) if i % 4 == FLUID else (1, 0, 0) for i in kept])
    check_array(pd, path, "NormalEst", vtk.VTK_FLOAT, 3, [(0, 0, 0.5 * i) for i in kept])
    check_array(pd, path, "SurfaceOffset", vtk.VTK_FLOAT, 1, [0.25 * i for i in kept])
    check_array(pd, path, "Mass", vtk.VTK_FLOAT, 1, [0.125 * (i + 1) for i in kept])
    return n


def check_empty(path):
    out = load_vtp(path)
    check(out.GetNumberOfPoints() == 0, f"{path}: {out.GetNumberOfPoints()} points, expected 0")
    arr = out.GetPointData().GetArray("Idp")
    check(arr is not None and arr.GetNumberOfTuples() == 0, f"{path}: Idp missing or not empty")
    return 0


def check_mesh(path):
    out = load_vtp(path)
    check(out.GetNumberOfPoints() == 4, f"{path}: {out.GetNumberOfPoints()} points, expected 4")
    check(out.GetNumberOfLines() == 2, f"{path}: {out.GetNumberOfLines()} lines, expected 2")
    check(out.GetNumberOfPolys() == 4, f"{path}: {out.GetNumberOfPolys()} polys, expected 4")
    # vtkPolyData numbers cells verts, lines, polys, strips.
    expected_cells = [(0, 1), (2, 3), (0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    check(out.GetNumberOfCells() == len(expected_cells), f"{path}: {out.GetNumberOfCells()} cells")
    for k, ids in enumerate(expected_cells[:out.GetNumberOfCells()]):
        cell = out.GetCell(k)
        got = tuple(cell.GetPointId(m) for m in range(cell.GetNumberOfPoints()))
        check(got == ids, f"{path}: cell {k} = {got}, expected {ids}")
    check_array(out.GetCellData(), path, "Mk", vtk.VTK_INT, 1, [11, 12, 21, 22, 23, 24])
    check(out.GetPoint(3) == (0.0, 0.0, 1.0), f"{path}: point 3 = {out.GetPoint(3)}")
    return 4


CHECKERS = {"particles.vtp": check_particles, "empty.vtp": check_empty, "mesh.vtp": check_mesh}
EXPECTED_SERIES = [(0.0, "particles.vtp"), (0.5, "empty.vtp"), (1.25, "mesh.vtp")]


def check_series(folder):
    pvd = os.path.join(folder, "series.pvd")
    root = ET.parse(pvd).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection",
          f"{pvd}: root is {root.tag} type {root.get('type')}")
    datasets = root.findall("./Collection/DataSet")
    series = [(float(d.get("timestep")), d.get("file")) for d in datasets]
    check(series == EXPECTED_SERIES, f"{pvd}: data sets {series}, expected {EXPECTED_SERIES}")
    # Every referenced file must load (relative to the .pvd's folder, as ParaView resolves it).
    for _, name in series:
        path = os.path.join(os.path.dirname(pvd), name)
        if check(os.path.isfile(path), f"{pvd}: references missing file {name}"):
            CHECKERS[name](path) if name in CHECKERS else load_vtp(path)


def main():
    if len(sys.argv) != 2:
        print("usage: check_vtk.py <folder>")
        return 1
    folder = sys.argv[1]
    for name, checker in CHECKERS.items():
        checker(os.path.join(folder, name))
    check_series(folder)
    if failures:
        print(f"check_vtk: FAILED ({len(failures)} problems), VTK {vtk.vtkVersion.GetVTKVersion()}:")
        for f in failures:
            print("  " + f)
        return 1
    print(f"check_vtk: OK, VTK {vtk.vtkVersion.GetVTKVersion()} read particles, mesh, empty and "
          "series files as written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
