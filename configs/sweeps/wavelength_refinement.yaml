# The homogeneous fold wavelength at theta = 2.5 against the cortical thickness, extrapolated to
# the refined mesh (docs/accuracy.md): T0 from 0.1 to 0.5 cm on the 20 x 20 slab of
# scenes/homogeneous.yaml, each with square cells, k = 2, 3, 4 across the cortex
# (mesh.cells_across), and the band-limited perturbation. gyrify sweep reduce extrapolates
# <lambda> per T0 with an error bar (/wavelength_extrapolated, /wavelength_error). 15 runs, the
# thickest (cheapest) cortex first; their times are in docs/accuracy.md.
scene: ../scenes/homogeneous.yaml
set:
  effects.noise.kind: band_limited
  output.fields_every: 0
  observables.compute: [curvature, thickness, spectrum, folds]
axes:
  - {key: geometry.thickness.base, values: [0.5, 0.4, 0.3, 0.2, 0.1]}
  - {key: mesh.cells_across, values: [2, 3, 4]}
output: sweeps/wavelength_refinement
