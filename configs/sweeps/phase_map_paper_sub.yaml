# The part of the study's phase map that runs on a 2-core machine (docs/study.md, The phase map):
# theta_c over T0 in {0.3, 0.4, 0.5} and A/T0 in {0, 0.3, 0.6, 0.9} on the study's 10 cm slab,
# 2 seeds, each refined on k = 2, 3, 4 square cells across the thinnest cortex with columns that
# follow the thickness and the scene's perturbation (band-limited, the same field on every mesh, at
# a = 5e-5: docs/perturbation.md), so that gyrify sweep reduce extrapolates every point to the
# refined mesh with an error bar (/theta_c_extrapolated, /theta_c_error). Each run stops three
# steps past theta_c (no state at theta = 2.5, no theta_bifurcation search:
# configs/sweeps/phase_map_paper.yaml has both).
# 72 runs:
#   gyrify sweep run configs/sweeps/phase_map_paper_sub.yaml -j 2
#   gyrify sweep reduce configs/sweeps/phase_map_paper_sub.yaml
#   tools/plot_phase_map.py sweeps/phase_map_paper_sub/phase_map.h5
# or tools/reproduce.py phase_map.
scene: ../paper/inhomogeneous.yaml
set:
  mesh.order: 1  # the order of the measurement docs quote (docs/accuracy.md)
  mesh.columns: follow_thickness
  mesh.cells_x: 0
  growth.stop_after_onset: 3
  observables.compute: [curvature]
  output.fields_every: 0
  output.checkpoint_every: 10
axes:
  - {key: geometry.thickness.base, values: [0.3, 0.4, 0.5]}
  - {key: A_over_T0, values: [0.0, 0.3, 0.6, 0.9]}
  - {key: effects.noise.seed, values: [1, 2]}
  - {key: mesh.cells_across, values: [2, 3, 4]}
combine: product
output: sweeps/phase_map_paper_sub
resources: {ranks: 1, time: "00:30:00", throttle: 16, mpi: pmix}
