# Columns that follow the cortex against uniform ones at A = 0.9 T0 (docs/accuracy.md): the scene
# configs/accuracy/tiny_uneven09.yaml refined by square cells, k = 2, 3, 4 across the thinnest
# cortex, with mesh.columns: uniform. Reduced, theta_c extrapolated to the refined mesh:
#   gyrify sweep run configs/sweeps/columns_uniform_09.yaml && gyrify sweep reduce configs/sweeps/columns_uniform_09.yaml
scene: ../accuracy/tiny_uneven09.yaml
set:
  mesh.order: 1  # the order of the measurement docs quote (docs/accuracy.md)
  mesh.columns: uniform
axes:
  - {key: mesh.cells_across, values: [2, 3, 4]}
output: sweeps/columns_uniform_09
