# The worked example of docs/cluster.md: the small phase map (phase_map_small.yaml) as a SLURM
# array on a cluster whose software comes from environment modules. Edit the resources block to
# your site (partition, account, module names, the MPI plugin), then:
#   gyrify sweep expand configs/sweeps/cluster_example.yaml
#   bash -n sweeps/cluster_example/sweep.sbatch && sbatch --test-only sweeps/cluster_example/sweep.sbatch
#   sbatch sweeps/cluster_example/sweep.sbatch
#   gyrify sweep status configs/sweeps/cluster_example.yaml
#   gyrify sweep reduce configs/sweeps/cluster_example.yaml
scene:  # the scene of phase_map_small.yaml
  geometry:
    width: 10.0
    height: 4.0
    thickness: {base: 0.3, amplitude: 0.0, period: 10.0}
  mesh: {cells_x: 64, gray_cells: 2}  # biquadratic (the default order): the node lattice of 128 x 4 bilinear cells
  growth: {start: 1.0, stop: 2.0, step: 0.01, stop_after_onset: 2}
  output: {fields_every: 0, checkpoint_every: 10}
  observables: {compute: [contour_length, curvature, thickness, spectrum]}
  effects: {noise: {kind: band_limited, amplitude: 5.0e-5}}  # the study's perturbation (docs/perturbation.md)
axes:
  - {key: geometry.thickness.base, values: [0.3, 0.4, 0.5]}
  - {key: A_over_T0, values: [0.0, 0.3, 0.6, 0.9]}
  - {key: effects.noise.seed, values: [1, 2, 3]}
combine: product
output: sweeps/cluster_example
resources:
  ranks: 2
  nodes: 1
  time: "00:30:00"
  memory: 2G
  throttle: 12
  partition: short
  mpi: pmix
  setup:
    - module purge
    - module load gcc/12 openmpi/4.1 hdf5/1.12 trilinos/13.4 mumps/5.5 metis/5.1 yaml-cpp/0.7
    - export OMP_NUM_THREADS=1
  sbatch: [--constraint=avx2, --qos=normal]
