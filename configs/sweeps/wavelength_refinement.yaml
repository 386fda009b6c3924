# The homogeneous fold wavelength against the thickness (docs/wavelength.md): the cortex
# T = 0.25 cm of paper/homogeneous.yaml in a box of L_b = 100 T, H = 40 T, read three steps past
# theta_c, where the folds have formed. Box, cells and perturbation scale with T, so the problem
# is the same for every T in x / T and <lambda> = c T holds exactly: the slope c is <lambda> / T
# of this one box (T = 0.1 and 0.5 in their own boxes give its <lambda> / T at equal theta to
# 5e-12; theta_c, and so the step three past it, depends on T). Refined on
# k = 2, 3, 4, 6, 8 square cells across the cortex (mesh.cells_across, self-similar), 3 seeds of
# the study's perturbation; gyrify sweep reduce extrapolates <lambda> and the fold count to the
# refined mesh with an error bar (/wavelength_extrapolated, /wavelength_error). 15 runs:
#   gyrify sweep run configs/sweeps/wavelength_refinement.yaml -j 2
#   gyrify sweep reduce configs/sweeps/wavelength_refinement.yaml
# or tools/study/wavelength_study.py all (this sweep, the amplitude and the scaling checks, and
# the tables of docs/wavelength.md).
scene: ../paper/homogeneous.yaml
set:
  mesh.order: 1  # the order of the measurement docs quote (docs/accuracy.md)
  geometry.width: 25.0
  geometry.height: 10.0
  mesh.cells_x: 0
  effects.noise.amplitude: 5.0e-5  # the study's perturbation (docs/perturbation.md)
  growth.stop_after_onset: 3
  output.fields_every: 0
  observables.compute: [curvature, spectrum, folds]
axes:
  - {key: effects.noise.seed, values: [1, 2, 3]}
  - {key: mesh.cells_across, values: [2, 3, 4, 6, 8]}
output: sweeps/wavelength_refinement
