#include "engine/mesh/SlabMesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/mesh/ColumnPositions.hpp"
#include "engine/mesh/ThicknessField.hpp"

namespace gyrify {

namespace {

// White cell heights from the interface down: h_0 = h, h_{k+1} = min(grading * h_k, h_max), until
// they fill `depth`; the last cell takes what is left when that is small enough, otherwise the
// last two share it (no sliver, never above h_max).
std::vector<double> white_heights(double h, double h_max, double depth, double grading) {
  const double growing = grading > 1.0 ? std::log(h_max / h) / std::log(grading) : 0.0;
  const double white_rows = std::min(depth / h, growing + 1.0 + depth / h_max);
  if (!(white_rows <= kMaxRows)) throw MeshTooLarge("the white matter would need more than 2^20 rows of cells");
  double filled = 0.0;
  std::vector<double> heights;
  while (filled < depth * (1.0 - 1e-12)) {
    const double left = depth - filled;
    const double take = left <= std::min(1.5 * h, h_max) ? left : (left < 2.0 * h ? 0.5 * left : h);
    heights.push_back(take);
    filled += take;
    h = std::min(h * grading, h_max);
  }
  return heights;
}

int rows_or_throw(double rows, const char* what) {
  if (!(rows <= kMaxRows)) throw MeshTooLarge(std::string("the ") + what + " would need more than 2^20 rows of cells");
  return int(rows);
}

// Columns that follow the thickness: the gray cells of every column are as high as the column
// is wide (at least mesh.gray_cells of them), the white cells under a column of local thickness
// T start at T / n_gray and are bounded by max_aspect x its width. The thinnest cortex needs the
// most white rows; every column gets that many.
struct GradedRows {
  int n_gray = 0, n_white = 0;
  double per_width = 0.0;  // T(x) / column width
};

GradedRows graded_rows(const Scene& scene, int nx) {
  const auto& g = scene.geometry;
  const auto& m = scene.mesh;
  GradedRows rows;
  rows.per_width = thickness_per_width(scene, nx);
  rows.n_gray = std::max(m.gray_cells, rows_or_throw(std::ceil(rows.per_width - 1e-9), "cortex"));
  const double T_min = g.thickness.base - g.thickness.amplitude;
  rows.n_white = int(
      white_heights(T_min / rows.n_gray, m.max_aspect * T_min / rows.per_width, g.height - T_min, m.grading).size());
  return rows;
}

// The n white cell heights of one column: h0 r^k, capped at h_max, summing to depth, with the
// ratio r in [1, grading] found by bisection (uniform cells of depth / n when n h0 > depth).
std::vector<double> fitted_white_heights(double h0, double h_max, double depth, double grading, int n) {
  const auto sum = [&](double r) {
    double total = 0.0, h = h0;
    for (int k = 0; k < n; ++k, h = std::min(h * r, h_max)) total += h;
    return total;
  };
  std::vector<double> heights(std::size_t(n), depth / n);
  if (n * h0 >= depth) return heights;
  double lo = 1.0, hi = grading;
  for (int it = 0; it < 60; ++it) (sum(0.5 * (lo + hi)) < depth ? lo : hi) = 0.5 * (lo + hi);
  const double r = 0.5 * (lo + hi), scale = depth / sum(r);
  double h = h0;
  for (int k = 0; k < n; ++k, h = std::min(h * r, h_max)) heights[k] = h * scale;
  return heights;
}

}  // namespace

// Uniform columns. Gray cells: at least mesh.gray_cells, and enough that gray cells of the base
// thickness are about square (width L_b/nx). White cells from the interface down start at
// T0 / n_gray (white_heights), filling the depth H - T0; their heights are then stored as
// fractions of it. Each column scales them by (H - T(x)) / (H - T0) <= (H - T_min) / (H - T0), so
// h_max = max_aspect * dx divided by that factor keeps every white cell within the aspect bound.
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
  std::vector<double> heights =
      white_heights(std::min(g.thickness.base / layout.n_gray, h_max), h_max, depth, m.grading);
  double filled = 0.0;
  for (double hk : heights) filled += hk;
  for (double& hk : heights) hk /= filled;
  layout.white_fractions = std::move(heights);
  return layout;
}

