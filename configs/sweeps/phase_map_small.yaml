# Small phase map of the critical growth theta_c over the base thickness T0 and the amplitude
# A of the thickness modulation (docs/physics.md, The runs of the study), each point with 3 seeds: 3 x 4 x 3 = 36 runs,
# coarse (64 biquadratic columns on the study's 10 cm slab, 2 cells across the cortex), each stopped 2 steps
# after theta_c. About 4 minutes on 2 cores:
#   gyrify sweep run configs/sweeps/phase_map_small.yaml -j 2
#   gyrify sweep reduce configs/sweeps/phase_map_small.yaml
#   tools/plot_phase_map.py sweeps/phase_map_small/phase_map.h5
# theta_bifurcation (observables `bifurcation`) is left out here: its search costs four times the
# run itself; configs/sweeps/phase_map_paper.yaml (the study's map) has it. docs/phase_map.md shows the result.
# T0 starts at 0.3: 64 columns (dx = 0.156 cm, nodes 0.078 cm apart) do not resolve the folds of a thinner cortex at
# A/T0 = 0.9 (T = 0.02 cm at the minimum, wavelength about 0.12 cm), whose theta_c then comes out
# too high; docs/phase_map.md has the mesh study.
scene:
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
output: sweeps/phase_map_small
resources: {ranks: 1, time: "00:15:00", throttle: 8, mpi: pmix}
