// The slab mesh: about 2^level cells, the gray/white interface on the mesh line y = H - T(x),
// every cell wholly gray or white, the cell aspect ratio within mesh.max_aspect, periodic
// numbering, and counter-clockwise cells of positive area.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/mesh/ColumnPositions.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/mesh/ThicknessField.hpp"

using namespace gyrify;

namespace {
// Bilinear cells, four across the cortex: the node lattice whose counts the tests below derive
// (the order-2 mesh is that lattice's cells taken 2 x 2: OrderTwoLatticeIsTheOrderOneMeshCutTwice).
Scene uneven_scene(int level) {
  Scene s;
  s.geometry.thickness = {0.45, 0.315, 10.0};
  s.mesh.level = level;
  s.mesh.gray_cells = 4;
  s.mesh.order = 1;
  return s;
}
double signed_area(const std::array<double, 2 * kMaxCellNodes>& X) {  // of the corners
  double a = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int l = (k + 1) % 4;
    a += X[2 * k] * X[2 * l + 1] - X[2 * l] * X[2 * k + 1];
  }
  return 0.5 * a;
}
}  // namespace

TEST(SlabMesh, CellCountFollowsTheLevel) {
  for (int level : {10, 12, 14, 16}) {
    const SlabMesh mesh(uneven_scene(level));
    const double ratio = double(mesh.num_cells()) / std::ldexp(1.0, level);
    EXPECT_GT(ratio, 0.8) << level;
    EXPECT_LT(ratio, 1.25) << level;
  }
}

TEST(SlabMesh, InterfaceIsAMeshLineAndAspectIsBounded) {
  for (double max_aspect : {2.0, 8.0, 16.0}) {
    Scene s = uneven_scene(13);
    s.mesh.max_aspect = max_aspect;
    const SlabMesh mesh(s);
    const ThicknessField T(s.geometry.thickness);
    // Tall white cells (height / width) are bounded; flat ones only occur right under a cortex
    // resolved by mesh.gray_cells cells, and are reported by max_aspect_ratio.
    double tallest = 0.0;
    const double dx = mesh.width() / mesh.nx();
    for (int j = 0; j < mesh.n_white(); ++j)
      for (int i = 0; i < mesh.nx(); ++i)
        tallest = std::max(
            tallest, (mesh.node_position(mesh.node_id(i, j + 1))[1] - mesh.node_position(mesh.node_id(i, j))[1]) / dx);
    EXPECT_LE(tallest, max_aspect * (1 + 1e-9)) << max_aspect;
    EXPECT_GT(tallest, 0.5 * max_aspect) << "the bound is reached in the deep white matter";
    EXPECT_GE(mesh.max_aspect_ratio(Region::White), tallest);
    EXPECT_GE(mesh.n_gray(), s.mesh.gray_cells);
    for (int i = 0; i < mesh.nx(); ++i) {
      const auto p = mesh.node_position(mesh.node_id(i, mesh.n_white()));
      EXPECT_NEAR(p[1], s.geometry.height - T(p[0]), 1e-12);
      EXPECT_EQ(mesh.node_position(mesh.node_id(i, 0))[1], 0.0);
      EXPECT_NEAR(mesh.node_position(mesh.node_id(i, mesh.ny()))[1], s.geometry.height, 1e-12);
    }
  }
}

TEST(SlabMesh, CellsArePositiveAndWhollyInOneLayer) {
  for (const char* columns : {"uniform", "follow_thickness", "thin"}) {
    Scene s = uneven_scene(12);
    s.mesh.columns = *choice_named<ColumnWidths>(columns == std::string("thin") ? "follow_thickness" : columns);
    if (columns == std::string("thin")) s.geometry.thickness = {0.1, 0.09, 10.0};  // the study's thinnest, A = 0.9 T0
    const SlabMesh mesh(s);
    const ThicknessField T(s.geometry.thickness);
    double total = 0.0;
    for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
      const auto X = mesh.cell_coords(c);
      const double a = signed_area(X);
      ASSERT_GT(a, 0.0) << "cell " << c;
      total += a;
      double yc = 0.0, xc = 0.0;
      for (int k = 0; k < 4; ++k) {
        xc += 0.25 * X[2 * k];
        yc += 0.25 * X[2 * k + 1];
      }
      const bool gray = yc > s.geometry.height - T(xc);
      EXPECT_EQ(gray, mesh.cell_region(c) == Region::Gray) << "cell " << c;
    }
    EXPECT_NEAR(total, s.geometry.width * s.geometry.height, 1e-9) << columns;
  }
}

