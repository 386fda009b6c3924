// Structured, x-periodic quadrilateral mesh of the slab [0, L_b) x [0, H] (docs/physics.md, The body).
//
// Cells: cell (i, j), i = 0..nx-1 (periodic), j = 0..ny-1 (row 0 at the clamped bottom), has id
// j * nx + i. Its nodes lie on a lattice of p = mesh.order lattice steps per cell: node (I, J),
// I = 0..p nx - 1 (periodic: lattice column p nx is column 0), J = 0..p ny (row 0 the clamped
// bottom, row p ny the free top), has global id J * (p nx) + I; cell (i, j) holds the nodes
// (p i + a, p j + b), a, b = 0..p, in the order of engine/mesh/ElementShape.hpp (for p = 1:
// (i, j), (i+1, j), (i+1, j+1), (i, j+1), counter-clockwise). The lattice of order p is placed
// as the lattice of order 1 with every cell cut into p x p (its nodes on the columns and rows of
// the finer mesh, so on the exact interface y = H - T(x) and the exact column lines).
// Cell row j_interface = n_white (lattice row p n_white) is the gray/white interface and lies on
// y = H - T(x): every cell is wholly gray matter (j >= n_white) or wholly white matter. Each
// column has n_gray cells of height T(x)/n_gray; the white matter below is graded geometrically
// with depth (ratio `grading`) from the gray cell height, with cell heights bounded by
// max_aspect * (L_b / nx), then scaled per column to fill the depth H - T(x). With mesh.columns =
// follow_thickness the columns stand closer where the cortex is thinner
// (engine/mesh/ColumnPositions.hpp): every column has n_gray cells about as high as it is wide;
// below the interface the columns blend back to uniform ones with depth, and the white rows are
// a blend, by the local thickness, of those graded under the thinnest and under the thickest
// cortex (SlabMesh.cpp, graded_rows).
// mesh.cells_across = k is a self-similar family: the mesh above for one cell across the thinnest
// cortex (the base map), every cell then cut into k x k (SlabMesh.cpp, refinement), so that the
// mesh at 2k refines every cell of the mesh at k (docs/accuracy.md, Self-similar refinement); the
// lattice of order 2 at k is that of order 1 at 2k.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/mesh/ElementShape.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

enum class Region : std::int32_t { White = 0, Gray = 1 };

// Bounds of the mesh arithmetic (int rows and columns, 64-bit ids): a scene whose mesh would
// exceed them is refused before anything is allocated.
constexpr double kMaxRows = 1 << 20;
constexpr std::int64_t kMaxCells = std::int64_t(1) << 28;

struct MeshTooLarge : std::length_error {
  using std::length_error::length_error;
};

// The sizes of the scene's mesh, computed without building it; throws MeshTooLarge. nx, n_gray,
// n_white count cells; nodes and dofs those of the scene's element order.
struct MeshSize {
  int order = 1;
  int nx = 0, n_gray = 0, n_white = 0;
  std::int64_t cells = 0, nodes = 0, dofs = 0;
};
MeshSize mesh_size(const Scene& scene);

class SlabMesh {
 public:
  // Builds the mesh for the scene's geometry and mesh settings.
  explicit SlabMesh(const Scene& scene);

  // Cells along x and up, and of each layer.
  int nx() const { return nx_; }
  int ny() const { return n_white_ + n_gray_; }
  int n_gray() const { return n_gray_; }
  int n_white() const { return n_white_; }
  std::int64_t num_cells() const { return std::int64_t(nx_) * ny(); }
  // The element order p and the node lattice: p nx columns, p ny + 1 rows; the top (free
  // surface) and the interface rows of nodes.
  int order() const { return order_; }
  const ElementShape& shape() const { return element_shape(order_); }
  int node_columns() const { return order_ * nx_; }
  int top_row() const { return order_ * ny(); }
  int interface_row() const { return order_ * n_white_; }
  std::int64_t num_nodes() const { return std::int64_t(node_columns()) * (top_row() + 1); }
  double width() const { return width_; }
  // The narrowest column of cells (L_b / nx for uniform columns).
  double min_column_width() const { return min_width_; }
  bool uniform_columns() const { return uniform_; }
  double height() const { return height_; }

