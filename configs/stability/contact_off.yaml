# Contact sensitivity: the homogeneous T = 0.25 slab grown past its onset to theta = 1.6, where
# a deep fold forms and its walls meet (near theta = 1.4). Self-contact off.
geometry:
  width: 6.0
  height: 6.0
  thickness: {base: 0.25, amplitude: 0.0}
mesh: {cells_x: 96, gray_cells: 4, order: 1}
growth: {start: 1.0, stop: 1.6, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: false}
output: {fields_every: 10}
