# The study's thinnest and most uneven cortex: T0 = 0.1 cm, A = 0.09 cm = 0.9 T0, so the cortex
# runs from 0.01 cm to 0.19 cm on the 10 x 10 slab. The thinnest part needs the finest cells;
# columns that follow the thickness give it them at a fraction of the cost of uniform columns
# (docs/accuracy.md). Every key not written here takes its default; see configs/README.md.
geometry:
  width: 10.0
  height: 10.0
  thickness:
    base: 0.1
    amplitude: 0.09
    period: 10.0

mesh:
  level: 11
  columns: follow_thickness

# The mesh-independent perturbation, for refinement studies.
effects:
  noise:
    kind: band_limited
