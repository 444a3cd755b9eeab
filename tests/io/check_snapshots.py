#!/usr/bin/python3
"""Reads the snapshots of a `madem-dem indent` run with VTK's own legacy reader (python3-vtk9)
and checks them against the LAMMPS dump written at the same step: same particles, positions,
radii and fields; one line per contact, none longer than the contact range (periodic
contacts drawn to the partner's image).

usage: check_snapshots.py OUTPUT_DIR
"""
import csv
import sys
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy
import numpy as np


def read_dump(path):
    lines = Path(path).read_text().splitlines()
    n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    head = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[head].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[head + 1:head + 1 + n]])
    assert data.shape == (n, len(cols)), f"{path}: {data.shape} values, expected {n} x {len(cols)}"
    return {c: data[:, k] for k, c in enumerate(cols)}


def main(out: Path) -> int:
    with open(out / "snapshots.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert rows, "no snapshots listed"
    for row in rows:
        stem = out / "snapshots" / f"snapshot_{int(row['index']):04d}"
        dump = read_dump(stem.with_suffix(".dump"))
        reader = vtk.vtkPolyDataReader()
        reader.SetFileName(str(stem.with_suffix(".vtk")))
        reader.ReadAllScalarsOn()
        reader.ReadAllVectorsOn()
        reader.Update()
        poly = reader.GetOutput()
        n = len(dump["id"])
        assert poly.GetNumberOfVerts() == n, f"{stem}: {poly.GetNumberOfVerts()} vertices, {n} atoms in the dump"
        pts = vtk_to_numpy(poly.GetPoints().GetData())
        pd, cd = poly.GetPointData(), poly.GetCellData()
        ids = vtk_to_numpy(pd.GetArray("id"))[:n]
        assert np.array_equal(ids, dump["id"]), "particle order differs"
        xyz = np.column_stack([dump["x"], dump["y"], dump["z"]])
        assert np.allclose(pts[:n], xyz, rtol=1e-9, atol=1e-9), "positions differ"
        for vname, dname in [("radius_nm", "radius"), ("u_z_nm", "u_z"), ("von_mises_strain", "von_mises"),
                             ("coordination", "coordination")]:
            assert np.allclose(vtk_to_numpy(pd.GetArray(vname))[:n], dump[dname], rtol=1e-9, atol=1e-12), vname
        assert (dump["von_mises"] >= 0).all()
        n_lines = poly.GetNumberOfLines()
        assert n_lines >= dump["coordination"].sum() / 2, "fewer lines than contacts"
        for name in ["cell_kind", "normal_force_nN", "sliding_force_nN", "bonded", "slipping"]:
            assert cd.GetArray(name).GetNumberOfTuples() == n + n_lines, name
        radius = vtk_to_numpy(pd.GetArray("radius_nm"))
        conn = vtk_to_numpy(poly.GetLines().GetData()).reshape(-1, 3)
        assert (conn[:, 0] == 2).all()
        length = np.linalg.norm(pts[conn[:, 1]] - pts[conn[:, 2]], axis=1)
        reach = radius[conn[:, 1]] + radius[conn[:, 2]] + 2.0
        assert (length < reach).all(), f"a contact line spans {length.max():.3g} nm (periodic image not used?)"
        fn = vtk_to_numpy(cd.GetArray("normal_force_nN"))[n:]
        print(f"{stem.name}: {n} particles, {n_lines} contacts ({(fn > 0).sum()} repulsive, {(fn < 0).sum()} attractive), "
              f"max von Mises {dump['von_mises'].max():.3g}")
    print(f"snapshots agree: {len(rows)} VTK files read by VTK {vtk.vtkVersion.GetVTKVersion()} match their dumps")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1])))
