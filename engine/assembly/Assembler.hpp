// The discrete problem of one scene: W(u; theta) = sum of the enabled terms, R(u) = dW/du,
// K = dR/du, on the owned DOF map of a DofMap. The growing elastic body is always present; the
// other terms are made by engine/effects/SceneTerms.hpp from the effects the scene enables.
// Holds no growth: every evaluation is given it (the model evaluator's parameter).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/assembly/QuadElement.hpp"
#include "engine/dofs/DofMap.hpp"

namespace gyrify {

class ElasticGrowthTerm;

class Assembler {
 public:
  Assembler(const DofMap& dofs, const Scene& scene, AssemblyTerms effect_terms);
  ~Assembler();

  const DofMap& dofs() const { return dofs_; }

  // All collective over the DofMap's communicator.
  double energy(const Vector& u, const Growth& g) const;
  bool residual(const Vector& u, const Growth& g, Vector& r) const;  // false if a cell is inverted (r = +inf there)
  void jacobian(const Vector& u, const Growth& g, CrsMatrix& K) const;
  double min_det_F(const Vector& u, const Growth& g) const;
  // The stress state at the centre of each cell this rank counts (DofMap::counted_cells, in
  // that order): each cell once over all ranks.
  std::vector<CellStress> cell_stresses(const Vector& u, const Growth& g) const;

  // Rebuilds the Jacobian's graph if the terms' couplings beyond the cells (contact pairs near
  // each other at state u) changed; returns true if it did. Matrices made before stay valid
  // for their old graph. Collective.
  bool update_couplings(const Vector& u);
  RCP<CrsMatrix> create_matrix() const;  // on the current graph
  // The Jacobian's graph in the reference configuration (u = 0): the cells' couplings and the
  // terms' couplings there (the contact pairs of the flat surface). Fixed for the run.
  const RCP<const CrsGraph>& reference_graph() const { return reference_graph_; }
  RCP<Vector> create_vector() const;  // on the owned DOF map, zero
  // Lumped reference area of each DOF's node (the mass-like metric of pseudo-transient steps).
  RCP<Vector> lumped_area() const;
  // Reference coordinates of the owned nodes (2 columns) and the rigid-body modes of plane
  // elasticity (translations x, y and the rotation (-y, x)) on the owned DOFs, for MueLu.
  RCP<MultiVector> node_coordinates() const;
  RCP<MultiVector> rigid_body_modes() const;

  std::vector<std::string> term_names() const;
  // Wall time this rank spent in each enabled term (energy, residual, Jacobian and, for
  // contact, the pair search of update_couplings), by term name, since construction.
  std::map<std::string, double> term_seconds() const;
  // The term of that name, or nullptr when the scene does not enable it.
  const AssemblyTerm* term(const std::string& name) const;

 private:
  AssemblyState state(const Vector& u, const Growth& g) const;

  const DofMap& dofs_;
  RCP<const CrsGraph> graph_, reference_graph_;
  std::vector<std::pair<std::int64_t, std::int64_t>> couplings_;  // extra couplings in graph_
  std::unique_ptr<ElasticGrowthTerm> elastic_;
  AssemblyTerms extra_terms_;
  RCP<Vector> u_overlap_;                     // scratch: u imported to the overlap map
  mutable std::vector<double> term_seconds_;  // [0] elastic, then extra_terms_
};

}  // namespace gyrify
