# The homogeneous bilayer in a periodic 6 x 3 cm box, T = 0.25 cm, for the convergence of
# theta_bifurcation over mesh.cells_across (docs/observables.md, theta_bifurcation):
#   gyrify run configs/accuracy/bilayer_box.yaml --set mesh.cells_across=K
geometry:
  width: 6.0
  height: 3.0
  thickness: {base: 0.25, amplitude: 0.0}
mesh: {cells_x: 0, order: 1}
growth: {start: 1.0, stop: 1.6, step: 0.01, stop_after_onset: 1}
effects:
  noise: {amplitude: 0.0007}
output: {fields_every: 0}
observables: {compute: [curvature, bifurcation]}
