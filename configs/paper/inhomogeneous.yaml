# Uneven cortex of the study (docs/physics.md, The runs of the study): L_t = L_b = 10 cm, one thickness period; the
# study varies T0 in [0.1, 0.5] and A in [0, 0.9] T0 and shows the shapes at theta = 2.5 for
# several A. This file: T0 = 0.3, A = 0.5 T0.
#
# Resolution: about 2^10 biquadratic cells (the default mesh.order 2; the node lattice of the
# study's 2^12 bilinear ones), the reduced default for a 2-core machine (the thinnest cortex
# gets mesh.gray_cells cells across). The study used 2^12 to 2^20 bilinear cells: on a
# cluster, e.g.
#   mpirun -np 16 gyrify run configs/paper/inhomogeneous.yaml --set mesh.level=14
# Every key not written here takes its default; see configs/README.md.

geometry:
  width: 10.0
  height: 10.0
  thickness:
    base: 0.30
    amplitude: 0.15
    period: 10.0

mesh:
  level: 10

growth:
  start: 1.0
  stop: 2.5
  step: 0.01

effects:
  # The study's perturbation, small enough that theta_c is the cortex's: docs/perturbation.md.
  noise:
    enabled: true
    kind: band_limited
    amplitude: 5.0e-5
    seed: 1
  contact:
    enabled: true

output:
  fields_every: 10
