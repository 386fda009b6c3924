# Hard case: a thin, strongly uneven cortex, T0 = 0.1, A = 0.09 (A = 0.9 T0: the cortex is
# 0.01 cm thin at its thinnest), theta to 2.5 with self-contact. Two cells across the cortex
# everywhere (0.005 cm at the thinnest), dx = 0.05 (about 12 cells per fold of 6 T0).
geometry:
  width: 10.0
  height: 10.0
  thickness: {base: 0.1, amplitude: 0.09, period: 10.0}
mesh: {cells_x: 200, gray_cells: 2, order: 1}
growth: {start: 1.0, stop: 2.5, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
output: {fields_every: 10}
