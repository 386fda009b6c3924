# Hard case: the coarsest mesh that still has 2 cells across the thinnest cortex: the
# quickstart cortex (T0 = 0.25, A = 0.08) on 40 columns (dx = T0) with 2 gray cells, theta to
# 2.5. The folds (about 1.5 cm) get 6 cells each.
geometry:
  width: 10.0
  height: 10.0
  thickness: {base: 0.25, amplitude: 0.08, period: 10.0}
mesh: {cells_x: 40, gray_cells: 2, order: 1}
growth: {start: 1.0, stop: 2.5, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
output: {fields_every: 10}
