# A tiny scene of the accuracy tool's own checks (docs/accuracy.md, The cheapest settings for a
# target): a 2 x 2 slab, T0 = 0.2 cm, A = 0.05 cm,
# folding near theta = 1.25, run two steps past theta_c.
geometry: {width: 2.0, height: 2.0, thickness: {base: 0.2, amplitude: 0.05, period: 2.0}}
mesh: {level: 12, gray_cells: 2, order: 1}
growth: {start: 1.0, stop: 1.8, step: 0.01, stop_after_onset: 2}
observables: {compute: [curvature, thickness, spectrum, folds]}
