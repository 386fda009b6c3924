#include "engine/mesh/SlabMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// mesh.cells_across, when set, is also the least number of gray cells (mesh.gray_cells is not used).
int least_gray_cells(const MeshSpec& m) { return m.cells_across > 0 ? m.cells_across : m.gray_cells; }

// The refinement family of mesh.cells_across = k (docs/accuracy.md, Self-similar refinement): the
// mesh of one cell across the thinnest cortex (the base map: its columns, grading and aspect
// bound) with every cell cut into k x k, so that each refinement subdivides the cells of one
// fixed graded map. `refinement` is k (1 for the other resolutions), `base_map` the scene of the
// base mesh.
int refinement(const Scene& scene) { return std::max(1, scene.mesh.cells_across); }

Scene base_map(const Scene& scene) {
  Scene base = scene;
  base.mesh.cells_across = std::min(scene.mesh.cells_across, 1);
  return base;
}

// Each fraction cut into k equal ones.
std::vector<double> subdivided(const std::vector<double>& fractions, int k) {
  std::vector<double> cut;
  cut.reserve(fractions.size() * std::size_t(k));
  for (double f : fractions) cut.insert(cut.end(), std::size_t(k), f / k);
  return cut;
}

int rows_or_throw(double rows, const char* what) {
  if (!(rows <= kMaxRows)) throw MeshTooLarge(std::string("the ") + what + " would need more than 2^20 rows of cells");
  return int(rows);
}

// Columns that follow the thickness: the gray cells of every column are as high as the column
// is wide (at least mesh.gray_cells of them). Below the interface the columns blend back to
// uniform ones: a white node at depth d under its column's interface stands at
// x = (1 - b) x_uniform + b x_graded, b = max(0, 1 - d / D_b), D_b = M / tilt with
// M = max |x_graded - x_uniform|, so the column lines lean at most `tilt` from the vertical
// (b may stay above 0 at the bottom of a shallow slab; column_tilt). The white cells under the thinnest
// cortex start at T_min / n_gray, grow by `grading` and stay within max_aspect of their width;
// those under the thickest start at T_max / n_gray, with the ratio that fills its depth in as
// many rows. Every column's rows are the blend of the two layouts (as fractions of its depth) by
// its thickness, so rows never cross. Where the cortex thickens steeply the two layouts put the
// same row at depths far apart, and the rows would climb faster than the leaning columns allow
// (a row as steep as 1 / tilt makes a cell flat; past it, inverted): the thick layout is then
// drawn towards the thin one until no row's slope from the blend exceeds kMaxRowSlope.
constexpr double kMaxTilt = 0.5;
constexpr double kMaxRowSlope = 1.0;
constexpr double kMaxShear = 0.7;  // tilt x row slope; the corners stayed >= 11.5 degrees (docs/accuracy.md)

struct GradedRows {
  int n_gray = 0, n_white = 0;
  double per_width = 0.0;           // T(x) / column width at the interface
  double blend_depth = 0.0;         // D_b: the depth at which the columns are uniform
  std::vector<double> thin, thick;  // white cell heights / depth, from the interface down
};

// How far below the interface the graded columns stand closer to the uniform ones, which are
// narrower than the graded ones under the thick cortex by up to T_max / sqrt(T0^2 - A^2)
// (ColumnPositions.hpp): a slope along a row grows by as much there.
double narrower(const ThicknessSpec& t) {
  return std::max(1.0, (t.base + t.amplitude) / std::sqrt(t.base * t.base - t.amplitude * t.amplitude));
}

// The lean of the white column lines: at most kMaxTilt, and less where the rows are steep (the
// interface's slope, up to 2 pi A / L_t, and the blend of the layouts', up to kMaxRowSlope), so
// that tilt x row slope <= kMaxShear.
double column_tilt(const ThicknessSpec& t) {
  const double interface_slope = 2.0 * M_PI * t.amplitude / t.period;
  return std::min(kMaxTilt, kMaxShear / (narrower(t) * interface_slope + kMaxRowSlope));
}

