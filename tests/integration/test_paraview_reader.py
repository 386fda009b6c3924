#!/usr/bin/env pvpython
"""A folded result opened with ParaView's own default reader (docs/observables.md, Opening a
result in ParaView), headless, as a user's ParaView 5.11 (Debian's python3-paraview) opens it.

  pvpython test_paraview_reader.py GYRIFY WORKDIR

Runs the quickstart scene at level 10 to theta = 2.5 (folded, fields every 10 steps), and with
biquadratic cells (mesh.order 2, XDMF Quadrilateral_9, VTK's biquadratic quad) at level 8, opens
OUT.xdmf with OpenDataFile (whatever reader ParaView picks for .xdmf), steps through every stored
time and checks against the HDF5 file read independently with h5py: the reader is Xdmf3ReaderS;
every time step is there; each has the mesh's cell count, the seam's extra nodes, the bounds of
the deformed slab computed from /mesh and /fields/displacement with the seam unwrapped, no cell
wider than a few columns (the periodic seam's cells would span the slab), the region of every
cell, the displacement of every node, and the stress state of every cell (docs/observables.md,
Stress fields): the Cauchy stress as a 6-component symmetric tensor (xx, yy, zz, xy, yz, xz)
equal to /fields/cauchy_stress, pressure, von_mises, elastic_J and growth equal to their
/fields/ datasets, and those consistent with each other (pressure and von Mises from the
components, growth theta in the gray matter and 1 in the white). Then the critical mode at
theta_bifurcation (docs/observables.md, The critical mode) of the bilayer box
(configs/accuracy/bilayer_box.yaml, 2 cells across): the point array critical_mode of every time
step equals /bifurcation/mode, a vector of 2 components whose v_y on the top surface peaks at
+1. Exit status 0 when every check passes.
"""
import os
import subprocess
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile
from vtk.util.numpy_support import vtk_to_numpy

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def expected(f, k, width):
    """Deformed positions of the mesh's cells' nodes [n_cells][4][2], the seam unwrapped, from
    /mesh and /fields only (independent of /viz)."""
    X, cells = f["/mesh/nodes"][()], f["/mesh/cells"][()]
    polys = (X + f["/fields/displacement"][k])[cells]
    ref = X[cells][:, :, 0]
    seam = ref.max(axis=1) - ref.min(axis=1) > 0.5 * width
    polys[:, :, 0] += np.where((ref < 0.5 * width) & seam[:, None], width, 0.0)
    return polys


def stress_matches(grid, f, k, theta, region):
    """The cell arrays of the stress state at stored field k against the HDF5 file, read by h5py;
    the largest relative inconsistency of pressure and von Mises with the components."""
    cells = grid.GetCellData()
    if cells.GetArray("cauchy_stress") is None or "/fields/cauchy_stress" not in f:
        return False, float("inf")
    sigma = f["/fields/cauchy_stress"][k]  # xx, yy, xy, zz
    tensor = vtk_to_numpy(cells.GetArray("cauchy_stress"))
    ok = tensor.shape == (len(sigma), 6)
    ok = ok and np.array_equal(tensor, np.column_stack([sigma[:, 0], sigma[:, 1], sigma[:, 3], sigma[:, 2],
                                                        np.zeros(len(sigma)), np.zeros(len(sigma))]))
    scalars = {}
    for name in ("pressure", "von_mises", "elastic_J", "growth"):
        array = cells.GetArray(name)
        scalars[name] = vtk_to_numpy(array) if array is not None else None
        ok = ok and scalars[name] is not None and np.array_equal(scalars[name], f["/fields/" + name][k])
    if not ok:
        return False, float("inf")
    xx, yy, xy, zz = sigma.T
    p = -(xx + yy + zz) / 3.0
    vm = np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * xy ** 2)
    scale = np.abs(sigma).max() + 1e-300
    err = max(np.abs(scalars["pressure"] - p).max(), np.abs(scalars["von_mises"] - vm).max()) / scale
    growth_ok = np.array_equal(scalars["growth"], np.where(region == 1, theta, 1.0))
    return growth_ok and bool(np.all(scalars["elastic_J"] > 0.0)), err


def main():
    gyrify, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    check_folded(gyrify, work, 1, 10)
    check_folded(gyrify, work, 2, 8)  # biquadratic cells (Quadrilateral_9): 4x the nodes of order 1 at level 8
    check_mode(gyrify, work)
    return 1 if failures else 0


def check_folded(gyrify, work, order, level):
    """The folded quickstart scene of element order `order` as ParaView reads it."""
    h5, xdmf = os.path.join(work, f"folded{order}.h5"), os.path.join(work, f"folded{order}.xdmf")
    subprocess.run([gyrify, "run", os.path.join(REPO, "configs/scenes/quickstart.yaml"), "-o", h5, "--quiet",
                    "--set", f"mesh.level={level}", "--set", f"mesh.order={order}", "--set", "output.fields_every=10"],
                   check=True)
    reader = OpenDataFile(os.path.abspath(xdmf))
    check(reader is not None and reader.GetXMLName() == "Xdmf3ReaderS",
          f"ParaView's default reader for .xdmf: {reader.GetXMLName() if reader else None}")
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    with h5py.File(h5, "r") as f:
        thetas = f["/fields/theta"][()]
        width = float(f["/scene"][()].decode().split("width:")[1].split()[0])
        cells_h5, region_h5 = f["/mesh/cells"][()], f["/mesh/region"][()]
        n_nodes = len(f["/mesh/nodes"])
        columns = int(np.sum(np.isclose(f["/mesh/nodes"][:, 1], 0.0)))  # nodes of the bottom row
        per_cell = cells_h5.shape[1]
        check(per_cell == (order + 1) ** 2, f"order {order}: /mesh/cells has {per_cell} nodes per cell")
        node_rows = order * (len(cells_h5) // (columns // order)) + 1
        check(len(times) == len(thetas) and np.allclose(times, thetas), f"{len(times)} times = /fields/theta")
        check(abs(thetas[-1] - 2.5) < 1e-9 and len(thetas) > 10, f"folded result to theta = {thetas[-1]:.6g}")
        worst, worst_stress = 0.0, 0.0
        for k, t in enumerate(times):
            reader.UpdatePipeline(t)
            grid = servermanager.Fetch(reader)
            points = vtk_to_numpy(grid.GetPoints().GetData())[:, :2]
            conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, per_cell)
            want = expected(f, k, width)
            got = points[conn]
            ok = grid.GetNumberOfCells() == len(cells_h5) and grid.GetNumberOfPoints() == n_nodes + node_rows
            ok = ok and np.allclose(got, want, rtol=0, atol=1e-12)
            b = grid.GetBounds()
            ok = ok and np.allclose([b[0], b[1], b[2], b[3]], [want[..., 0].min(), want[..., 0].max(),
                                                              want[..., 1].min(), want[..., 1].max()], atol=1e-12)
            region = vtk_to_numpy(grid.GetCellData().GetArray("region"))
            ok = ok and np.array_equal(region, region_h5)
            u = vtk_to_numpy(grid.GetPointData().GetArray("displacement"))
            ok = ok and np.allclose(u[:n_nodes], f["/fields/displacement"][k], rtol=0, atol=0)
            widest = float((got[..., 0].max(axis=1) - got[..., 0].min(axis=1)).max()) / (order * width / columns)
            worst = max(worst, widest)
            if not ok or widest > 4.0:
                check(False, f"theta = {t}: cells, nodes, positions, bounds, region, displacement, widest {widest:.2f}")
            stress_ok, stress_err = stress_matches(grid, f, k, thetas[k], region_h5)
            worst_stress = max(worst_stress, stress_err)
            if not stress_ok or stress_err > 1e-13:
                check(False, f"theta = {t}: cell arrays cauchy_stress, pressure, von_mises, elastic_J, growth "
                      f"(inconsistency {stress_err:.2e})")
        check(worst <= 4.0, f"order {order}, every time step: the widest cell spans {worst:.2f} columns (the seam's "
              f"would span {columns // order})")
        check(worst_stress <= 1e-13, "every time step: the stress state of every cell as in /fields/, pressure and "
              f"von Mises consistent with the components to {worst_stress:.1e}")
        folded = f["/fields/von_mises"][-1][region_h5 == 1]
        print(f"von Mises in the gray matter at theta = {times[-1]}: {folded.min():.4f} .. {folded.max():.4f}")
        print(f"order {order}: {len(times)} time steps, {len(cells_h5)} cells, {grid.GetNumberOfPoints()} nodes "
              f"(cell type {grid.GetCellType(0)}); bounds at theta = {times[-1]}: x {b[0]:.4f} .. {b[1]:.4f}, "
              f"y {b[2]:.4f} .. {b[3]:.4f} cm")


def check_mode(gyrify, work):
    """The critical mode of a small bilayer box as ParaView reads it, against /bifurcation/mode."""
    h5, xdmf = os.path.join(work, "box.h5"), os.path.join(work, "box.xdmf")
    subprocess.run([gyrify, "run", os.path.join(REPO, "configs/accuracy/bilayer_box.yaml"), "-o", h5, "--quiet",
                    "--set", "mesh.cells_across=2"], check=True)
    reader = OpenDataFile(os.path.abspath(xdmf))
    reader.UpdatePipelineInformation()
    with h5py.File(h5, "r") as f:
        mode = f["/bifurcation/mode"][()]
        X = f["/mesh/nodes"][()]
        wavelength = f.attrs["theta_bifurcation_wavelength"]
    top = np.isclose(X[:, 1], X[:, 1].max())
    check(mode.shape == (len(X), 2) and np.any(mode[top, 1] == 1.0) and np.abs(mode[top, 1]).max() < 1.0 + 1e-6,
          f"/bifurcation/mode: [{len(X)}][2], v_y = 1 at a crest, |v_y| up to {np.abs(mode[top, 1]).max():.15g}")
    times = reader.TimestepValues
    for t in times if isinstance(times, (list, tuple)) or hasattr(times, "__len__") else [times]:
        reader.UpdatePipeline(t)
        grid = servermanager.Fetch(reader)
        array = grid.GetPointData().GetArray("critical_mode")
        got = vtk_to_numpy(array) if array is not None else None
        check(got is not None and got.shape == (grid.GetNumberOfPoints(), 2) and
              np.array_equal(got[:len(X)], mode), f"theta = {t}: the point array critical_mode is /bifurcation/mode")
    print(f"bilayer box, 2 cells across: theta_bifurcation_wavelength {wavelength} cm; critical_mode read at "
          f"{len(times) if hasattr(times, '__len__') else 1} time(s)")


if __name__ == "__main__":
    sys.exit(main())
