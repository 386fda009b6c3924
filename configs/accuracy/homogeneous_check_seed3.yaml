# A check scene of the homogeneous class (docs/accuracy.md, The cheapest settings for a target):
# configs/scenes/homogeneous.yaml with thickness 0.25 cm and noise seed 3, not used to fit the model.
geometry:
  width: 20.0
  height: 20.0
  thickness:
    base: 0.25
    amplitude: 0.0
mesh:
  level: 12
  gray_cells: 4
  order: 1
growth:
  start: 1.0
  stop: 2.5
  step: 0.01
effects:
  noise:
    enabled: true
    amplitude: 0.07
    seed: 3
output:
  fields_every: 10
