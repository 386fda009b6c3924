# Homogeneous cortex of the study (docs/physics.md, The runs of the study): A = 0, L_b = 100 cm, much larger than
# the fold wavelength (about 5.96 T0). The study runs T0 in [0.1, 0.5]; this file sets
# T0 = 0.25, the thickness whose observables the study shows against theta.
#
# Resolution: cells_x sets the cell width dx = L_b / cells_x; the study sweeps dx = T0 / 1.5,
# T0 / 2 and T0 / 3 (tools/study/wavelength_study.py) and extrapolates to dx -> 0.
# 400 biquadratic columns (dx = T0, their nodes T0 / 2 apart, about 4 800 cells) run to the
# onset on a 2-core machine in minutes; to theta = 2.5 with self-contact it is a cluster job.
# Change it with, e.g.,
#   --set mesh.cells_x=800      (dx = T0 / 2)
# Every key not written here takes its default; see configs/README.md.

geometry:
  width: 100.0
  height: 100.0
  thickness:
    base: 0.25
    amplitude: 0.0

# Two biquadratic cells across the cortex (the node lattice of four bilinear ones, the mesh's
# default order); the white matter coarsens by 1.5 per cell going down and
# may reach 100 cell widths in height deep down, where the folds do not reach (their
# displacement decays over about one wavelength).
mesh:
  cells_x: 400
  gray_cells: 2
  grading: 1.5
  max_aspect: 100

growth:
  start: 1.0
  stop: 2.5
  step: 0.01

effects:
  # The study's perturbation (docs/perturbation.md), here at 1e-3 rather than the 5e-5 of the
  # other scenes: run to theta = 2.5, this near-perfect pattern failed at 5e-5 (theta = 2.17)
  # and 5e-4 (1.92) in the late folded regime; theta_c changes by 0.0053 over seeds and a/2 to
  # 2a here (0.0024 over seeds at 5e-5). The wavelength sweep over this scene sets 5e-5 itself.
  noise:
    enabled: true
    kind: band_limited
    amplitude: 1.0e-3
    seed: 1

output:
  fields_every: 10
