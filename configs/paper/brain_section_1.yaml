# First of the three shapes the study compares with brain sections (docs/physics.md, The runs of the study): T0 =
# 0.189, A = 0.102, L_t = L_b = 10 cm.
#
# Resolution: about 2^10 biquadratic cells (the default mesh.order 2; the node lattice of the
# study's 2^12 bilinear ones), the reduced default for a 2-core machine (the thinnest cortex
# gets mesh.gray_cells cells across). The study used 2^12 to 2^20 bilinear cells: on a
# cluster, e.g.
#   mpirun -np 16 gyrify run configs/paper/brain_section_1.yaml --set mesh.level=14
# Every key not written here takes its default; see configs/README.md.

geometry:
  width: 10.0
  height: 10.0
  thickness:
    base: 0.189
    amplitude: 0.102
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
