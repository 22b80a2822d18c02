#!/usr/bin/env python3
"""Opens the .xdmf of a fields file with VTK's XDMF readers (as ParaView does) and checks the
grid and every cell against the values the test wrote: cell (i, j, k) of the fields file holds

    occupancy = i + 10 j + 100 k,  velocity = (i + 0.25, j + 0.5, k + 0.75),
    speed = NaN at cell (1, 2, 3), else 1 + i j k,   phi_small = 0.001 (i + 10 j + 100 k).

    check_xdmf.py FILE.xdmf NX NY NZ OX OY OZ DX DY DZ

Runs under /usr/bin/python3 with VTK's modules (Debian: python3-paraview) or under pvpython.
Exit 0: every reader agrees; 1: a check failed; 77: no XDMF reader is installed.
"""
import math
import sys

try:
    from vtkmodules.vtkIOXdmf2 import vtkXdmfReader
    from vtkmodules.vtkIOXdmf3 import vtkXdmf3Reader
except ImportError as e:
    print(f"no XDMF reader: {e}")
    sys.exit(77)

path = sys.argv[1]
n = [int(v) for v in sys.argv[2:5]]
origin = [float(v) for v in sys.argv[5:8]]
spacing = [float(v) for v in sys.argv[8:11]]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


for reader_class in (vtkXdmfReader, vtkXdmf3Reader):
    name = reader_class.__name__
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutputDataObject(0)
    if data is None or not data.IsA("vtkDataSet"):
        failures.append(f"{name}: no data set read")
        continue
    cells = data.GetNumberOfCells()
    check(cells == n[0] * n[1] * n[2], f"{name}: {cells} cells, expected {n[0] * n[1] * n[2]}")
    bounds = data.GetBounds()
    for a in range(3):
        lo, hi = origin[a], origin[a] + n[a] * spacing[a]
        check(close(bounds[2 * a], lo) and close(bounds[2 * a + 1], hi),
              f"{name}: bounds along {'xyz'[a]} {bounds[2 * a]}..{bounds[2 * a + 1]}, "
              f"expected {lo}..{hi}")
    cd = data.GetCellData()
    arrays = {k: cd.GetArray(k) for k in ("occupancy", "velocity", "speed", "phi_small",
                                          "occupancy_small", "occupancy_large1")}
    for k, v in arrays.items():
        check(v is not None, f"{name}: no cell array {k}")
    if failures:
        continue
    check(arrays["velocity"].GetNumberOfComponents() == 3, f"{name}: velocity is not a vector")
    seen = set()
    for c in range(cells):
        b = data.GetCell(c).GetBounds()
        centre = [(b[2 * a] + b[2 * a + 1]) / 2 for a in range(3)]
        i, j, k = (int(math.floor((centre[a] - origin[a]) / spacing[a])) for a in range(3))
        seen.add((i, j, k))
        where = f"{name}: cell at ({centre[0]:g}, {centre[1]:g}, {centre[2]:g}) mm"
        check(arrays["occupancy"].GetValue(c) == i + 10 * j + 100 * k,
              f"{where}: occupancy {arrays['occupancy'].GetValue(c)}, expected {i + 10 * j + 100 * k}")
        check(list(arrays["velocity"].GetTuple3(c)) == [i + 0.25, j + 0.5, k + 0.75],
              f"{where}: velocity {arrays['velocity'].GetTuple3(c)}")
        s = arrays["speed"].GetValue(c)
        check(math.isnan(s) if (i, j, k) == (1, 2, 3) else s == 1 + i * j * k,
              f"{where}: speed {s}")
        check(close(arrays["phi_small"].GetValue(c), 0.001 * (i + 10 * j + 100 * k)),
              f"{where}: phi_small {arrays['phi_small'].GetValue(c)}")
    check(len(seen) == cells, f"{name}: cells overlap")
    print(f"{name}: {cells} cells, bounds {bounds}")

for what in failures[:20]:
    print("FAIL", what)
sys.exit(1 if failures else 0)
