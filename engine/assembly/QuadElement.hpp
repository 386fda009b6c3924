// Quadrilateral element of the growing body, plane strain, of either order (ElementShape.hpp:
// bilinear Q1 with 2 x 2 Gauss points, biquadratic Q2 with 3 x 3). For one cell with reference
// nodes X_a and displacements u_a (a = 0 .. n-1):
//   F = I + sum_a u_a (x) grad_X N_a,   F_e = F F_g^-1,
//   W_cell = sum_q w_q j_q J_g psi(F_e)                      (energy of the cell)
//   r_ai   = sum_q w_q j_q P_iJ dN_a/dX_J,  P = J_g P_e(F_e) F_g^-T   (internal force, = dW/du_ai)
//   K_aibk = dr_ai/du_bk                                     (consistent tangent)
// where j_q is the Jacobian determinant of the isoparametric map at Gauss point q. The material
// law (psi, P_e, A_e: engine/material/MaterialLaw.hpp), the growth law (F_g:
// engine/material/GrowthLaw.hpp) and the element order (the shape table) are what the kernel is
// given: it knows none of them.
// DOF order inside a cell: 2*a + i (node a, component i: 0 = x, 1 = y).
// Knows nothing of Trilinos; the global assembler scatters these into Tpetra objects.
#pragma once

#include <array>

#include "engine/material/CauchyStress.hpp"
#include "engine/material/GrowthLaw.hpp"
#include "engine/material/MaterialLaw.hpp"
#include "engine/mesh/ElementShape.hpp"

namespace gyrify {

// Sized for the largest element; an element of n nodes uses the first 2n entries.
using CellCoords = std::array<double, kMaxCellDofs>;  // X_0x, X_0y, X_1x, ... (reference positions)
using CellVector = std::array<double, kMaxCellDofs>;  // u or r, DOF order 2*a + i
// K, row-major with the row stride kMaxCellDofs whatever the order: entry (2*a+i, 2*b+k).
using CellMatrix = std::array<double, kMaxCellDofs * kMaxCellDofs>;
inline constexpr int cell_entry(int row, int col) { return row * kMaxCellDofs + col; }

struct QuadElementResult {
  double energy = 0.0;
  CellVector residual{};
  CellMatrix tangent{};
  double min_J = 0.0;  // smallest det F over the Gauss points
  bool valid = true;   // false if det F <= 0 at any Gauss point (energy = +inf, residual/tangent unset)
};

enum QuadElementRequest : unsigned { kEnergy = 1u, kResidual = 2u, kTangent = 4u };

// The growth of one cell: its law, its layer and the growth parameter.
struct CellGrowth {
  const GrowthLaw& law;
  Layer layer = Layer::gray;
  double theta = 1.0;
  GrowthPoint at(double x) const { return law.at(theta, x, layer); }
};

// Evaluates what `request` asks for (a bitwise OR of QuadElementRequest).
void evaluate_quad(const ElementShape& shape, const CellCoords& X, const CellVector& u, const MaterialLaw& law,
                   const CellGrowth& growth, unsigned request, QuadElementResult& out);

// Reference area of the cell (the Gauss sum of w_q j_q).
double quad_area(const ElementShape& shape, const CellCoords& X);

// A Gauss point of the cell: its reference position, its weight w_q j_q and the shape functions
// there, so that a body force density q(X) has the work-conjugate nodal loads
// F_a = sum_q weight_q N_a(X_q) q(X_q) (the integral of N_a q over the cell, to the rule's order).
struct QuadPoint {
  double x = 0.0, y = 0.0;
  double weight = 0.0;
  std::array<double, kMaxCellNodes> N{};
};
struct QuadPoints {
  int count = 0;
  std::array<QuadPoint, kMaxCellPoints> point{};
  const QuadPoint* begin() const { return point.data(); }
  const QuadPoint* end() const { return point.data() + count; }
};
QuadPoints quad_points(const ElementShape& shape, const CellCoords& X);

// H = grad u at the cell centre (xi = eta = 0), row-major {xx, xy, yx, yy}.
Mat2 centre_gradient(const ElementShape& shape, const CellCoords& X, const CellVector& u);

// The stress state of a cell, evaluated at its centre (xi = eta = 0), one value per cell: for a
// bilinear parallelogram the gradient there is the cell's mean, and the spurious shear that the
// bilinear element's bending mode carries at the Gauss points vanishes there (the element's
// Barlow point). docs/observables.md, Stress fields.
struct CellStress {
  CauchyStress cauchy;  // of F_e = F F_g^-1 at the centre
  double J_g = 1.0;     // det F_g at the centre (the study's law: theta in the gray matter, 1 in the white)
};
CellStress cell_stress(const ElementShape& shape, const CellCoords& X, const CellVector& u, const MaterialLaw& law,
                       const CellGrowth& growth);

}  // namespace gyrify