TEST(SlabMesh, NumberingIsPeriodic) {
  const SlabMesh mesh(uneven_scene(10));
  const int nx = mesh.nx();
  EXPECT_EQ(mesh.node_id(nx, 3), mesh.node_id(0, 3));
  EXPECT_EQ(mesh.node_id(-1, 3), mesh.node_id(nx - 1, 3));
  const auto seam = mesh.cell_nodes(nx - 1);  // last cell of the bottom row
  EXPECT_EQ(seam[1], mesh.node_id(0, 0));
  EXPECT_NEAR(mesh.cell_coords(nx - 1)[2], mesh.width(), 1e-12);  // unwrapped across the seam
}

// Columns that follow the cortex (engine/mesh/ColumnPositions.hpp), at the study's most uneven
// cortex, A = 0.9 T0: the closed-form F against a quadrature of 1 / T; every column as wide as
// the local thickness over the same number, to O(dx^2); the interface on its mesh line; each
// column's white cells within max_aspect of its width; about 2^level cells; and the columns the
// thinnest cortex needs, against uniform columns as fine there.
TEST(SlabMesh, ColumnsFollowTheThickness) {
  Scene s = uneven_scene(13);
  s.geometry.thickness = {0.2, 0.18, 10.0};
  s.mesh.columns = ColumnWidths::follow_thickness;
  const ThicknessField T(s.geometry.thickness);
  // F(x) = integral of 1 / T: closed form against the midpoint rule (periodic, spectrally accurate).
  const int N = 200000;
  double F = 0.0;
  for (int k = 0; k < N; ++k) {
    const double x = (k + 0.5) * 7.3 / N;
    F += 7.3 / N / T(x);
  }
  EXPECT_NEAR(inverse_thickness_integral(s.geometry.thickness, 7.3), F, 1e-9 * F);
  EXPECT_NEAR(inverse_thickness_integral(s.geometry.thickness, 10.0), 10.0 / std::sqrt(0.2 * 0.2 - 0.18 * 0.18), 1e-9);

  const SlabMesh mesh(s);
  const double ratio = double(mesh.num_cells()) / std::ldexp(1.0, 13);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
  const double per_width = thickness_per_width(s, mesh.nx());
  double worst = 0.0, tallest = 0.0;
  for (int i = 0; i < mesh.nx(); ++i) {
    const int top = mesh.n_white();  // the interface row: graded columns from here up
    const double x0 = mesh.node_position(mesh.node_id(i, top))[0];
    const double x1 = i + 1 < mesh.nx() ? mesh.node_position(mesh.node_id(i + 1, top))[0] : mesh.width();
    worst = std::max(worst, std::abs((x1 - x0) * per_width / T(0.5 * (x0 + x1)) - 1.0));
    EXPECT_NEAR(mesh.node_position(mesh.node_id(i, top))[1], s.geometry.height - T(x0), 1e-12);
    EXPECT_EQ(mesh.node_position(mesh.node_id(i, 0))[0], mesh.width() * i / mesh.nx()) << "uniform at the bottom";
    for (int j = 0; j < mesh.n_white(); ++j) {
      const auto X = mesh.cell_coords(std::int64_t(j) * mesh.nx() + i);
      tallest = std::max(tallest, (X[7] - X[1]) / (X[2] - X[0]));  // left height / bottom width
    }
  }
  EXPECT_LT(worst, 3e-3) << "width x (T / width) / T(x_mid) - 1";  // measured 1.4e-3
  EXPECT_LE(tallest, s.mesh.max_aspect * 1.1);  // the bound holds at each row's top; the cell widens below
  EXPECT_GE(mesh.n_gray(), int(std::ceil(per_width - 1e-9)));
  EXPECT_NEAR(mesh.min_column_width(), T.min() / per_width, 1e-3 * T.min() / per_width);

  // Uniform columns with as many cells across the thinnest cortex need T0 sqrt(1 - 0.81) / (T0 - A)
  // = 4.36 times the columns.
  Scene u = s;
  u.mesh.columns = ColumnWidths::uniform;
  u.mesh.cells_x = int(std::ceil(mesh.nx() * std::sqrt(0.2 * 0.2 - 0.18 * 0.18) / 0.02));
  u.mesh.gray_cells = mesh.n_gray();
  const SlabMesh uniform(u);
  EXPECT_GE(T.min() / (uniform.width() / uniform.nx()), T.min() / mesh.min_column_width() * (1 - 1e-3));
  EXPECT_GT(double(uniform.num_cells()) / mesh.num_cells(), 3.0);
}

