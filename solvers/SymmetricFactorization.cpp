#include "solvers/SymmetricFactorization.hpp"

#include <dmumps_c.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

namespace {

// MUMPS' control and information arrays are documented 1-based: ICNTL(k) is icntl[k - 1].
constexpr int icntl(int k) { return k - 1; }
constexpr int kHostSolvesOnly = -1;  // ICNTL(1..3): no MUMPS output
constexpr int kMaxMemoryRetries = 4;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The phases' Teuchos timers (schema::timer_name, written to /timings of the result file), one each.
Teuchos::Time& analysis_timer() {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::direct_analysis));
  return *timer;
}
Teuchos::Time& factorization_timer() {
  static const auto timer =
      Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::direct_factorization));
  return *timer;
}
Teuchos::Time& solve_timer() {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::direct_solve));
  return *timer;
}

MPI_Comm raw_comm(const Comm& comm) {
  const auto& mpi = dynamic_cast<const Teuchos::MpiComm<int>&>(comm);
  return (*mpi.getRawMpiComm())();
}

}  // namespace

struct SymmetricFactorization::Impl {
  RCP<const Comm> comm;
  DMUMPS_STRUC_C id{};
  std::vector<MUMPS_INT> rows, cols;  // 1-based global indices of the lower-triangle entries
  std::vector<double> values;
  bool analysed = false, factored = false;
  FactorizationStamp stamp;
  std::string error;
  FactorizationCounts counts;
  std::vector<MUMPS_INT> pivot_order;  // PERM_IN on the host, once fix_pivot_order() ran
  RCP<const Map> owned, root;
  RCP<const Import> to_root;

  explicit Impl(const RCP<const Comm>& c) : comm(c) {
    id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(raw_comm(*comm)));
    id.par = 1;  // the host works too
    id.sym = 2;  // symmetric, possibly indefinite: L D L^T
    id.job = -1;
    dmumps_c(&id);
    id.icntl[icntl(1)] = id.icntl[icntl(2)] = id.icntl[icntl(3)] = kHostSolvesOnly;
    id.icntl[icntl(4)] = 0;
    id.icntl[icntl(5)] = 0;  // assembled matrix
    // Sequential ordering, automatic: Debian's MUMPS has PORD (METIS and SCOTCH are absent); METIS
    // nested dissection of the node graph given as PERM_IN was no faster (docs/performance.md).
    id.icntl[icntl(7)] = 7;
    // An analysis that reads the pattern only, not the values (no compressed ordering, no column
    // permutation): the pivot order is then a function of the pattern, and a run resumed from a
    // checkpoint, analysed at another state of the same pattern, repeats the uninterrupted run
    // bit for bit. Scaling is computed with each factorisation.
    id.icntl[icntl(6)] = 0;
    id.icntl[icntl(12)] = 1;
    id.icntl[icntl(13)] = 1;  // no ScaLAPACK on the root front: exact inertia on every rank count
    id.icntl[icntl(18)] = 3;  // distributed assembled input
    id.icntl[icntl(20)] = 0;  // dense right-hand side on the host
    id.icntl[icntl(21)] = 0;  // solution on the host
  }
  ~Impl() {
    id.job = -2;
    dmumps_c(&id);
  }

  // The lower triangle of the owned rows of `pattern` as 1-based global (row, column) pairs and,
  // with K (a matrix on that pattern), their values.
  static void lower_triangle(const CrsGraph& pattern, const CrsMatrix* K, std::vector<MUMPS_INT>& r,
                             std::vector<MUMPS_INT>& c, std::vector<double>& v) {
    const Map& row_map = *pattern.getRowMap();
    const Map& col_map = *pattern.getColMap();
    r.clear();
    c.clear();
    v.clear();
    r.reserve(pattern.getNodeNumEntries());
    c.reserve(pattern.getNodeNumEntries());
    for (LO lr = 0; lr < LO(row_map.getNodeNumElements()); ++lr) {
      const GO gr = row_map.getGlobalElement(lr);
      typename CrsGraph::local_inds_host_view_type idx;
      pattern.getLocalRowView(lr, idx);
      typename CrsMatrix::values_host_view_type val;
      if (K) K->getLocalRowView(lr, idx, val);
      for (std::size_t k = 0; k < idx.extent(0); ++k) {
        const GO gc = col_map.getGlobalElement(idx(k));
        if (gc > gr) continue;
        r.push_back(MUMPS_INT(gr + 1));
        c.push_back(MUMPS_INT(gc + 1));
        if (K) v.push_back(val(k));
      }
    }
  }

  // The lower triangle of K's owned rows; true if the pattern differs from the one analysed.
  bool gather_entries(const CrsMatrix& K) {
    std::vector<MUMPS_INT> r, c;
    lower_triangle(*K.getCrsGraph(), &K, r, c, values);
    int changed = !analysed || r != rows || c != cols;
    int any = 0;
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, raw_comm(*comm));
    if (any) {
      rows.swap(r);
      cols.swap(c);
    }
    return any != 0;
  }

  // MUMPS reads the gathered entries of an n x n matrix (values: none for an analysis only).
  void point_at_entries(Tpetra::global_size_t n) {
    id.n = MUMPS_INT(n);
    id.nz_loc = MUMPS_INT(rows.size());
    id.nnz_loc = MUMPS_INT8(rows.size());
    id.irn_loc = rows.data();
    id.jcn_loc = cols.data();
    id.a_loc = values.empty() ? nullptr : values.data();
  }

  // The symbolic analysis of the pattern pointed at, timed and counted.
  bool analyse() {
    const auto t0 = std::chrono::steady_clock::now();
    Teuchos::TimeMonitor tm(analysis_timer());
    const bool ok = run(1);
    counts.analysis_seconds += seconds_since(t0);
    ++counts.analyses;
    return ok;
  }

  // Runs one MUMPS phase; on "not enough workspace" (INFOG(1) = -8, -9) raises the memory
  // relaxation ICNTL(14) and runs it again.
  bool run(int job) {
    for (int attempt = 0;; ++attempt) {
      id.job = job;
      dmumps_c(&id);
      const int info = id.infog[0];
      if (info >= 0) return true;
      if ((info == -8 || info == -9) && attempt < kMaxMemoryRetries) {
        id.icntl[icntl(14)] = id.icntl[icntl(14)] * 2 + 20;
        continue;
      }
      error = "MUMPS phase " + std::to_string(job) + " failed: INFOG(1) = " + std::to_string(info) +
              ", INFOG(2) = " + std::to_string(id.infog[1]) + (info == -10 ? " (numerically singular matrix)" : "");
      return false;
    }
  }

  void maps_for(const CrsMatrix& K) {
    if (!owned.is_null() && owned->isSameAs(*K.getRowMap())) return;
    owned = K.getRowMap();
    const Tpetra::global_size_t n = owned->getGlobalNumElements();
    const std::size_t here = comm->getRank() == 0 ? std::size_t(n) : 0;
    root = Teuchos::rcp(new Map(n, here, 0, comm));
    to_root = Teuchos::rcp(new Import(owned, root));
  }
};

