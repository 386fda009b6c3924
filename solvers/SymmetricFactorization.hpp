// A sparse symmetric-indefinite factorisation K = L D L^T of the tangent with MUMPS (its own C
// interface, SYM = 2: pivoting with 1x1 and 2x2 blocks), on any number of ranks: every rank hands
// MUMPS the lower triangle of its owned rows (distributed assembled input, ICNTL(18) = 3); the
// right-hand side is gathered to rank 0 and the solution spread back.
//
// The symbolic analysis (fill-reducing ordering, elimination tree) reads only the sparsity
// pattern, so it is kept while the pattern is unchanged (it changes only when contact pairs come
// or go) and each new matrix costs a numerical factorisation only. It is redone on any change,
// also when entries drop out: a kept superset would make the pivot order depend on the history
// of the run, and a run resumed from a checkpoint would not repeat the uninterrupted one bit for
// bit (as for the Jacobian's graph, engine/assembly/Assembler.cpp).
//
// Each new pattern is ordered on its own (MUMPS' automatic ordering: PORD here), unless
// fix_pivot_order() gave one pattern whose fill-reducing order every later analysis uses: on the
// direct route the Jacobian's graph in the reference configuration, from which later patterns
// differ by contact couplings only. An analysis with a given order is the symbolic factorisation
// alone (an eighth of PORD's time at 26k unknowns, the same fill on the W = 12 benchmark slab),
// and the order depends on the mesh only, not on the contact pairs of the moment, so a resumed
// run repeats the uninterrupted one bit for bit (docs/performance.md).
//
// Inertia for free: by Sylvester's law of inertia the number of negative pivots of D is the
// number of negative eigenvalues of K (MUMPS INFOG(12)); the root front is factored without
// ScaLAPACK (ICNTL(13) = 1) so that the count is exact on more than one rank.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/dofs/TpetraTypes.hpp"

namespace gyrify {

// What the last factor() factored: which call (serial, increasing from 1; 0 = none yet), the
// shift mu of K = K(u) + mu M its caller declared (0: the plain tangent) and the inertia.
struct FactorizationStamp {
  std::uint64_t serial = 0;
  double shift = 0.0;
  long long negative_eigenvalues = -1;  // of the factored K; -1 when that factor() failed

  // A plain tangent was factored after the call numbered `earlier`, and is the last one.
  bool plain_tangent_since(std::uint64_t earlier) const {
    return serial > earlier && shift == 0.0 && negative_eigenvalues >= 0;
  }
};

struct FactorizationCounts {
  int analyses = 0;        // symbolic analyses (a new sparsity pattern)
  int factorizations = 0;  // numerical factorisations
  int solves = 0;          // right-hand sides solved
  double analysis_seconds = 0.0, factor_seconds = 0.0, solve_seconds = 0.0;
};

class SymmetricFactorization {
 public:
  explicit SymmetricFactorization(const RCP<const Comm>& comm);
  ~SymmetricFactorization();
  SymmetricFactorization(const SymmetricFactorization&) = delete;
  SymmetricFactorization& operator=(const SymmetricFactorization&) = delete;

  // Collective. Every later analysis uses a fill-reducing pivot order of `pattern` (a graph on the
  // row map of the matrices to come) instead of ordering each new pattern; if MUMPS cannot order
  // it, each pattern keeps its own ordering.
  void fix_pivot_order(const CrsGraph& pattern);
  // Collective. Factors K (symmetric, square, rows = the owned DOFs; only entries with
  // column <= row are read), the tangent shifted by `shift` M (recorded in the stamp). False if
  // MUMPS fails (numerically singular, out of memory): then error() tells why and nothing is
  // factored.
  bool factor(const CrsMatrix& K, double shift = 0.0);
  // Collective. X = K^-1 B for the K of the last successful factor(); B and X on K's row map.
  void solve(const MultiVector& B, MultiVector& X) const;

  bool factored() const;
  // Of the last factor(): the number of negative eigenvalues of K (-1 if it failed).
  long long negative_eigenvalues() const;
  // Of the last factor() call.
  const FactorizationStamp& stamp() const;
  const std::string& error() const;
  FactorizationCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrify
