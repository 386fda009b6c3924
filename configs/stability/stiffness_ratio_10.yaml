# Hard case: stiffness ratio E_GM / E_WM = 10 with nearly incompressible layers (nu = 0.45),
# on the uneven cortex of the quickstart scene (T0 = 0.25, A = 0.08), theta to 2.5.
geometry:
  width: 10.0
  height: 10.0
  thickness: {base: 0.25, amplitude: 0.08, period: 10.0}
mesh: {level: 10, gray_cells: 4, order: 1}
materials:
  gray: {E: 10.0, nu: 0.45}
  white: {E: 1.0, nu: 0.45}
growth: {start: 1.0, stop: 2.5, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: true}
output: {fields_every: 10}
