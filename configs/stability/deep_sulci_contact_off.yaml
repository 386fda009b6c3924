# Contact sensitivity on the deep-sulcus scene: deep_sulci.yaml with self-contact off, grown to
# theta = 1.45. Without contact the walls of the first closing fold cross from theta = 1.33 on
# (2 crossing segment pairs); deep_sulci.yaml, the same scene with contact, never crosses.
geometry:
  width: 10.0
  height: 10.0
  thickness: {base: 0.45, amplitude: 0.315, period: 10.0}
mesh: {level: 11, gray_cells: 4, order: 1}
growth: {start: 1.0, stop: 1.45, step: 0.01}
effects:
  noise: {enabled: true, amplitude: 0.07, seed: 1}
  contact: {enabled: false}
observables: {compute: [contour_length, curvature, thickness, spectrum, self_intersections]}
output: {fields_every: 10}
