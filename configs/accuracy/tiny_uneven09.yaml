# A small scene of the strongly uneven class, A = 0.9 T0 (docs/accuracy.md, Columns that follow
# the cortex): a 6 x 4 slab, T0 = 0.2 cm, A = 0.18 cm over a period of 6 cm (30 T0: chosen when
# following columns still inverted cells over 20 T0), so the cortex runs from 0.02 to 0.38 cm; the
# study's perturbation, run three steps past theta_c. Refined by
# configs/sweeps/columns_uniform_09.yaml and configs/sweeps/columns_following_09.yaml.
geometry: {width: 6.0, height: 4.0, thickness: {base: 0.2, amplitude: 0.18, period: 6.0}}
growth: {start: 1.0, stop: 2.5, step: 0.01, stop_after_onset: 3}
effects: {noise: {kind: band_limited, amplitude: 5.0e-5}}  # the study's perturbation (docs/perturbation.md)
observables: {compute: [curvature]}
output: {fields_every: 0}