// The largest distance between a graded and a uniform column, sampled.
double largest_shift(const Scene& scene) {
  const double L = scene.geometry.width;
  const std::vector<double> x = column_positions(scene, 256);
  double shift = 0.0;
  for (int i = 0; i <= 256; ++i) shift = std::max(shift, std::abs(x[i] - L * i / 256));
  return shift;
}

// White cells of one column of depth `depth` and graded width w_graded: h_{k+1} = min(r h_k,
// max_aspect x its width at the top of the cell), either until they fill the depth (n = 0) or
// exactly n of them; `filled` is set to their sum.
std::vector<double> white_layout(const MeshSpec& m, double h0, double depth, double w_uniform, double w_graded,
                                 double blend_depth, double r, std::size_t n, double& filled) {
  std::vector<double> heights;
  double& d = filled;
  double h = h0;
  d = 0.0;
  while (n == 0 ? d < depth * (1.0 - 1e-12) : heights.size() < n) {
    const double b = std::max(0.0, 1.0 - d / blend_depth);
    h = std::min(h, m.max_aspect * ((1.0 - b) * w_uniform + b * w_graded));
    heights.push_back(h);
    d += h;
    h *= r;
    rows_or_throw(double(heights.size()), "white matter");
  }
  return heights;
}

std::vector<double> fractions(std::vector<double> heights, double filled) {
  for (double& hk : heights) hk /= filled;
  return heights;
}

void limit_row_slopes(const Scene& scene, GradedRows& rows);

GradedRows graded_rows_of_map(const Scene& scene, int nx);

// The rows of the base map (nx / k of its columns), each cell cut into k x k.
GradedRows graded_rows(const Scene& scene, int nx) {
  const int k = refinement(scene);
  if (k == 1) return graded_rows_of_map(scene, nx);
  GradedRows rows = graded_rows_of_map(base_map(scene), nx / k);
  rows.n_gray *= k;
  rows.per_width *= k;
  rows.thin = subdivided(rows.thin, k);
  rows.thick = subdivided(rows.thick, k);
  rows.n_white = int(rows.thin.size());
  return rows;
}

GradedRows graded_rows_of_map(const Scene& scene, int nx) {
  const auto& g = scene.geometry;
  const auto& m = scene.mesh;
  GradedRows rows;
  rows.per_width = thickness_per_width(scene, nx);
  rows.n_gray = std::max(least_gray_cells(m), rows_or_throw(std::ceil(rows.per_width - 1e-9), "cortex"));
  const double T_min = g.thickness.base - g.thickness.amplitude, T_max = g.thickness.base + g.thickness.amplitude;
  const double w_uniform = g.width / nx,
               blend_depth = std::max(largest_shift(scene) / column_tilt(g.thickness), 1e-300);
  double filled = 0.0;
  const auto thin = white_layout(m, T_min / rows.n_gray, g.height - T_min, w_uniform, T_min / rows.per_width,
                                 blend_depth, m.grading, 0, filled);
  rows.thin = fractions(thin, filled);
  rows.n_white = int(rows.thin.size());
  // The thickest column: the ratio r in [0.5, grading] whose n_white rows fill its depth.
  const double depth = g.height - T_max, h0 = T_max / rows.n_gray, w_thick = T_max / rows.per_width;
  const auto layout = [&](double r) {
    return white_layout(m, h0, depth, w_uniform, w_thick, blend_depth, r, thin.size(), filled);
  };
  double lo = 0.5, hi = m.grading;
  for (int it = 0; it < 60; ++it) {
    const double r = 0.5 * (lo + hi);
    layout(r);
    (filled < depth ? lo : hi) = r;
  }
  rows.thick = fractions(layout(0.5 * (lo + hi)), filled);
  rows.blend_depth = blend_depth;
  limit_row_slopes(scene, rows);
  return rows;
}

