#!/usr/bin/env python3
"""A 2 x 2 phase map refined on two meshes, through the whole pipeline (issue: the study at its own
resolution): gyrify sweep expand, run, reduce, then tools/plot_phase_map.py. Checks the map's
structure (axes, per-seed and per-resolution datasets of the right shapes, every point done),
the error-bar datasets against their definition (two meshes: the line through both, its error at
least the correction, jobs/Extrapolation.hpp), the seeds' spread against the per-seed values,
the physics (a cortex twice as uneven folds earlier, at each T0) and the figure files.

  test_phase_map_pipeline.py GYRIFY WORKDIR
"""
import os
import shutil
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gyrify_result as gr  # noqa: E402

SWEEP = """scene:
  geometry: {width: 4.0, height: 2.0, thickness: {base: 0.3, amplitude: 0.0, period: 4.0}}
  mesh: {columns: follow_thickness}
  growth: {start: 1.0, stop: 2.0, step: 0.02, stop_after_onset: 2}
  effects: {noise: {kind: band_limited}}
  observables: {compute: [curvature]}
  output: {fields_every: 0}
axes:
  - {key: geometry.thickness.base, values: [0.3, 0.4]}
  - {key: A_over_T0, values: [0.0, 0.6]}
  - {key: effects.noise.seed, values: [1, 2]}
  - {key: mesh.cells_across, values: [2, 3]}
combine: product
output: map
"""


def run(cmd, cwd):
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited with {out.returncode}:\n{out.stdout}\n{out.stderr}")
    return out.stdout


def main():
    gyrify, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(os.path.join(work, "map.yaml"), "w") as f:
        f.write(SWEEP)
    run([gyrify, "sweep", "expand", "map.yaml"], work)
    run([gyrify, "sweep", "run", "map.yaml", "-j", "2", "--quiet"], work)
    run([gyrify, "sweep", "reduce", "map.yaml"], work)
    path = os.path.join(work, "map", "phase_map.h5")
    m = gr.PhaseMap(path)
    problems = []

    def expect(ok, what):
        if not ok:
            problems.append(what)

    expect(np.allclose(m.T0, [0.3, 0.4]) and np.allclose(m.a_axis, [0.0, 0.6]), f"axes {m.T0} {m.a_axis}")
    expect(m.status.shape == (2, 2, 2) and np.all(m.status == gr.point_state.done), f"status {m.status}")
    expect(np.allclose(m.resolution, [2, 3]), f"resolutions {m.resolution}")
    q = "theta_c"
    for name, shape in ((m.by_resolution[q], (2, 2, 2)), (m.per_seed[q], (2, 2, 2)), (m.extrapolated[q], (2, 2)),
                        (m.error[q], (2, 2)), (m.std[q], (2, 2)), (m.h, (2, 2, 2))):
        expect(name.shape == shape, f"a dataset of shape {name.shape}, expected {shape}")
    expect(np.all(np.isfinite(m.by_resolution[q])), f"theta_c not reached somewhere: {m.by_resolution[q]}")
    # The finest mesh's seed means and spread, from the per-seed values.
    expect(np.allclose(m.mean[q], m.per_seed[q].mean(axis=2)), "mean is not the seeds' mean")
    expect(np.allclose(m.std[q], m.per_seed[q].std(axis=2, ddof=1)), "std is not the seeds' sample deviation")
    expect(np.allclose(m.mean[q], m.by_resolution[q][1]), "the plain map is not the finest mesh's")
    # Two meshes: the line through (h, v) of both; h = (T0 - A) / k.
    h, v = m.h, m.by_resolution[q]
    expect(np.allclose(h[0] / h[1], 1.5), f"cell sizes {h}")
    line = v[1] - (v[0] - v[1]) * h[1] / (h[0] - h[1])
    expect(np.allclose(m.extrapolated[q], line, atol=1e-9), f"extrapolated {m.extrapolated[q]} against {line}")
    expect(np.all(m.method[q] == gr.extrapolation_method.linear), f"methods {m.method[q]}")
    expect(np.all(m.error[q] >= np.abs(line - v[1]) - 1e-12), f"errors {m.error[q]} below the corrections")
    # An uneven cortex (A = 0.6 T0) folds earlier than the even one, on both meshes.
    expect(np.all(v[:, :, 1] < v[:, :, 0]), f"theta_c does not fall with A: {v}")
    out = run([sys.executable, os.path.join(ROOT, "tools", "plot_phase_map.py"), path, "-o", os.path.join(work, "fig")],
              work)
    for suffix in ("_map.png", "_cuts.png"):
        png = os.path.join(work, "fig" + suffix)
        with open(png, "rb") as f:
            expect(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{png} is not a PNG")
    rows = [line for line in out.splitlines() if line.startswith("| 0.")]
    expect(len(rows) == 2 and all(r.count("±") == 4 for r in rows), "table rows:\n" + out)
    print(out)
    if problems:
        print("\n".join(problems))
        return 1
    print("phase map pipeline: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
