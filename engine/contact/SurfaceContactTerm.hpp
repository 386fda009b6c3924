// Self-contact of the top surface (docs/physics.md, Self-contact): a barrier between every top-surface node
// and every top-surface segment not next to it along the surface (SurfaceBarrier.hpp), in the deformed
// configuration, across the periodic seam and across MPI ranks.
//   W_contact = kappa * sum_(p, segment) b(s(p, segment)),   kappa = stiffness * E_GM / s_hat,
//   s_hat = (distance * cell width)^2, of either element order: with biquadratic cells a barrier
//   of a quarter of the cell width (half the node spacing) let the walls of paper/growth_history's
//   deep sulcus cross from theta = 2.115 on (docs/stability.md).
// The surface is small (nx + 1 nodes), so every rank imports the displacement of all of it and
// evaluates all pairs; each rank adds only its owned rows, rank 0 counts the energy.
// Pairs are found by sorting node images by x and sweeping each segment's box (O(n log n)).
// Couplings: the pairs within a wider radius of the state a solve starts from (each Newton
// solve, each pseudo-transient chunk, each descent step) are added to the Jacobian's graph
// (Assembler::update_couplings), so the tangent is consistent while they last.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/contact/SurfaceBarrier.hpp"
#include "engine/dofs/DofMap.hpp"
#include "engine/io/ResultSchema.hpp"

namespace gyrify {

class SurfaceContactTerm : public AssemblyTerm {
 public:
  SurfaceContactTerm(const DofMap& dofs, const Scene& scene);

  std::string name() const override { return schema::term::contact; }
  double energy(const AssemblyState& s) const override;
  bool add_residual(const AssemblyState& s, double* r) const override;
  void add_jacobian(const AssemblyState& s, CrsMatrix& K) const override;
  void add_couplings(const AssemblyState& s, std::vector<std::pair<std::int64_t, std::int64_t>>& out) const override;

  // Active pairs (s < s_hat) at the last evaluated state, and the Jacobian entries that fell
  // outside the graph at the last Jacobian (0 when the graph covered every active pair).
  int active_pairs() const { return active_; }
  int dropped_entries() const { return dropped_; }

 private:
  struct Pair {
    int node;     // surface index of p
    int shift;    // periodic image of p: x + shift * L
    int segment;  // surface index k of segment (k, k+1)
  };
  // Deformed positions of the surface nodes (2 per node), from the overlap state.
  std::vector<double> positions(const AssemblyState& s) const;
  Coords6 coords(const std::vector<double>& x, const Pair& p) const;
  // The pairs within `radius` of each other at x, but for neighbours along the surface.
  std::vector<Pair> pairs_within(const std::vector<double>& x, double radius) const;
  // Distance along the reference (flat, periodic) top surface from the node to the nearer end of
  // segment (segment, segment + 1).
  double apart_along_surface(int node, int segment) const;
  // False if a pair has s <= 0 or a node behind a segment it is close to (inside the body), or
  // if any two segments of the surface cross: a node that moves past a wall by more than d_hat
  // in one iterate is in no pair, and only the crossing tells (docs/stability.md).
  bool admissible(const std::vector<double>& x, const std::vector<Pair>& pairs) const;
  std::array<int, 3> nodes_of(const Pair& p) const;

  const DofMap& dofs_;
  int n_ = 0;  // surface nodes (= nx)
  double width_ = 0.0;
  double d_hat_ = 0.0;
  Barrier barrier_;
  std::vector<double> X_;                  // reference positions of the surface nodes
  std::vector<std::int64_t> mesh_node_;    // surface index -> mesh node id
  std::vector<std::array<int, 2>> owned_;  // owned-map LIDs; -1 if not owned
  RCP<const Map> surface_map_;             // every surface DOF on every rank
  RCP<const Import> surface_import_;
  mutable RCP<Vector> surface_u_;
  mutable int active_ = 0;
  mutable int dropped_ = 0;
};

}  // namespace gyrify
