# The homogeneous fold wavelength at theta = 2.5 against the cortical thickness, extrapolated to
# the refined mesh (docs/accuracy.md): T0 from 0.1 to 0.5 cm on the 20 x 20 slab of
# scenes/homogeneous.yaml, each on mesh levels 10 to 14 with the band-limited perturbation.
# gyrify sweep reduce extrapolates <lambda> per T0 with an error bar (/wavelength_extrapolated,
# /wavelength_error). 25 runs, about 20 minutes on one core.
scene: ../scenes/homogeneous.yaml
set:
  effects.noise.kind: band_limited
  output.fields_every: 0
  observables.compute: "[curvature, thickness, spectrum, folds]"
axes:
  - {key: geometry.thickness.base, values: [0.1, 0.2, 0.3, 0.4, 0.5]}
  - {key: mesh.level, values: [10, 11, 12, 13, 14]}
output: sweeps/wavelength_refinement
