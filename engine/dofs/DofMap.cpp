#include "engine/dofs/DofMap.hpp"

#include <metis.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>

namespace gyrify {

namespace {

// Node graph of the free nodes in CSR form: two free nodes are adjacent when they are neighbours
// on the node lattice (those that share a cell of order 1; for METIS the nearest of a cell's).
void free_node_graph(const SlabMesh& mesh, std::vector<idx_t>& xadj, std::vector<idx_t>& adjncy) {
  const int nx = mesh.node_columns(), ny = mesh.top_row();
  const std::int64_t n_free = mesh.num_nodes() - nx;
  xadj.assign(std::size_t(n_free) + 1, 0);
  adjncy.clear();
  for (std::int64_t f = 0; f < n_free; ++f) {
    const int i = int(f % nx), j = int(f / nx) + 1;
    for (int dj = -1; dj <= 1; ++dj) {
      const int jj = j + dj;
      if (jj < 1 || jj > ny) continue;
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        if (nx < 3 && di != 0) continue;  // avoid duplicate neighbours on tiny periodic meshes
        adjncy.push_back(idx_t(mesh.node_id(i + di, jj) - nx));
      }
    }
    xadj[std::size_t(f) + 1] = idx_t(adjncy.size());
  }
}

}  // namespace

std::vector<int> partition_nodes(const SlabMesh& mesh, const Comm& comm) {
  const int nparts = comm.getSize();
  const int nx = mesh.node_columns();
  std::vector<int> owner(std::size_t(mesh.num_nodes()), 0);
  if (nparts == 1) return owner;
  const std::int64_t n_free = mesh.num_nodes() - nx;
  std::vector<idx_t> part(std::size_t(n_free), 0);
  if (comm.getRank() == 0) {
    std::vector<idx_t> xadj, adjncy;
    free_node_graph(mesh, xadj, adjncy);
    idx_t nvtxs = idx_t(n_free), ncon = 1, np = nparts, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    const int rc = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np,
                                       nullptr, nullptr, options, &objval, part.data());
    if (rc != METIS_OK) throw std::runtime_error("METIS_PartGraphKway failed: " + std::to_string(rc));
  }
  static_assert(sizeof(idx_t) == sizeof(int), "METIS idx_t is 32-bit on Debian");
  Teuchos::broadcast<int, int>(comm, 0, int(n_free), reinterpret_cast<int*>(part.data()));
  for (std::int64_t f = 0; f < n_free; ++f) owner[std::size_t(f + nx)] = int(part[std::size_t(f)]);
  for (int i = 0; i < nx; ++i) owner[std::size_t(i)] = owner[std::size_t(i + nx)];
  return owner;
}

DofMap::DofMap(const SlabMesh& mesh, const RCP<const Comm>& comm)
    : mesh_(mesh), comm_(comm), node_owner_(partition_nodes(mesh, *comm)) {
  const int rank = comm->getRank();
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();

  std::vector<GO> owned_nodes, owned_dofs;
  for (std::int64_t n = mesh.node_columns(); n < mesh.num_nodes(); ++n)
    if (node_owner_[std::size_t(n)] == rank) {
      owned_nodes.push_back(GO(n - mesh.node_columns()));
      owned_dofs.push_back(dof(n, 0));
      owned_dofs.push_back(dof(n, 1));
    }

  std::set<GO> ghost_dofs;
  for (std::int64_t c = 0; c < mesh.num_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    bool touches = false;
    for (auto n : nodes) touches = touches || owns(n);
    if (!touches) continue;
    local_cells_.push_back(c);
    if (owns(nodes[3])) counted_cells_.push_back(c);
    for (auto n : nodes)
      if (is_free(n) && !owns(n)) {
        ghost_dofs.insert(dof(n, 0));
        ghost_dofs.insert(dof(n, 1));
      }
  }
  std::vector<GO> overlap_dofs = owned_dofs;
  overlap_dofs.insert(overlap_dofs.end(), ghost_dofs.begin(), ghost_dofs.end());

  owned_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GO>(owned_dofs), 0, comm));
  overlap_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GO>(overlap_dofs), 0, comm));
  owned_nodes_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GO>(owned_nodes), 0, comm));
  importer_ = Teuchos::rcp(new Import(owned_, overlap_));
}

}  // namespace gyrify
