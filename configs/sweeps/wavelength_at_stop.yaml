# The homogeneous fold wavelength at the end of the study's schedule, theta = 2.5
# (docs/wavelength.md, At theta = 2.5): the box of wavelength_refinement.yaml (T = 0.25 cm of
# paper/homogeneous.yaml, L_b = 100 T, H = 40 T, the study's perturbation a = 5e-5), now on the
# default biquadratic cells and grown through the whole schedule, self-contact included. The
# problem is the same for every T in x / T, so <lambda> / T of this box is the slope c of
# <lambda> = c T. Refined on k = 2, 3, 4 square cells across the cortex (self-similar), 3 seeds;
# gyrify sweep reduce extrapolates <lambda> and the fold count at theta = 2.5. 9 runs:
#   tools/study/wavelength_study.py all --sweep configs/sweeps/wavelength_at_stop.yaml -j 2
scene: ../paper/homogeneous.yaml
set:
  geometry.width: 25.0
  geometry.height: 10.0
  mesh.cells_x: 0
  effects.noise.amplitude: 5.0e-5  # the study's perturbation (docs/perturbation.md)
  output.fields_every: 0
  output.checkpoint_every: 10
  observables.compute: [curvature, spectrum, folds]
axes:
  - {key: effects.noise.seed, values: [1, 2, 3]}
  - {key: mesh.cells_across, values: [2, 3, 4]}
output: sweeps/wavelength_at_stop
