# One point that runs longer than its SLURM time limit allows: SLURM sends SIGUSR1
# resources.signal_lead seconds before the limit, the run checkpoints and exits with 4, the task
# requeues itself and the requeued task resumes. Test slurm_requeue (labels slurm, slow). The
# point takes about 90 s on one core of the development machine: it must outlast the 30 s
# before the signal.
scene:
  geometry: {width: 4.0, height: 2.0, thickness: {base: 0.1, period: 4.0}}
  mesh: {cells_x: 256, gray_cells: 3}
  growth: {start: 1.0, stop: 2.2, step: 0.01}
  output: {fields_every: 0, checkpoint_every: 0}
  observables: {compute: [contour_length, curvature]}
axes:
  - {key: effects.noise.seed, values: [1]}
output: requeue
resources: {ranks: 1, time: "00:02:00", mpi: pmix, signal_lead: 90}
