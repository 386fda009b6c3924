// The perturbation's two kinds (engine/assembly/PerturbationField.hpp), on 1 and 2 ranks: the work
// W_h = sum_n f_n u_y(X_n) of the nodal forces on one fixed smooth displacement, on four meshes
// each twice as fine as the last in both directions.
//   band_limited: W_h converges at second order to the integral of q u_y over the cortex, which is
//                 computed here independently (a fine quadrature in x of q times the exact
//                 integral of u_y through the cortex's depth);
//   nodal:        W_h does not converge (each mesh draws a new, independent field).
// Also: the density's root-mean-square is a E_GM / (sqrt(3) T0), the same as the nodal field's.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Map.hpp>

#include "engine/assembly/PerturbationField.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/mesh/ThicknessField.hpp"

using namespace gyrify;

namespace {

Scene slab(const std::string& kind, int nx) {
  Scene s;
  s.geometry.width = 2.0;
  s.geometry.height = 1.0;
  s.geometry.thickness = {0.2, 0.08, 1.0};
  s.mesh.cells_x = nx;
  s.mesh.gray_cells = nx / 8;  // square-ish gray cells, halved with the columns
  s.effects.noise.kind = *choice_named<NoiseKind>(kind);
  return s;
}

// The fixed displacement's vertical part, u_y = U(x) * y^2, and its exact integral through the
// cortex, from H - T(x) to H.
double U(double x) { return std::cos(2.0 * M_PI * 3.0 * x / 2.0 + 0.4) + 0.5 * std::sin(2.0 * M_PI * 5.0 * x / 2.0); }
double depth_integral(double H, double T) { return (H * H * H - (H - T) * (H - T) * (H - T)) / 3.0; }

double work(const Scene& scene) {
  const SlabMesh mesh(scene);
  const DofMap dofs(mesh, Tpetra::getDefaultComm());
  double W = 0.0;
  for (const NodalForce& n : perturbation_forces(dofs, scene, 0)) {
    const auto X = mesh.node_position(n.node);
    W += n.f_y * U(X[0]) * X[1] * X[1];
  }
  double total = 0.0;
  Teuchos::reduceAll(*Tpetra::getDefaultComm(), Teuchos::REDUCE_SUM, W, Teuchos::outArg(total));
  return total;
}

double exact_band_limited_work(const Scene& scene) {
  const ThicknessField T(scene.geometry.thickness);
  const int n = 20000;  // midpoints; q U T-integral is smooth and periodic, so this is spectrally accurate
  const double L = scene.geometry.width, h = L / n;
  double W = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * h;
    W += h * band_limited_density(scene, x, 0) * U(x) * depth_integral(scene.geometry.height, T(x));
  }
  return W;
}

const std::vector<int> kColumns = {16, 32, 64, 128};

}  // namespace

TEST(Perturbation, BandLimitedWorkConvergesAtSecondOrder) {
  const double exact = exact_band_limited_work(slab("band_limited", 16));
  std::vector<double> errors;
  for (int nx : kColumns) errors.push_back(std::abs(work(slab("band_limited", nx)) - exact));
  // Measured: relative errors 0.30, 0.084, 0.022, 0.0055 (orders 1.83, 1.96, 1.99) on 16 to 128 columns.
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 1.7) << "errors " << errors[k - 1] / exact << " " << errors[k] / exact << " from "
                          << kColumns[k - 1] << " to " << kColumns[k] << " columns";
  }
  EXPECT_LT(errors.back(), 1e-2 * std::abs(exact));
}

TEST(Perturbation, NodalWorkDoesNotConverge) {
  std::vector<double> W;
  for (int nx : kColumns) W.push_back(work(slab("nodal", nx)));
  // A converging sequence of second order would shrink its differences 16-fold over two halvings.
  const double first = std::abs(W[1] - W[0]), last = std::abs(W[3] - W[2]);
  EXPECT_GT(last, 0.1 * first);
  // and the differences are of the size of the values themselves.
  EXPECT_GT(last, 0.2 * std::abs(W[3]));
}

TEST(Perturbation, BothKindsHaveTheSameRootMeanSquareDensity) {
  const Scene s = slab("band_limited", 16);
  const int n = 4096;
  double sq = 0.0;
  for (int k = 0; k < n; ++k) sq += std::pow(band_limited_density(s, s.geometry.width * k / n, 0), 2) / n;
  const double rms = s.effects.noise.amplitude * s.materials.gray.E / (std::sqrt(3.0) * s.geometry.thickness.base);
  EXPECT_NEAR(std::sqrt(sq), rms, 1e-9 * rms);  // exact: n samples of a trigonometric sum of degree M < n / 2
  EXPECT_EQ(band_modes(s), 8);                  // floor(2 / (2 x 0.12))
}