// mesh.cells_across = k: square cells, k across the thinnest cortex, whatever the level says.
TEST(SlabMesh, CellsAcrossTheThinnestCortexAreSquare) {
  Scene h;  // homogeneous: nx = k L_b / T0 columns, k gray rows, every gray cell square
  h.geometry.thickness = {0.25, 0.0, 10.0};
  h.mesh.cells_across = 3;
  h.mesh.level = 20;
  const SlabMesh square(h);
  EXPECT_EQ(square.nx(), 120);
  EXPECT_EQ(square.n_gray(), 3);

  Scene u = uneven_scene(20);  // uniform columns: k times the fewest with dx <= T0 - A, each cut k ways
  u.mesh.cells_across = 4;
  const SlabMesh uniform(u);
  const double T_min = 0.45 - 0.315, dx = uniform.width() / uniform.nx();
  EXPECT_EQ(uniform.nx() % 4, 0);
  EXPECT_LE(dx, T_min / 4);
  EXPECT_GT(uniform.width() / (uniform.nx() / 4 - 1), T_min);
  EXPECT_EQ(uniform.n_gray(), 4 * int(std::lround(0.45 / (4 * dx))));  // about square cells of T0, cut 4 ways

  Scene g = u;  // following columns: exactly k rows, cells at most as high as wide, nearly square
  g.mesh.columns = ColumnWidths::follow_thickness;
  const SlabMesh graded(g);
  EXPECT_EQ(graded.n_gray(), 4);
  EXPECT_GE(graded.min_column_width(), T_min / 4 * (1 - 1e-3));
  EXPECT_LT(graded.min_column_width(), T_min / 4 * (1 + 2.0 / graded.nx()) * (1 + 1e-3));
  EXPECT_LT(graded.num_cells(), uniform.num_cells() / 2) << "the thin cortex alone asks for narrow columns";
}

// mesh.cells_across is a self-similar family (SlabMesh.cpp, refinement): the mesh at 2k cells
// across cuts every cell of the mesh at k into 2 x 2, so every node of the coarser mesh is a node
// of the finer one, (i, j) -> (2i, 2j), for both kinds of columns, an uneven cortex included.
TEST(SlabMesh, CellsAcrossRefinesByCuttingEveryCell) {
  for (const char* columns : {"uniform", "follow_thickness"})
    for (int k : {2, 3}) {
      Scene s = uneven_scene(20);
      s.mesh.columns = *choice_named<ColumnWidths>(columns);
      s.mesh.cells_across = k;
      const SlabMesh coarse(s);
      s.mesh.cells_across = 2 * k;
      const SlabMesh fine(s);
      ASSERT_EQ(fine.nx(), 2 * coarse.nx()) << columns << " " << k;
      ASSERT_EQ(fine.n_gray(), 2 * coarse.n_gray());
      ASSERT_EQ(fine.n_white(), 2 * coarse.n_white());
      double apart = 0.0;
      for (int j = 0; j <= coarse.ny(); ++j)
        for (int i = 0; i < coarse.nx(); ++i) {
          const auto p = coarse.node_position(coarse.node_id(i, j)), q = fine.node_position(fine.node_id(2 * i, 2 * j));
          apart = std::max({apart, std::abs(p[0] - q[0]), std::abs(p[1] - q[1])});
        }
      EXPECT_LT(apart, 1e-12) << columns << " " << k;
      // ... and the finer mesh's other nodes halve the coarser cells' edges (along x here).
      const auto a = fine.node_position(fine.node_id(0, 0)), b = fine.node_position(fine.node_id(1, 0)),
                 c = fine.node_position(fine.node_id(2, 0));
      EXPECT_NEAR(b[0] - a[0], c[0] - b[0], 1e-12 + 0.01 * (c[0] - a[0]));
    }
}

// The node lattice of order 2 at k is that of order 1 at 2k, node for node, for both kinds of
// columns on an uneven cortex: its mid-edge and centre nodes lie on the exact interface and
// column lines. Each cell holds the 9 lattice nodes of its 2 x 2 block, in the shape's order.
TEST(SlabMesh, OrderTwoLatticeIsTheOrderOneMeshCutTwice) {
  for (const char* columns : {"uniform", "follow_thickness"}) {
    Scene s = uneven_scene(20);
    s.mesh.columns = *choice_named<ColumnWidths>(columns);
    s.mesh.cells_across = 4;
    const SlabMesh fine(s);
    s.mesh.cells_across = 2;
    s.mesh.order = 2;
    const SlabMesh q2(s);
    ASSERT_EQ(q2.node_columns(), fine.nx()) << columns;
    ASSERT_EQ(q2.top_row(), fine.ny());
    ASSERT_EQ(q2.interface_row(), fine.n_white());
    ASSERT_EQ(q2.num_nodes(), fine.num_nodes());
    EXPECT_EQ(q2.num_cells() * 4, fine.num_cells());
    double apart = 0.0;
    for (std::int64_t n = 0; n < q2.num_nodes(); ++n) {
      const auto p = q2.node_position(n), q = fine.node_position(n);
      apart = std::max({apart, std::abs(p[0] - q[0]), std::abs(p[1] - q[1])});
    }
    EXPECT_LT(apart, 1e-12) << columns;
    const ElementShape& shape = q2.shape();
    ASSERT_EQ(q2.nodes_per_cell(), 9);
    for (std::int64_t c : {std::int64_t(0), std::int64_t(q2.nx() - 1), q2.num_cells() - 1}) {
      const auto nodes = q2.cell_nodes(c);
      const auto X = q2.cell_coords(c);
      const int i = int(c % q2.nx()), j = int(c / q2.nx());
      for (int a = 0; a < 9; ++a) {
        EXPECT_EQ(nodes[a], q2.node_id(2 * i + shape.lattice[a][0], 2 * j + shape.lattice[a][1]));
        const auto p = q2.node_position(nodes[a]);
        const bool seam = 2 * i + shape.lattice[a][0] == q2.node_columns();
        EXPECT_EQ(X[2 * a], seam ? p[0] + q2.width() : p[0]);
      }
      EXPECT_GT(signed_area(X), 0.0);
    }
    EXPECT_EQ(q2.inverted_cells(), 0) << columns;
    EXPECT_EQ(mesh_problem(q2), "");
  }
}