// Row j of a column of thickness t sits at the depth (H - t) c_j under its interface, c_j the
// blend by gamma = (t - T_min) / (T_max - T_min) of the two layouts' cumulative fractions; its
// slope from the blend is (H - t) (c_thick,j - c_thin,j) dgamma/dx, dgamma/dx <= pi / L_t along
// the graded columns, and by `narrower` more below the interface. Where that exceeds kMaxRowSlope
// the thick fractions become (1 - beta) thin + beta thick.
void limit_row_slopes(const Scene& scene, GradedRows& rows) {
  const auto& g = scene.geometry;
  const auto& t = g.thickness;
  double c_thin = 0.0, c_thick = 0.0, apart = 0.0;
  for (std::size_t j = 0; j < rows.thin.size(); ++j) {
    c_thin += rows.thin[j];
    c_thick += rows.thick[j];
    apart = std::max(apart, std::abs(c_thick - c_thin));
  }
  const double slope = (g.height - (t.base - t.amplitude)) * apart * M_PI / t.period * narrower(t);
  if (!(slope > kMaxRowSlope)) return;
  const double beta = kMaxRowSlope / slope;
  for (std::size_t j = 0; j < rows.thin.size(); ++j) rows.thick[j] = (1.0 - beta) * rows.thin[j] + beta * rows.thick[j];
}

}  // namespace

// Uniform columns. Gray cells: at least mesh.gray_cells, and enough that gray cells of the base
// thickness are about square (width L_b/nx). White cells from the interface down start at
// T0 / n_gray (white_heights), filling the depth H - T0; their heights are then stored as
// fractions of it. Each column scales them by (H - T(x)) / (H - T0) <= (H - T_min) / (H - T0), so
// h_max = max_aspect * dx divided by that factor keeps every white cell within the aspect bound.
ColumnLayout column_layout(const Scene& scene, int nx) {
  if (const int k = refinement(scene); k > 1) {  // the base map's layout (graded_rows), cut k x k
    ColumnLayout layout = column_layout(base_map(scene), nx / k);
    layout.n_gray *= k;
    layout.white_fractions = subdivided(layout.white_fractions, k);
    return layout;
  }
  const auto& g = scene.geometry;
  const auto& m = scene.mesh;
  const double dx = g.width / nx;
  ColumnLayout layout;
  // The base map of mesh.cells_across (one cell across T_min, its columns rounded to fit L_b):
  // the nearest count of about square cells, so that A = 0 has exactly one row, k after the cut.
  const double square = g.thickness.base / dx;
  const double gray_rows = m.cells_across == 1 ? std::round(square) : std::ceil(square - 1e-9);
  if (!(gray_rows <= kMaxRows)) throw MeshTooLarge("the cortex would need more than 2^20 rows of square cells");
  layout.n_gray = std::max(least_gray_cells(m), int(gray_rows));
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
  if (follows_thickness(scene)) {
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

// Square cells, k = mesh.cells_across of them across the thinnest cortex: k times the columns
// of the base map, which has one cell across it. Uniform columns: the base map has the fewest
// with L_b / nx <= T_min (then round(T0 / dx) gray rows, column_layout). Columns that follow the
// thickness: the most with T(x) / dx(x) <= 1, so that the cortex has exactly one row of cells at
// most as high as they are wide (graded_rows), k after the cut.
int columns_for_cells_across(const Scene& scene) {
  const auto& t = scene.geometry.thickness;
  const double base = follows_thickness(scene) ? std::floor(1.0 / thickness_per_width(scene, 1) + 1e-9)
                                               : std::ceil(scene.geometry.width / (t.base - t.amplitude) - 1e-9);
  const double nx = refinement(scene) * std::max(4.0, base);
  if (!(nx <= kMaxRows)) throw MeshTooLarge("the cortex would need more than 2^20 columns of square cells");
  return int(nx);
}

int columns_of(const Scene& scene) {
  if (scene.mesh.cells_x > 0) return scene.mesh.cells_x;
  if (scene.mesh.cells_across > 0) return columns_for_cells_across(scene);
  return columns_for_level(scene, scene.mesh.level);
}

MeshSize mesh_size(const Scene& scene) {
  MeshSize size;
  size.order = scene.mesh.order;
  size.nx = columns_of(scene);
  const MeshRows rows = mesh_rows(scene, size.nx);
  size.n_gray = rows.n_gray;
  size.n_white = rows.n_white;
  size.cells = std::int64_t(size.nx) * (size.n_gray + size.n_white);
  if (size.cells > kMaxCells) throw MeshTooLarge("the mesh would have more than 2^28 cells");
  const std::int64_t columns = std::int64_t(size.order) * size.nx;
  size.nodes = columns * (size.order * std::int64_t(size.n_gray + size.n_white) + 1);
  size.dofs = 2 * (size.nodes - columns);  // the bottom row is clamped
  return size;
}

SlabMesh::SlabMesh(const Scene& scene)
    : order_(scene.mesh.order),
      width_(scene.geometry.width),
      height_(scene.geometry.height),
      uniform_(!follows_thickness(scene)) {
  const MeshSize size = mesh_size(scene);
  element_shape(order_);  // refuses an order without a shape table
  nx_ = size.nx;
  n_gray_ = size.n_gray;
  n_white_ = size.n_white;
  x_ = column_positions(scene, node_columns());
  min_width_ = width_ / nx_;
  if (!uniform_)
    for (int i = 0; i < nx_; ++i) min_width_ = std::min(min_width_, x_[order_ * (i + 1)] - x_[order_ * i]);
  y_.assign(std::size_t(num_nodes()), 0.0);
  if (uniform_)
    place_uniform(scene);
  else
    place_graded(scene);
}

// Lattice column i of a cortex of thickness t: white heights (lattice rows, from the interface
// down), then the gray rows evenly.
void SlabMesh::place_column(int i, double t, const std::vector<double>& white_heights) {
  const double depth = height_ - t;
  const int columns = node_columns(), interface = interface_row(), gray = top_row() - interface;
  // White matter: walk down from the interface so the graded cells sit under the cortex.
  double y = depth;
  y_[std::size_t(interface) * columns + i] = y;
  for (int k = 0; k < interface; ++k) {
    y -= white_heights[k];
    y_[std::size_t(interface - 1 - k) * columns + i] = std::max(y, 0.0);
  }
  y_[i] = 0.0;
  for (int k = 1; k <= gray; ++k) y_[std::size_t(interface + k) * columns + i] = depth + t * k / gray;
  y_[std::size_t(top_row()) * columns + i] = height_;
}

void SlabMesh::place_uniform(const Scene& scene) {
  const ThicknessField T(scene.geometry.thickness);
  const std::vector<double> fractions = subdivided(column_layout(scene, nx_).white_fractions, order_);
  for (int i = 0; i < node_columns(); ++i) {
    const double depth = height_ - T(x_[i]);
    std::vector<double> heights = fractions;
    for (double& h : heights) h *= depth;
    place_column(i, T(x_[i]), heights);
  }
}

// Graded columns at the interface and above, blended to uniform ones with depth (graded_rows).
void SlabMesh::place_graded(const Scene& scene) {
  const ThicknessField T(scene.geometry.thickness);
  GradedRows rows = graded_rows(scene, nx_);
  rows.thin = subdivided(rows.thin, order_);
  rows.thick = subdivided(rows.thick, order_);
  const int columns = node_columns(), interface = interface_row();
  for (int i = 0; i < columns; ++i) {
    const double t = T(x_[i]), gamma = (t - T.min()) / (T.max() - T.min());
    std::vector<double> heights(rows.thin.size());
    for (std::size_t k = 0; k < heights.size(); ++k)
      heights[k] = ((1.0 - gamma) * rows.thin[k] + gamma * rows.thick[k]) * (height_ - t);
    place_column(i, t, heights);
  }
  xw_.assign(std::size_t(interface) * columns, 0.0);  // node rows 0 .. interface - 1
  for (int j = 0; j < interface; ++j)
    for (int i = 0; i < columns; ++i) {
      const std::size_t node = std::size_t(j) * columns + i;
      const double depth = y_[std::size_t(interface) * columns + i] - y_[node];
      const double b = std::max(0.0, 1.0 - depth / rows.blend_depth);
      xw_[node] = (1.0 - b) * (width_ * i / columns) + b * x_[i];
    }
}

std::array<double, 2> SlabMesh::node_position(std::int64_t node) const {
  const bool blended = !xw_.empty() && node_row(node) < interface_row();
  return {blended ? xw_[std::size_t(node)] : x_[std::size_t(node_column(node))], y_[std::size_t(node)]};
}

SlabMesh::CellNodes SlabMesh::cell_nodes(std::int64_t cell) const {
  const int i = int(cell % nx_), j = int(cell / nx_);
  const ElementShape& s = shape();
  CellNodes nodes;
  nodes.count = s.nodes;
  for (int a = 0; a < s.nodes; ++a)
    nodes.id[std::size_t(a)] = node_id(order_ * i + s.lattice[a][0], order_ * j + s.lattice[a][1]);
  return nodes;
}

std::array<double, 2 * kMaxCellNodes> SlabMesh::cell_coords(std::int64_t cell) const {
  const int i = int(cell % nx_);
  const ElementShape& s = shape();
  const auto n = cell_nodes(cell);
  std::array<double, 2 * kMaxCellNodes> X{};
  for (int a = 0; a < s.nodes; ++a) {
    const auto p = node_position(n[a]);
    const bool seam = order_ * i + s.lattice[a][0] == node_columns();
    X[2 * a] = seam ? p[0] + width_ : p[0];  // unwrapped across the seam
    X[2 * a + 1] = p[1];
  }
  return X;
}

double SlabMesh::max_aspect_ratio(Region region) const {
  double worst = 1.0;
  const int j0 = region == Region::Gray ? n_white_ : 0, j1 = region == Region::Gray ? ny() : n_white_;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < nx_; ++i) {
      const auto X = cell_coords(std::int64_t(j) * nx_ + i);  // corners 0, 1, 2, 3 counter-clockwise
      const double dx = uniform_ ? width_ / nx_ : X[2] - X[0];
      const double h = X[7] - X[1];
      if (h <= 0.0) throw std::logic_error("SlabMesh: non-positive cell height");
      worst = std::max(worst, std::max(h / dx, dx / h));
    }
  return worst;
}

namespace {

// Whether the quadrilateral of corners (x, y)[0..3], counter-clockwise, has a corner whose two
// edges turn clockwise.
bool inverted_quad(const double (*c)[2]) {
  for (int a = 0; a < 4; ++a) {
    const int b = (a + 1) % 4, d = (a + 3) % 4;
    const double cross = (c[b][0] - c[a][0]) * (c[d][1] - c[a][1]) - (c[b][1] - c[a][1]) * (c[d][0] - c[a][0]);
    if (!(cross > 0.0)) return true;
  }
  return false;
}

}  // namespace

std::int64_t SlabMesh::inverted_cells() const {
  std::int64_t inverted = 0;
  const int p = order_, columns = node_columns();
  const auto corner = [&](int I, int J, double* c) {
    const auto q = node_position(node_id(I, J));
    c[0] = I == columns ? q[0] + width_ : q[0];
    c[1] = q[1];
  };
  for (std::int64_t cell = 0; cell < num_cells(); ++cell) {
    const int i = int(cell % nx_), j = int(cell / nx_);
    bool bad = false;
    for (int b = 0; b < p && !bad; ++b)
      for (int a = 0; a < p && !bad; ++a) {  // the lattice quadrilaterals of the cell
        const int I = p * i + a, J = p * j + b;
        double c[4][2];
        corner(I, J, c[0]);
        corner(I + 1, J, c[1]);
        corner(I + 1, J + 1, c[2]);
        corner(I, J + 1, c[3]);
        bad = inverted_quad(c);
      }
    inverted += bad ? 1 : 0;
  }
  return inverted;
}

std::string mesh_problem(const SlabMesh& mesh) {
  for (std::int64_t n = 0; n < mesh.num_nodes(); ++n) {
    const auto p = mesh.node_position(n);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      return "node coordinates are not finite numbers (the geometry is too large for double precision)";
  }
  if (const std::int64_t inverted = mesh.inverted_cells(); inverted > 0)
    return std::to_string(inverted) + " of " + std::to_string(mesh.num_cells()) +
           " cells are inverted; use mesh.columns: uniform";
  const double aspect = std::max(mesh.max_aspect_ratio(Region::White), mesh.max_aspect_ratio(Region::Gray));
  if (aspect > kMaxCellAspectRatio) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "cells stretched %.3g : 1, more than the %.0e a run can solve accurately (geometry.width, "
                  "mesh.cells_x, mesh.level, mesh.max_aspect)",
                  aspect, kMaxCellAspectRatio);
    return text;
  }
  return "";
}

}  // namespace gyrify