  // Node (I, J) of the lattice, I taken periodically.
  std::int64_t node_id(int i, int j) const {
    const int n = node_columns();
    return std::int64_t(j) * n + ((i % n + n) % n);
  }
  int node_row(std::int64_t node) const { return int(node / node_columns()); }
  int node_column(std::int64_t node) const { return int(node % node_columns()); }
  // Reference position of a node (x in [0, L_b)).
  std::array<double, 2> node_position(std::int64_t node) const;

  // The cell's nodes in the order of its ElementShape.
  struct CellNodes {
    std::array<std::int64_t, kMaxCellNodes> id{};
    int count = 0;
    std::int64_t operator[](int a) const { return id[std::size_t(a)]; }
    const std::int64_t* begin() const { return id.data(); }
    const std::int64_t* end() const { return id.data() + count; }
  };
  CellNodes cell_nodes(std::int64_t cell) const;
  int nodes_per_cell() const { return shape().nodes; }
  // Reference positions of the cell's nodes, unwrapped across the periodic seam (x may equal L_b),
  // x_a, y_a for the first shape().nodes nodes.
  std::array<double, 2 * kMaxCellNodes> cell_coords(std::int64_t cell) const;
  Region cell_region(std::int64_t cell) const { return (cell / nx_) >= n_white_ ? Region::Gray : Region::White; }

  // Largest height/width (or width/height) ratio over the cells of one layer. The white
  // matter's is bounded by mesh.max_aspect; the gray matter's follows from the gray cell count
  // (flat cells where the cortex is thinnest).
  double max_aspect_ratio(Region region) const;
  // Cells with a corner whose two edges turn clockwise (a non-positive corner Jacobian) in any of
  // the p x p lattice quadrilaterals they hold: 0 for
  // uniform columns, and for following columns since their rows and leans are limited (down to
  // periods of 2 T0 at A = 0.95 T0; docs/accuracy.md, Steep cortices on following columns).
  std::int64_t inverted_cells() const;

 private:
  int order_ = 1;
  int nx_ = 0;
  int n_gray_ = 0;
  int n_white_ = 0;
  double width_ = 0.0;
  double height_ = 0.0;
  void place_column(int i, double t, const std::vector<double>& white_heights);
  void place_uniform(const Scene& scene);
  void place_graded(const Scene& scene);

  bool uniform_ = true;
  double min_width_ = 0.0;
  // On the node lattice (I, J), I < p nx:
  std::vector<double> x_;   // x_[I]: position of lattice column I at the interface and above, I = 0..p nx
  std::vector<double> xw_;  // graded columns: xw_[node], x of a white node (below the interface row)
  std::vector<double> y_;   // y_[node]: height of the node
};

// Vertical layout of uniform columns: the same in every column, scaled to its depth.
struct ColumnLayout {
  int n_gray = 0;
  std::vector<double> white_fractions;  // cell heights of the white matter, top to bottom, sum 1
};
ColumnLayout column_layout(const Scene& scene, int nx);
// Rows of cells for a given number of columns, of either kind of columns (used to pick nx from a
// refinement level).
struct MeshRows {
  int n_gray = 0, n_white = 0;
};
MeshRows mesh_rows(const Scene& scene, int nx);
// Number of columns whose total cell count is closest to 2^level.
int columns_for_level(const Scene& scene, int level);

// The most stretched cell a run accepts (height/width or width/height): the stiffness of a Q1
// cell of aspect ratio r spans r^2 between its stiff and soft directions, and beyond 1e4 that
// leaves too few of double precision's 16 digits to the equilibrium (the shipped meshes reach 100).
inline constexpr double kMaxCellAspectRatio = 1e4;

// Why no run can compute on `mesh`, or "": coordinates that are not finite numbers (geometry too
// large for the arithmetic), inverted cells, or cells stretched beyond kMaxCellAspectRatio. What
// `gyrify check` and `gyrify run` both refuse (exit 2) before anything is computed.
std::string mesh_problem(const SlabMesh& mesh);

}  // namespace gyrify