SymmetricFactorization::SymmetricFactorization(const RCP<const Comm>& comm) : impl_(std::make_unique<Impl>(comm)) {}

SymmetricFactorization::~SymmetricFactorization() = default;

void SymmetricFactorization::fix_pivot_order(const CrsGraph& pattern) {
  Impl& m = *impl_;
  Impl::lower_triangle(pattern, nullptr, m.rows, m.cols, m.values);
  m.point_at_entries(pattern.getGlobalNumRows());
  const bool ordered = m.analyse();
  m.analysed = m.factored = false;  // the next factor() analyses its own pattern with this order
  m.rows.clear();
  m.cols.clear();
  if (!ordered) return;  // each pattern keeps its own ordering
  if (m.comm->getRank() == 0) {
    m.pivot_order.assign(m.id.sym_perm, m.id.sym_perm + m.id.n);
    m.id.perm_in = m.pivot_order.data();
  }
  m.id.icntl[icntl(7)] = 1;  // given pivot order
}

bool SymmetricFactorization::factor(const CrsMatrix& K, double shift) {
  Impl& m = *impl_;
  m.factored = false;
  m.stamp = {m.stamp.serial + 1, shift, -1};
  m.maps_for(K);
  const bool new_pattern = m.gather_entries(K);
  m.point_at_entries(K.getGlobalNumRows());
  if (new_pattern) {
    m.analysed = m.analyse();
    if (!m.analysed) return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Teuchos::TimeMonitor tm(factorization_timer());
  const bool ok = m.run(2);
  m.counts.factor_seconds += seconds_since(t0);
  ++m.counts.factorizations;
  if (!ok) return false;
  m.factored = true;
  m.stamp.negative_eigenvalues = m.id.infog[11];
  return true;
}

void SymmetricFactorization::solve(const MultiVector& B, MultiVector& X) const {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  Teuchos::TimeMonitor tm(solve_timer());
  MultiVector on_root(m.root, B.getNumVectors());
  on_root.doImport(B, *m.to_root, Tpetra::INSERT);
  {
    auto view = on_root.getLocalViewHost(Tpetra::Access::ReadWrite);
    m.id.rhs = view.data();
    m.id.nrhs = MUMPS_INT(B.getNumVectors());
    const std::size_t leading = view.extent(1) > 1 ? view.stride(1) : view.extent(0);
    m.id.lrhs = MUMPS_INT(std::max<std::size_t>(1, leading));
    m.id.job = 3;
    dmumps_c(&m.id);
  }
  X.doExport(on_root, *m.to_root, Tpetra::INSERT);
  ++m.counts.solves;
  m.counts.solve_seconds += seconds_since(t0);
}

bool SymmetricFactorization::factored() const { return impl_->factored; }
long long SymmetricFactorization::negative_eigenvalues() const { return impl_->stamp.negative_eigenvalues; }
const FactorizationStamp& SymmetricFactorization::stamp() const { return impl_->stamp; }
const std::string& SymmetricFactorization::error() const { return impl_->error; }
FactorizationCounts SymmetricFactorization::counts() const { return impl_->counts; }

}  // namespace gyrify
