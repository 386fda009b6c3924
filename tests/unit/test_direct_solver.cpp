// The MUMPS L D L^T factorisation of the direct route (solvers/SymmetricFactorization), on 1 and
// 2 ranks, against exact results: the shifted 1-D Laplacian K = tridiag(-1, 2, -1) - s I of size
// n has the eigenvalues 2 - 2 cos(k pi / (n + 1)) - s, k = 1..n, so its inertia is known exactly;
// a solve must leave a residual at rounding level. The symbolic analysis is redone exactly when
// the sparsity pattern changes (counts().analyses).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "solvers/SymmetricFactorization.hpp"

using namespace gyrify;

namespace {

constexpr int kSize = 200;

// tridiag(-1, 2, -1) - shift I, without the couplings (i, i+1) for i in `cut`; with `extra`, also
// a coupling -0.5 between 0 and n-1 (a periodic seam).
RCP<CrsMatrix> laplacian(const RCP<const Map>& map, double shift, const std::vector<GO>& cut, bool extra) {
  auto K = Teuchos::rcp(new CrsMatrix(map, 4));
  const auto cut_at = [&](GO i) { return std::find(cut.begin(), cut.end(), i) != cut.end(); };
  for (LO l = 0; l < LO(map->getNodeNumElements()); ++l) {
    const GO i = map->getGlobalElement(l);
    std::vector<GO> cols{i};
    std::vector<double> vals{2.0 - shift};
    if (i > 0 && !cut_at(i - 1)) cols.push_back(i - 1), vals.push_back(-1.0);
    if (i + 1 < kSize && !cut_at(i)) cols.push_back(i + 1), vals.push_back(-1.0);
    if (extra && (i == 0 || i == kSize - 1)) cols.push_back(i == 0 ? kSize - 1 : 0), vals.push_back(-0.5);
    K->insertGlobalValues(i, Teuchos::ArrayView<const GO>(cols), Teuchos::ArrayView<const double>(vals));
  }
  K->fillComplete();
  return K;
}

long long exact_negative(double shift) {
  long long count = 0;
  for (int k = 1; k <= kSize; ++k) count += 2.0 - 2.0 * std::cos(k * M_PI / (kSize + 1)) - shift < 0.0;
  return count;
}

double relative_residual(const CrsMatrix& K, SymmetricFactorization& f) {
  Vector b(K.getRowMap()), x(K.getRowMap()), r(K.getRowMap());
  b.randomize();
  f.solve(b, x);
  K.apply(x, r);
  r.update(-1.0, b, 1.0);
  return r.norm2() / b.norm2();
}

}  // namespace

TEST(SymmetricFactorization, InertiaAndSolveOfAShiftedLaplacian) {
  const auto comm = Tpetra::getDefaultComm();
  const auto map = Teuchos::rcp(new Map(kSize, 0, comm));
  SymmetricFactorization f(comm);
  for (double shift : {0.0, 0.5, 1.3, 3.9}) {
    const RCP<CrsMatrix> K = laplacian(map, shift, {}, false);
    ASSERT_TRUE(f.factor(*K)) << f.error();
    EXPECT_EQ(f.negative_eigenvalues(), exact_negative(shift)) << "shift " << shift;
    EXPECT_LT(relative_residual(*K, f), 1e-10) << "shift " << shift;
  }
  EXPECT_EQ(f.counts().analyses, 1);  // one pattern, one analysis
  EXPECT_EQ(f.counts().factorizations, 4);
}

