// Degrees of freedom of the slab and their distribution over MPI ranks.
//
// Unknowns are the displacements of the free nodes: every node above the clamped bottom row
// (u = 0 on X_y = 0 is imposed by leaving those nodes out, not by constraint rows). Periodicity
// is built into the mesh numbering (the last node column's neighbour is column 0), so no constraint is added either.
//   free id f = node - (node columns),   DOF global id = 2 f + component   (both DOFs of a node on one rank)
// Nodes are partitioned with METIS (k-way on the node graph of the cells); each rank owns a set of
// free nodes, works on the cells that touch them ("local cells") and sees the displacement of all
// their nodes through the overlap map.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/dofs/TpetraTypes.hpp"
#include "engine/mesh/SlabMesh.hpp"

namespace gyrify {

class DofMap {
 public:
  DofMap(const SlabMesh& mesh, const RCP<const Comm>& comm);

  const SlabMesh& mesh() const { return mesh_; }
  const RCP<const Comm>& comm() const { return comm_; }

  bool is_free(std::int64_t node) const { return node >= mesh_.node_columns(); }
  GO dof(std::int64_t node, int component) const { return 2 * GO(node - mesh_.node_columns()) + component; }
  GO num_global_dofs() const { return 2 * GO(mesh_.num_nodes() - mesh_.node_columns()); }
  int owner(std::int64_t node) const { return node_owner_[std::size_t(node)]; }
  bool owns(std::int64_t node) const { return is_free(node) && owner(node) == comm_->getRank(); }

  RCP<const Map> owned_map() const { return owned_; }             // owned DOFs
  RCP<const Map> overlap_map() const { return overlap_; }         // owned DOFs, then ghosts
  RCP<const Map> owned_node_map() const { return owned_nodes_; }  // owned free nodes (ids f)
  RCP<const Import> importer() const { return importer_; }        // owned -> overlap

  // Cells touching at least one owned node, and the subset whose energy this rank counts
  // (those whose top-left corner node, always free, it owns): every cell counted once over all ranks.
  const std::vector<std::int64_t>& local_cells() const { return local_cells_; }
  const std::vector<std::int64_t>& counted_cells() const { return counted_cells_; }

 private:
  const SlabMesh& mesh_;
  RCP<const Comm> comm_;
  std::vector<int> node_owner_;
  RCP<const Map> owned_, overlap_, owned_nodes_;
  RCP<const Import> importer_;
  std::vector<std::int64_t> local_cells_, counted_cells_;
};

// Rank of each mesh node (bottom row: the rank of the node above it), from METIS k-way
// partitioning of the free-node graph; identical on every rank.
std::vector<int> partition_nodes(const SlabMesh& mesh, const Comm& comm);

}  // namespace gyrify
