// Symmetric banded matrices and their Cholesky factorisation A = L L^T, in LAPACK's lower band
// layout (dpbtrf with UPLO = 'L'): entry A(i, j), j <= i <= j + kd, is held at ab[j (kd + 1) + i - j].
// Teuchos::LAPACK wraps no banded Cholesky, so this is the textbook one; its only use is the
// bilayer's 1-D stiffness (engine/plate/BilayerStability.hpp), where the test of positive
// definiteness is whether every pivot is positive.
#pragma once

#include <vector>

namespace gyrify {

struct SymmetricBand {
  SymmetricBand(int order, int half_bandwidth);

  int n;   // order
  int kd;  // half bandwidth: A(i, j) = 0 for |i - j| > kd
  std::vector<double> ab;

  // The stored entry (i, j) or (j, i); |i - j| <= kd.
  double& at(int i, int j);
  double at(int i, int j) const;
};

// Overwrites `a` with its Cholesky factor L; false (a left part factored) if a pivot is not
// positive, i.e. the matrix is not positive definite.
bool cholesky(SymmetricBand& a);

// Solves L L^T x = b in place, `l` from cholesky().
void cholesky_solve(const SymmetricBand& l, std::vector<double>& b);

// A x.
std::vector<double> multiply(const SymmetricBand& a, const std::vector<double>& x);

}  // namespace gyrify
