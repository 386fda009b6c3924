#include "engine/assembly/Assembler.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/ElasticGrowthTerm.hpp"
#include "engine/assembly/QuadElement.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify {

namespace {

// Graph of the stiffness: owned DOF rows, columns = every free DOF of every cell sharing the node,
// plus the node couplings given by non-local terms (contact pairs).
RCP<const CrsGraph> make_graph(const DofMap& dofs, const std::vector<std::pair<std::int64_t, std::int64_t>>& extra) {
  const SlabMesh& mesh = dofs.mesh();
  const Map& owned = *dofs.owned_map();
  // Each row's columns gathered node by node (both DOFs of a node are adjacent), then sorted
  // and made unique: a few entries per row, far cheaper than a tree per row at 2^20 cells.
  std::vector<std::vector<GO>> cols(owned.getNodeNumElements());
  const auto couple = [&](std::int64_t a, std::int64_t b) {
    for (int i = 0; i < 2; ++i) {
      auto& row = cols[std::size_t(owned.getLocalElement(dofs.dof(a, i)))];
      row.push_back(dofs.dof(b, 0));
      row.push_back(dofs.dof(b, 1));
    }
  };
  for (std::int64_t c : dofs.local_cells()) {
    const auto nodes = mesh.cell_nodes(c);
    for (auto a : nodes)
      if (dofs.owns(a))
        for (auto b : nodes)
          if (dofs.is_free(b)) couple(a, b);
  }
  for (const auto& [a, b] : extra)
    if (dofs.owns(a) && dofs.is_free(b)) couple(a, b);
  Teuchos::Array<std::size_t> per_row(cols.size());
  for (std::size_t r = 0; r < cols.size(); ++r) {
    std::sort(cols[r].begin(), cols[r].end());
    cols[r].erase(std::unique(cols[r].begin(), cols[r].end()), cols[r].end());
    per_row[r] = cols[r].size();
  }
  auto graph = Teuchos::rcp(new CrsGraph(dofs.owned_map(), per_row()));
  for (std::size_t r = 0; r < cols.size(); ++r) {
    graph->insertGlobalIndices(owned.getGlobalElement(LO(r)), Teuchos::ArrayView<const GO>(cols[r]));
    std::vector<GO>().swap(cols[r]);
  }
  graph->fillComplete();
  return graph;
}

// Adds the wall time of its scope to `seconds`.
class ScopeClock {
 public:
  explicit ScopeClock(double& seconds) : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopeClock() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopeClock(const ScopeClock&) = delete;
  ScopeClock& operator=(const ScopeClock&) = delete;

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Assembler::Assembler(const DofMap& dofs, const Scene& scene, AssemblyTerms effect_terms)
    : dofs_(dofs), graph_(make_graph(dofs, {})), extra_terms_(std::move(effect_terms)) {
  elastic_ = std::make_unique<ElasticGrowthTerm>(dofs, scene);
  elastic_->bind(*graph_->getColMap());
  term_seconds_.assign(1 + extra_terms_.size(), 0.0);
  u_overlap_ = Teuchos::rcp(new Vector(dofs.overlap_map()));
  update_couplings(*create_vector());
  reference_graph_ = graph_;
}

Assembler::~Assembler() = default;

AssemblyState Assembler::state(const Vector& u, const Growth& g) const {
  u_overlap_->doImport(u, *dofs_.importer(), Tpetra::INSERT);
  AssemblyState s;
  s.u = u_overlap_->getData(0).getRawPtr();
  s.owned_u = &u;
  s.theta = g.theta;
  s.step = g.step;
  return s;
}

double Assembler::energy(const Vector& u, const Growth& g) const {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::energy));
  Teuchos::TimeMonitor tm(*timer);
  const AssemblyState s = state(u, g);
  double W = 0.0;
  {
    ScopeClock clock(term_seconds_[0]);
    W = elastic_->energy(s);
  }
  for (std::size_t k = 0; k < extra_terms_.size(); ++k) {
    ScopeClock clock(term_seconds_[k + 1]);
    W += extra_terms_[k]->energy(s);
  }
  double total = 0.0;
  Teuchos::reduceAll(*dofs_.comm(), Teuchos::REDUCE_SUM, W, Teuchos::outArg(total));
  return total;
}

bool Assembler::residual(const Vector& u, const Growth& g, Vector& r) const {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::assemble_residual));
  Teuchos::TimeMonitor tm(*timer);
  const AssemblyState s = state(u, g);
  r.putScalar(0.0);
  auto data = r.getDataNonConst(0);
  bool valid = true;
  {
    ScopeClock clock(term_seconds_[0]);
    valid = elastic_->add_residual(s, data.getRawPtr());
  }
  for (std::size_t k = 0; k < extra_terms_.size(); ++k) {
    ScopeClock clock(term_seconds_[k + 1]);
    valid = extra_terms_[k]->add_residual(s, data.getRawPtr()) && valid;
  }
  int local = valid ? 1 : 0, global = 0;
  Teuchos::reduceAll(*dofs_.comm(), Teuchos::REDUCE_MIN, local, Teuchos::outArg(global));
  return global == 1;
}

void Assembler::jacobian(const Vector& u, const Growth& g, CrsMatrix& K) const {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::assemble_jacobian));
  Teuchos::TimeMonitor tm(*timer);
  if (K.getCrsGraph() != graph_)
    throw std::logic_error("Assembler::jacobian: matrix made on an earlier graph (update_couplings)");
  const AssemblyState s = state(u, g);
  K.resumeFill();
  K.setAllToScalar(0.0);
  {
    ScopeClock clock(term_seconds_[0]);
    elastic_->add_jacobian(s, K);
  }
  for (std::size_t k = 0; k < extra_terms_.size(); ++k) {
    ScopeClock clock(term_seconds_[k + 1]);
    extra_terms_[k]->add_jacobian(s, K);
  }
  K.fillComplete();
}

double Assembler::min_det_F(const Vector& u, const Growth& g) const {
  const double local = elastic_->min_det_F(state(u, g));
  double global = 0.0;
  Teuchos::reduceAll(*dofs_.comm(), Teuchos::REDUCE_MIN, local, Teuchos::outArg(global));
  return global;
}

std::vector<CellStress> Assembler::cell_stresses(const Vector& u, const Growth& g) const {
  return elastic_->cell_stresses(state(u, g));
}

bool Assembler::update_couplings(const Vector& u) {
  const AssemblyState s = state(u, Growth{});  // couplings are a matter of positions alone
  std::vector<std::pair<std::int64_t, std::int64_t>> extra;
  for (std::size_t k = 0; k < extra_terms_.size(); ++k) {
    ScopeClock clock(term_seconds_[k + 1]);
    extra_terms_[k]->add_couplings(s, extra);
  }
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  // The graph is rebuilt whenever the couplings change, also when pairs drop out: a superset
  // would be harmless for the solution but would make the matrix (its column order, hence the
  // round-off of every product) depend on the history of the run, so that a run resumed from a
  // checkpoint would not repeat the uninterrupted one bit for bit.
  const bool same = couplings_ == extra;
  int local = same ? 0 : 1, any = 0;
  Teuchos::reduceAll(*dofs_.comm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(any));
  if (!any) return false;
  couplings_ = std::move(extra);
  graph_ = make_graph(dofs_, couplings_);
  elastic_->bind(*graph_->getColMap());
  return true;
}

const AssemblyTerm* Assembler::term(const std::string& name) const {
  for (const auto& t : extra_terms_)
    if (t->name() == name) return t.get();
  return elastic_->name() == name ? elastic_.get() : nullptr;
}

RCP<CrsMatrix> Assembler::create_matrix() const {
  auto K = Teuchos::rcp(new CrsMatrix(graph_));
  K->fillComplete();
  return K;
}

RCP<Vector> Assembler::create_vector() const { return Teuchos::rcp(new Vector(dofs_.owned_map())); }

RCP<Vector> Assembler::lumped_area() const {
  const SlabMesh& mesh = dofs_.mesh();
  auto m = create_vector();
  const Map& owned = *dofs_.owned_map();
  const ElementShape& shape = mesh.shape();
  for (std::int64_t c : dofs_.local_cells()) {
    const double area = quad_area(shape, mesh.cell_coords(c));
    const auto nodes = mesh.cell_nodes(c);
    for (int a = 0; a < nodes.count; ++a)
      if (dofs_.owns(nodes[a]))
        for (int i = 0; i < 2; ++i)
          m->sumIntoLocalValue(owned.getLocalElement(dofs_.dof(nodes[a], i)), shape.lumped[a] * area);
  }
  return m;
}

RCP<MultiVector> Assembler::node_coordinates() const {
  const SlabMesh& mesh = dofs_.mesh();
  const Map& nodes = *dofs_.owned_node_map();
  auto X = Teuchos::rcp(new MultiVector(dofs_.owned_node_map(), 2));
  for (LO k = 0; k < LO(nodes.getNodeNumElements()); ++k) {
    const auto p = mesh.node_position(nodes.getGlobalElement(k) + mesh.node_columns());
    X->replaceLocalValue(k, 0, p[0]);
    X->replaceLocalValue(k, 1, p[1]);
  }
  return X;
}

RCP<MultiVector> Assembler::rigid_body_modes() const {
  const SlabMesh& mesh = dofs_.mesh();
  const Map& owned = *dofs_.owned_map();
  auto Z = Teuchos::rcp(new MultiVector(dofs_.owned_map(), 3));
  // Centre the rotation mode on the slab so it is not dominated by a translation.
  const double xc = 0.5 * mesh.width(), yc = 0.5 * mesh.height();
  for (LO k = 0; k < LO(owned.getNodeNumElements()); ++k) {
    const GO g = owned.getGlobalElement(k);
    const int comp = int(g % 2);
    const auto p = mesh.node_position(g / 2 + mesh.node_columns());
    Z->replaceLocalValue(k, comp, 1.0);
    Z->replaceLocalValue(k, 2, comp == 0 ? -(p[1] - yc) : (p[0] - xc));
  }
  return Z;
}

std::map<std::string, double> Assembler::term_seconds() const {
  std::map<std::string, double> t{{elastic_->name(), term_seconds_[0]}};
  for (std::size_t k = 0; k < extra_terms_.size(); ++k) t[extra_terms_[k]->name()] = term_seconds_[k + 1];
  return t;
}

std::vector<std::string> Assembler::term_names() const {
  std::vector<std::string> names{elastic_->name()};
  for (const auto& t : extra_terms_) names.push_back(t->name());
  return names;
}

}  // namespace gyrify
