# The study's phase map (docs/physics.md, The runs of the study; docs/study.md, The phase map):
# T0 in [0.1, 0.5] by 0.05 and A/T0 in [0, 0.9] by 0.1 on the 10 cm slab with one thickness
# period, 3 seeds per point, each on k = 4, 6, 8 square cells across the thinnest cortex with
# columns that follow the thickness and the scene's perturbation (band-limited, the same field on
# every mesh, at a = 5e-5: docs/perturbation.md), so that gyrify sweep reduce extrapolates
# theta_c, theta_bifurcation, <lambda> and the fold count at theta = 2.5 to the refined mesh with
# an error bar at every point: 9 x 10 x 3 x 3
# = 810 runs, each to theta = 2.5 with every observable. docs/study.md gives the measured cost
# per point (up to about 770 000 cells at T0 = 0.1, A = 0.9 T0, k = 8) and the core-hours. On a
# SLURM cluster:
#   gyrify sweep expand configs/sweeps/phase_map_paper.yaml
#   sbatch sweeps/phase_map_paper/sweep.sbatch
#   gyrify sweep status configs/sweeps/phase_map_paper.yaml
#   gyrify sweep reduce configs/sweeps/phase_map_paper.yaml
#   tools/plot_phase_map.py sweeps/phase_map_paper/phase_map.h5
# Set resources.partition and resources.account for your cluster (or pass them to sbatch).
# configs/sweeps/phase_map_paper_sub.yaml is the part that runs on a 2-core machine.
scene: ../paper/inhomogeneous.yaml
set:
  mesh.order: 1  # the order of the measurement docs quote (docs/accuracy.md)
  mesh.columns: follow_thickness
  mesh.cells_x: 0
  output.fields_every: 0
  output.checkpoint_every: 10
axes:
  - {key: geometry.thickness.base, range: {from: 0.1, to: 0.5, step: 0.05}}
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, step: 0.1}}
  - {key: effects.noise.seed, values: [1, 2, 3]}
  - {key: mesh.cells_across, values: [4, 6, 8]}
combine: product
output: sweeps/phase_map_paper
resources: {ranks: 8, time: "12:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
