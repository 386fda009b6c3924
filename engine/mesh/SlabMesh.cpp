#include "engine/mesh/SlabMesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/mesh/ThicknessField.hpp"

namespace gyrify {

// Gray cells: at least mesh.gray_cells, and enough that gray cells of the base thickness are about
// square (width L_b/nx). White cells from the interface down: h_0 = T0 / n_gray,
// h_{k+1} = min(grading * h_k, h_max), until they fill the depth H - T0; the heights are then
// scaled to fill it exactly and stored as fractions of it. Each column scales them by
// (H - T(x)) / (H - T0) <= (H - T_min) / (H - T0), so h_max = max_aspect * dx divided by that
// factor keeps every white cell within the aspect bound; the last cell never exceeds h_max
// either (it is split rather than stretched).
ColumnLayout column_layout(const Scene& scene, int nx) {
  const auto& g = scene.geometry;
  const auto& m = scene.mesh;
  const double dx = g.width / nx;
  ColumnLayout layout;
  const double gray_rows = std::ceil(g.thickness.base / dx - 1e-9);
  if (!(gray_rows <= kMaxRows)) throw MeshTooLarge("the cortex would need more than 2^20 rows of square cells");
  layout.n_gray = std::max(m.gray_cells, int(gray_rows));
  const double depth = g.height - g.thickness.base;
  const double T_min = g.thickness.base - g.thickness.amplitude;
  const double h_max = m.max_aspect * dx * depth / (g.height - T_min);
  double h = std::min(g.thickness.base / layout.n_gray, h_max);
  // At most this many white rows: geometric growth from h to h_max, then rows of h_max.
  const double growing = m.grading > 1.0 ? std::log(h_max / h) / std::log(m.grading) : 0.0;
  const double white_rows = std::min(depth / h, growing + 1.0 + depth / h_max);
  if (!(white_rows <= kMaxRows)) throw MeshTooLarge("the white matter would need more than 2^20 rows of cells");
  double filled = 0.0;
  std::vector<double> heights;
  while (filled < depth * (1.0 - 1e-12)) {
    // End without a sliver and without exceeding h_max: the last cell takes what is left when
    // that is small enough, otherwise the last two share it.
    const double left = depth - filled;
    const double take = left <= std::min(1.5 * h, h_max) ? left : (left < 2.0 * h ? 0.5 * left : h);
    heights.push_back(take);
    filled += take;
    h = std::min(h * m.grading, h_max);
  }
  for (double& hk : heights) hk /= filled;
  layout.white_fractions = std::move(heights);
  return layout;
}

int columns_for_level(const Scene& scene, int level) {
  const double target = std::ldexp(1.0, level);
  int best = 4;
  double best_err = 1e300;
  for (double nxd = 4.0; nxd <= 4.0 * target; nxd *= 1.005) {
    const int nx = int(std::lround(nxd));
    const ColumnLayout lay = column_layout(scene, nx);
    const double cells = double(nx) * (lay.n_gray + double(lay.white_fractions.size()));
    const double err = std::abs(std::log(cells / target));
    if (err < best_err) {
      best_err = err;
      best = nx;
    }
    if (cells > 2.0 * target) break;
  }
  return best;
}

MeshSize mesh_size(const Scene& scene) {
  MeshSize size;
  size.nx = scene.mesh.cells_x > 0 ? scene.mesh.cells_x : columns_for_level(scene, scene.mesh.level);
  const ColumnLayout lay = column_layout(scene, size.nx);
  size.n_gray = lay.n_gray;
  size.n_white = int(lay.white_fractions.size());
  size.cells = std::int64_t(size.nx) * (size.n_gray + size.n_white);
  if (size.cells > kMaxCells) throw MeshTooLarge("the mesh would have more than 2^28 cells");
  size.nodes = std::int64_t(size.nx) * (size.n_gray + size.n_white + 1);
  size.dofs = 2 * (size.nodes - size.nx);  // the bottom row is clamped
  return size;
}

SlabMesh::SlabMesh(const Scene& scene) : width_(scene.geometry.width), height_(scene.geometry.height) {
  const MeshSize size = mesh_size(scene);
  nx_ = size.nx;
  const ColumnLayout lay = column_layout(scene, nx_);
  n_gray_ = lay.n_gray;
  n_white_ = int(lay.white_fractions.size());
  const ThicknessField T(scene.geometry.thickness);
  y_.assign(std::size_t(nx_) * (ny() + 1), 0.0);
  for (int i = 0; i < nx_; ++i) {
    const double x = width_ * i / nx_;
    const double t = T(x);
    const double depth = height_ - t;
    // White matter: walk down from the interface so the graded cells sit under the cortex.
    double y = depth;
    y_[std::size_t(n_white_) * nx_ + i] = y;
    for (int k = 0; k < n_white_; ++k) {
      y -= lay.white_fractions[k] * depth;
      y_[std::size_t(n_white_ - 1 - k) * nx_ + i] = std::max(y, 0.0);
    }
    y_[i] = 0.0;
    for (int k = 1; k <= n_gray_; ++k) y_[std::size_t(n_white_ + k) * nx_ + i] = depth + t * k / n_gray_;
    y_[std::size_t(ny()) * nx_ + i] = height_;
  }
}

std::array<double, 2> SlabMesh::node_position(std::int64_t node) const {
  return {width_ * node_column(node) / nx_, y_[std::size_t(node)]};
}

std::array<std::int64_t, 4> SlabMesh::cell_nodes(std::int64_t cell) const {
  const int i = int(cell % nx_), j = int(cell / nx_);
  return {node_id(i, j), node_id(i + 1, j), node_id(i + 1, j + 1), node_id(i, j + 1)};
}

std::array<double, 8> SlabMesh::cell_coords(std::int64_t cell) const {
  const int i = int(cell % nx_);
  const auto n = cell_nodes(cell);
  std::array<double, 8> X{};
  for (int a = 0; a < 4; ++a) {
    const auto p = node_position(n[a]);
    const bool right = (a == 1 || a == 2);
    X[2 * a] = right ? width_ * (i + 1) / nx_ : p[0];
    X[2 * a + 1] = p[1];
  }
  return X;
}

double SlabMesh::max_aspect_ratio(Region region) const {
  const double dx = width_ / nx_;
  double worst = 1.0;
  const int j0 = region == Region::Gray ? n_white_ : 0, j1 = region == Region::Gray ? ny() : n_white_;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < nx_; ++i) {
      const double h = y_[std::size_t(j + 1) * nx_ + i] - y_[std::size_t(j) * nx_ + i];
      if (h <= 0.0) throw std::logic_error("SlabMesh: non-positive cell height");
      worst = std::max(worst, std::max(h / dx, dx / h));
    }
  return worst;
}

}  // namespace gyrify