TEST(SymmetricFactorization, AnalysedAgainExactlyWhenThePatternChanges) {
  const auto comm = Tpetra::getDefaultComm();
  const auto map = Teuchos::rcp(new Map(kSize, 0, comm));
  SymmetricFactorization f(comm);
  const RCP<CrsMatrix> full = laplacian(map, 0.7, {}, false);
  ASSERT_TRUE(f.factor(*full));
  ASSERT_TRUE(f.factor(*laplacian(map, 0.9, {}, false)));  // other values, the same pattern
  EXPECT_EQ(f.counts().analyses, 1);
  // Fewer couplings (cut into three chains), then one more (a periodic seam): each a new pattern.
  const RCP<CrsMatrix> subset = laplacian(map, 0.7, {40, 150}, false);
  ASSERT_TRUE(f.factor(*subset));
  EXPECT_EQ(f.counts().analyses, 2);
  EXPECT_LT(relative_residual(*subset, f), 1e-10);
  const RCP<CrsMatrix> superset = laplacian(map, 0.7, {}, true);
  ASSERT_TRUE(f.factor(*superset));
  EXPECT_EQ(f.counts().analyses, 3);
  EXPECT_LT(relative_residual(*superset, f), 1e-10);
  ASSERT_TRUE(f.factor(*full));
  EXPECT_EQ(f.counts().analyses, 4);
  EXPECT_EQ(f.negative_eigenvalues(), exact_negative(0.7));
  EXPECT_LT(relative_residual(*full, f), 1e-10);
}

// With the pivot order fixed to that of one pattern (the reference graph of the direct route),
// matrices of other patterns (a seam added, couplings cut) are still factored exactly: the same
// inertia, a residual at rounding level; each new pattern costs a symbolic analysis (with the
// given order) after the one that ordered the fixed pattern.
TEST(SymmetricFactorization, AFixedPivotOrderServesOtherPatterns) {
  const auto comm = Tpetra::getDefaultComm();
  const auto map = Teuchos::rcp(new Map(kSize, 0, comm));
  SymmetricFactorization f(comm);
  f.fix_pivot_order(*laplacian(map, 0.0, {}, false)->getCrsGraph());
  EXPECT_EQ(f.counts().analyses, 1);
  EXPECT_FALSE(f.factored());
  int analyses = 1;
  for (const RCP<CrsMatrix>& K : {laplacian(map, 0.7, {}, false), laplacian(map, 1.3, {}, true),
                                  laplacian(map, 1.3, {40, 150}, false), laplacian(map, 3.9, {}, false)}) {
    ASSERT_TRUE(f.factor(*K)) << f.error();
    EXPECT_EQ(f.counts().analyses, ++analyses);
    EXPECT_LT(relative_residual(*K, f), 1e-10);
  }
  EXPECT_EQ(f.negative_eigenvalues(), exact_negative(3.9));
}

// Every factorisation is stamped with its call's serial number, the shift its caller declared
// and its inertia; a failed one with the inertia -1, so that no caller mistakes an earlier
// factorisation's inertia for the one it asked for (solvers/StepSolver.cpp).
TEST(SymmetricFactorization, StampsEachFactorisationWithItsShiftAndInertia) {
  const auto comm = Tpetra::getDefaultComm();
  const auto map = Teuchos::rcp(new Map(kSize, 0, comm));
  SymmetricFactorization f(comm);
  EXPECT_EQ(f.stamp().serial, 0u);
  ASSERT_TRUE(f.factor(*laplacian(map, 0.5, {}, false)));
  EXPECT_EQ(f.stamp().serial, 1u);
  EXPECT_EQ(f.stamp().shift, 0.0);
  EXPECT_EQ(f.stamp().negative_eigenvalues, exact_negative(0.5));
  EXPECT_TRUE(f.stamp().plain_tangent_since(0));
  EXPECT_FALSE(f.stamp().plain_tangent_since(1));
  ASSERT_TRUE(f.factor(*laplacian(map, 1.3, {}, false), 0.25));  // declared as K + 0.25 M
  EXPECT_EQ(f.stamp().serial, 2u);
  EXPECT_EQ(f.stamp().shift, 0.25);
  EXPECT_EQ(f.stamp().negative_eigenvalues, exact_negative(1.3));
  EXPECT_FALSE(f.stamp().plain_tangent_since(0));  // the last one factored was shifted
  std::vector<GO> every_coupling(kSize);
  for (GO i = 0; i < kSize; ++i) every_coupling[i] = i;
  EXPECT_FALSE(f.factor(*laplacian(map, 2.0, every_coupling, false)));  // the zero matrix
  EXPECT_FALSE(f.factored());
  EXPECT_EQ(f.stamp().serial, 3u);
  EXPECT_EQ(f.stamp().negative_eigenvalues, -1);
  EXPECT_FALSE(f.stamp().plain_tangent_since(2));
}
