# Hard case: a perfect bifurcation. Homogeneous T = 0.25, no perturbation: the flat state is an
# equilibrium at every theta and its tangent stiffness is singular at the critical growth
# (theta_bifurcation about 1.344 at this resolution). The run must pass it without stalling:
# Newton alone would follow the flat, unstable state to the end; with branch switching the
# first state found unstable is pushed along its unstable mode onto the folded branch. Grown
# to theta = 1.6, well past the onset and into self-contact.
geometry:
  width: 6.0
  height: 6.0
  thickness: {base: 0.25, amplitude: 0.0}
mesh: {cells_x: 96, gray_cells: 4, order: 1}
growth: {start: 1.0, stop: 1.6, step: 0.01}
effects:
  noise: {enabled: false}
  contact: {enabled: true}
solver: {branch_switching: true}
output: {fields_every: 10}