// The smallest corner sine of the mesh's cells (1 for rectangles, <= 0 for an inverted cell).
double smallest_corner_sine(const SlabMesh& mesh) {
  double worst = 1.0;
  for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = mesh.cell_coords(c);
    for (int a = 0; a < 4; ++a) {
      const int b = (a + 1) % 4, d = (a + 3) % 4;
      const double ux = X[2 * b] - X[2 * a], uy = X[2 * b + 1] - X[2 * a + 1];
      const double vx = X[2 * d] - X[2 * a], vy = X[2 * d + 1] - X[2 * a + 1];
      worst = std::min(worst, (ux * vy - uy * vx) / std::hypot(ux, uy) / std::hypot(vx, vy));
    }
  }
  return worst;
}

// Columns that follow a cortex that thickens steeply keep every cell's corners above 10 degrees
// over the study's range and beyond (T0 0.1 to 0.5 cm, A up to 0.95 T0, periods down to 2 T0, a
// shallow slab; the bound of SlabMesh.cpp, tilt x row slope <= 0.7, gives about 11 degrees).
// Before the rows were limited, 0.02 to 0.38 cm over 2 cm sheared 60 of 2 025 cells past
// inversion, and the phase map's corner, 0.05 to 0.95 cm over 10 cm, 41 of 2 821. Even a period
// as short as the thickness is not inverted (inverted_cells, which gyrify check still asks,
// finds none).
TEST(SlabMesh, SteepCortexKeepsTheCellsUpright) {
  struct Case {
    double width, height, T0, A, period;
    int k;
  };
  for (const Case& c :
       {Case{2.0, 10.0, 0.2, 0.18, 2.0, 2}, Case{10.0, 10.0, 0.5, 0.45, 10.0, 2}, Case{2.5, 10.0, 0.3, 0.27, 2.5, 3},
        Case{1.0, 10.0, 0.5, 0.475, 1.0, 4}, Case{2.5, 10.0, 0.1, 0.09, 2.5, 3}, Case{2.0, 2.0, 0.2, 0.18, 2.0, 2}}) {
    Scene s;
    s.geometry = {c.width, c.height, {c.T0, c.A, c.period}};
    s.mesh.cells_across = c.k;
    s.mesh.columns = ColumnWidths::follow_thickness;
    const SlabMesh mesh(s);
    EXPECT_EQ(mesh.inverted_cells(), 0) << c.T0 << " +- " << c.A << " over " << c.period;
    EXPECT_GT(smallest_corner_sine(mesh), std::sin(10.0 * M_PI / 180.0))
        << c.T0 << " +- " << c.A << " over " << c.period;
  }
  Scene s;
  s.geometry = {0.5, 10.0, {0.5, 0.475, 0.5}};
  s.mesh.cells_across = 2;
  s.mesh.columns = ColumnWidths::follow_thickness;
  EXPECT_EQ(SlabMesh(s).inverted_cells(), 0);
  EXPECT_GT(smallest_corner_sine(SlabMesh(s)), 0.0);
}

// With a uniform thickness the columns have nothing to follow: the mesh is the uniform one.
TEST(SlabMesh, ColumnsFollowingAUniformThicknessAreUniform) {
  Scene s;
  s.mesh.level = 11;
  Scene g = s;
  g.mesh.columns = ColumnWidths::follow_thickness;
  const SlabMesh a(s), b(g);
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  for (std::int64_t n = 0; n < a.num_nodes(); ++n) EXPECT_EQ(a.node_position(n), b.node_position(n)) << n;
  EXPECT_TRUE(b.uniform_columns());
}
