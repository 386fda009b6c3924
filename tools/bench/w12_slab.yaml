# The benchmark slab of docs/performance.md: homogeneous cortex T0 = 0.25 cm on a 12 x 6 cm box,
# 360 columns, 8 cells across the cortex (about 23k DOFs), contact on, grown through the onset
# and the first snap-throughs (theta 1.0 -> 1.45).
geometry:
  width: 12.0
  height: 6.0
  thickness: {base: 0.25, amplitude: 0.0, period: 12.0}
mesh:
  cells_x: 360
  gray_cells: 8
  order: 1  # the bilinear benchmark of docs/performance.md
growth:
  start: 1.0
  stop: 1.45
  step: 0.01
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
observables:
  compute: [contour_length, curvature]
