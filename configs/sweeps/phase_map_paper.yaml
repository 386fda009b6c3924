# The study's phase map (docs/physics.md, The runs of the study; docs/study.md, The phase map):
# theta_c and theta_bifurcation over T0 in [0.1, 0.5] by 0.05 and A/T0 in [0, 0.9] by 0.1 on the
# study's 10 cm slab with one thickness period, on the self-similar family of biquadratic meshes
# with k = 2 and 3 square cells across the thinnest cortex (columns that follow the thickness),
# the study's band-limited perturbation (the same field on every mesh, docs/perturbation.md),
# grown in coarse steps on the stable branch and in the study's 0.01 from the onset on, and
# stopped one step after theta_c (located to 2.5e-4). Seed 1 here; seeds 2 and 3 (k = 2, theta_c only) are
# phase_map_paper_seeds.yaml, and phase_map_paper_order.yaml adds k = 4 where it is cheap, to
# measure the order of convergence. tools/study/phase_map.py turns the three into
# docs/data/phase_map.csv with its error bars (docs/phase_map.md); 180 runs. On this machine:
#   gyrify sweep run configs/sweeps/phase_map_paper.yaml -j 2     (resumable; docs/phase_map.md has the cost)
# On a SLURM cluster:
#   gyrify sweep expand configs/sweeps/phase_map_paper.yaml
#   sbatch sweeps/phase_map_paper/sweep.sbatch
#   gyrify sweep reduce configs/sweeps/phase_map_paper.yaml
# Set resources.partition and resources.account for your cluster (or pass them to sbatch).
scene: ../paper/inhomogeneous.yaml
set:
  mesh.columns: follow_thickness
  mesh.cells_x: 0
  mesh.max_aspect: 16  # white cells deep in the substrate up to 16 times taller than wide: 36 % fewer cells at T0 = 0.1, A = 0.9 T0, the same brackets as 8 (rows 0.5 to 0.15 ran with 8; docs/phase_map.md, The cost)
  growth.max_step: 0.08
  growth.stop_after_onset: 1
  observables.compute: [curvature, bifurcation]
  observables.onset_bracket: 2.5e-4
  output.fields_every: 0
  output.checkpoint_every: 5
  solver.linear.method: direct  # the factorisation (and its inertia) also above auto's 500 000 unknowns: T0 = 0.1, A = 0.9 T0, k = 3 has 972 792
axes:
  - {key: geometry.thickness.base, values: [0.50, 0.45, 0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10]}  # the thinnest (dearest) last
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, step: 0.1}}
  - {key: effects.noise.seed, values: [1]}
  - {key: mesh.cells_across, values: [2, 3]}
combine: product
output: sweeps/phase_map_paper
resources: {ranks: 1, time: "02:00:00", throttle: 64, mpi: pmix, signal_lead: 300}