MeshRows mesh_rows(const Scene& scene, int nx) {
  if (scene.mesh.columns == "follow_thickness") {
    const GradedRows rows = graded_rows(scene, nx);
    return {rows.n_gray, rows.n_white};
  }
  const ColumnLayout lay = column_layout(scene, nx);
  return {lay.n_gray, int(lay.white_fractions.size())};
}

int columns_for_level(const Scene& scene, int level) {
  const double target = std::ldexp(1.0, level);
  int best = 4;
  double best_err = 1e300;
  for (double nxd = 4.0; nxd <= 4.0 * target; nxd *= 1.005) {
    const int nx = int(std::lround(nxd));
    const MeshRows rows = mesh_rows(scene, nx);
    const double cells = double(nx) * (rows.n_gray + double(rows.n_white));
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
  const MeshRows rows = mesh_rows(scene, size.nx);
  size.n_gray = rows.n_gray;
  size.n_white = rows.n_white;
  size.cells = std::int64_t(size.nx) * (size.n_gray + size.n_white);
  if (size.cells > kMaxCells) throw MeshTooLarge("the mesh would have more than 2^28 cells");
  size.nodes = std::int64_t(size.nx) * (size.n_gray + size.n_white + 1);
  size.dofs = 2 * (size.nodes - size.nx);  // the bottom row is clamped
  return size;
}

SlabMesh::SlabMesh(const Scene& scene)
    : width_(scene.geometry.width), height_(scene.geometry.height), uniform_(scene.mesh.columns == "uniform") {
  const MeshSize size = mesh_size(scene);
  nx_ = size.nx;
  n_gray_ = size.n_gray;
  n_white_ = size.n_white;
  x_ = column_positions(scene, nx_);
  min_width_ = width_ / nx_;
  if (!uniform_)
    for (int i = 0; i < nx_; ++i) min_width_ = std::min(min_width_, x_[i + 1] - x_[i]);
  const ThicknessField T(scene.geometry.thickness);
  const ColumnLayout lay = uniform_ ? column_layout(scene, nx_) : ColumnLayout{};
  const double per_width = uniform_ ? 0.0 : thickness_per_width(scene, nx_);
  y_.assign(std::size_t(nx_) * (ny() + 1), 0.0);
  for (int i = 0; i < nx_; ++i) {
    const double t = T(x_[i]);
    const double depth = height_ - t;
    std::vector<double> heights = lay.white_fractions;
    if (uniform_)
      for (double& h : heights) h *= depth;
    else
      heights =
          fitted_white_heights(t / n_gray_, scene.mesh.max_aspect * t / per_width, depth, scene.mesh.grading, n_white_);
    // White matter: walk down from the interface so the graded cells sit under the cortex.
    double y = depth;
    y_[std::size_t(n_white_) * nx_ + i] = y;
    for (int k = 0; k < n_white_; ++k) {
      y -= heights[k];
      y_[std::size_t(n_white_ - 1 - k) * nx_ + i] = std::max(y, 0.0);
    }
    y_[i] = 0.0;
    for (int k = 1; k <= n_gray_; ++k) y_[std::size_t(n_white_ + k) * nx_ + i] = depth + t * k / n_gray_;
    y_[std::size_t(ny()) * nx_ + i] = height_;
  }
}

std::array<double, 2> SlabMesh::node_position(std::int64_t node) const {
  return {x_[std::size_t(node_column(node))], y_[std::size_t(node)]};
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
    X[2 * a] = right ? x_[std::size_t(i) + 1] : p[0];
    X[2 * a + 1] = p[1];
  }
  return X;
}

double SlabMesh::max_aspect_ratio(Region region) const {
  double worst = 1.0;
  const int j0 = region == Region::Gray ? n_white_ : 0, j1 = region == Region::Gray ? ny() : n_white_;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < nx_; ++i) {
      const double dx = uniform_ ? width_ / nx_ : x_[std::size_t(i) + 1] - x_[std::size_t(i)];
      const double h = y_[std::size_t(j + 1) * nx_ + i] - y_[std::size_t(j) * nx_ + i];
      if (h <= 0.0) throw std::logic_error("SlabMesh: non-positive cell height");
      worst = std::max(worst, std::max(h / dx, dx / h));
    }
  return worst;
}

}  // namespace gyrify
