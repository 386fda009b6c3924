# Homogeneous cortex (A = 0, docs/physics.md, The runs of the study): constant thickness T0 = 0.25 on a
# 20 x 20 slab, about 2^10 biquadratic cells (the default mesh.order 2). The study's production runs use width 100 (much
# larger than the fold wavelength, about 5.96 T0 = 1.5): try --set geometry.width=100.
# Every key not written here takes its default; see configs/README.md.

# Slab [0, width) x [0, height] in cm, periodic in x. With amplitude 0 the period
# plays no role (T(x) = base everywhere) and is not checked against the width.
geometry:
  width: 20.0
  height: 20.0
  thickness:
    base: 0.25
    amplitude: 0.0

# Resolution: about 2^level cells.
mesh:
  level: 10

# Tangential growth theta of the cortex, from start to stop in quasi-static steps.
growth:
  start: 1.0
  stop: 2.5
  step: 0.01

# Random vertical nodal forces that seed the folding (drawn once from the seed).
effects:
  noise:
    enabled: true
    amplitude: 0.07
    seed: 1

# Store the displacement field every 10 accepted growth steps (0 = last step only).
output:
  fields_every: 10
