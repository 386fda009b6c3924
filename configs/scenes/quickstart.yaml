# Quickstart: an inhomogeneous two-layer slab (T0 = 0.25 cm, A = 0.08 cm = 0.32 T0) grown
# through the whole schedule to theta = 2.5: about seven folds, deepest where the cortex is
# thinnest. Small enough for a laptop: about 2^9 biquadratic cells (the default mesh.order 2,
# the node lattice of 2^11 bilinear ones); 151 steps, no cut, 386 Newton iterations, 7.6 to
# 12.3 s (docs/install.md, runs 19 and 20; the bilinear mesh before: 155 steps, 3 cuts, 9.3 s on one core
# of a shared 2-core machine (docs/install.md, run 18)). The study's growth-history case
# (T0 = 0.45, A = 0.315) is configs/paper/growth_history.yaml (at level 11: docs/stability.md).
# Every key not written here takes its default; see configs/README.md.
# Run variations without editing this file: --set mesh.level=11 --set effects.noise.seed=2

# Slab [0, width) x [0, height] in cm, periodic in x. Cortex (gray matter) thickness
# T(x) = base + amplitude sin(2 pi x / period); the period must divide the width.
geometry:
  width: 10.0
  height: 10.0
  thickness:
    base: 0.25
    amplitude: 0.08
    period: 10.0

# Resolution: about 2^level cells; the GM/WM interface is a mesh line.
mesh:
  level: 9

# Small-strain moduli (only ratios matter), turned into neo-Hookean Lame parameters.
materials:
  gray:  {E: 3.0, nu: 0.35}
  white: {E: 1.0, nu: 0.35}

# Tangential growth theta of the cortex, from start to stop in quasi-static steps.
growth:
  start: 1.0
  stop: 2.5
  step: 0.01

# Random vertical nodal forces on the cortex that seed the folding instability:
# xi uniform in [-amplitude, amplitude) times E_GM / T0, drawn once from the seed.
effects:
  noise:
    enabled: true
    amplitude: 0.07
    seed: 1
  # Self-contact of the top surface, needed once the folds close.
  contact:
    enabled: true

# Store the displacement field every 10 accepted growth steps (0 = last step only).
output:
  fields_every: 10
