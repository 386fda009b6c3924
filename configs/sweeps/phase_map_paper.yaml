# The study's phase map (docs/physics.md, The runs of the study): theta_c over T0 in [0.1, 0.5] and A/T0 in [0, 0.9]
# on the 10 cm slab with one thickness period, 3 seeds per point: 9 x 10 x 3 = 270 runs at the
# cluster resolution of about 2^16 cells, each stopped 3 steps after theta_c, with the
# bifurcation search of the unfolded branch. On a SLURM cluster:
#   gyrify sweep expand configs/sweeps/phase_map_paper.yaml
#   sbatch sweeps/phase_map_paper/sweep.sbatch
#   gyrify sweep status configs/sweeps/phase_map_paper.yaml
#   gyrify sweep reduce configs/sweeps/phase_map_paper.yaml
# Set resources.partition and resources.account for your cluster (or pass them to sbatch).
scene: ../paper/inhomogeneous.yaml
set:
  mesh.level: 16
  mesh.gray_cells: 6
  growth.stop_after_onset: 3
  output.fields_every: 0
  output.checkpoint_every: 10
axes:
  - {key: geometry.thickness.base, range: {from: 0.1, to: 0.5, step: 0.05}}
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, step: 0.1}}
  - {key: effects.noise.seed, values: [1, 2, 3]}
combine: product
output: sweeps/phase_map_paper
resources: {ranks: 8, time: "04:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
