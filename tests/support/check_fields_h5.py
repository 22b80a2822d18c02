#!/usr/bin/env python3
"""Opens a fields file (docs/formats.md, "Fields") with h5py and checks what another program
would rely on: the shapes of the datasets and that the text attributes read as str.

    check_fields_h5.py FILE.h5      (exit 0: all good; the failures are printed otherwise)
"""
import sys

import h5py

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


with h5py.File(sys.argv[1], "r") as f:
    shape = tuple(int(n) for n in f["grid"].attrs["shape"])
    nx, ny, nz = shape
    check(len(f["grid"].attrs["origin"]) == 3, "/grid origin has 3 values")
    check(len(f["grid"].attrs["spacing"]) == 3, "/grid spacing has 3 values")
    check(isinstance(f["grid"].attrs["unit"], str), "/grid unit is a str")
    check(f["fields/occupancy"].shape == shape, "/fields/occupancy is (nx, ny, nz)")
    check(f["fields/velocity"].shape == shape + (3,), "/fields/velocity is (nx, ny, nz, 3)")
    check(f["fields/speed"].shape == shape, "/fields/speed is (nx, ny, nz)")
    check(f["fields/phi_small"].shape == shape, "/fields/phi_small is (nx, ny, nz)")
    for name, unit in (("occupancy", "1"), ("velocity", "mm ms-1"), ("speed", "mm ms-1"),
                       ("phi_small", "1")):
        u = f["fields"][name].attrs["unit"]
        check(isinstance(u, str) and u == unit, f"/fields/{name} unit is the str {unit!r}")
    prov = f["fields/occupancy"].attrs["provenance"]
    check(isinstance(prov, str) and prov.startswith("program: "), "provenance is a str")
    species = f["fields"].attrs["species"]
    check(isinstance(species, str), "/fields species is a str")
    for name in species.split(","):
        check(f[f"fields/species/{name}/occupancy"].shape == shape, f"species {name} occupancy")
    for plane, dims in (("xy", (nx, ny)), ("zy", (nz, ny)), ("xz", (nx, nz))):
        g = f["projections"][plane]
        check(g.attrs["axes"] == ",".join(plane), f"/projections/{plane} axes")
        check(g["occupancy"].shape == dims, f"/projections/{plane}/occupancy is {dims}")
        check(g["velocity"].shape == dims + (3,), f"/projections/{plane}/velocity")
    for axis, n in (("x", nx), ("y", ny), ("z", nz)):
        g = f["profiles"][axis]
        check(g.attrs["axes"] == axis, f"/profiles/{axis} axes")
        check(g["phi_small"].shape == (n,), f"/profiles/{axis}/phi_small is ({n},)")
    check(isinstance(f["fields"].attrs["weight"], str), "/fields weight is a str")
    check(float(f["indices"].attrs["lacey"][0]) == 0.8125, "/indices lacey")
    check(f["indices/axial_centre_of_mass"].attrs["unit"] == "mm", "centre of mass unit")
    check(f["xdmf/occupancy"].shape == (nz, ny, nx), "/xdmf/occupancy is (nz, ny, nx)")

for what in failures:
    print("FAIL", what)
sys.exit(1 if failures else 0)
