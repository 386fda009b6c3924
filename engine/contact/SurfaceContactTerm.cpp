#include "engine/contact/SurfaceContactTerm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/observables/SelfIntersection.hpp"
#include "engine/scene/Scales.hpp"

namespace gyrify {

namespace {
// Candidate radius for the graph at the start of a step, in units of d_hat: pairs this close may
// become active within the step. Not a multiple of the cell width h = 2 d_hat: at 4 d_hat = 2 h
// the second-next segment of a flat surface sat exactly on the radius and flickered in and out of
// the graph from step to step, and each change cost the direct route a new symbolic analysis.
constexpr double kCouplingRadius = 4.5;
// A node and a segment closer than this along the reference surface, in units of d_hat, are
// neighbours on one wall, never the two walls of a sulcus: they form no pair. It excludes the
// segments incident to the node and, on biquadratic cells (nodes d_hat apart where the columns are
// narrowest), the next ones, which a flat surface put exactly at d_hat, so that any compression of
// the surface switched the barrier on between them and stiffened it (theta_c 0.014 to 0.03 late
// at T0 = 0.5 on the study's slab: docs/phase_map.md). On bilinear cells (nodes 2 d_hat apart) it excludes only the
// incident segments, as before.
constexpr double kNeighbourExclusion = 1.5;
}  // namespace

SurfaceContactTerm::SurfaceContactTerm(const DofMap& dofs, const Scene& scene) : dofs_(dofs) {
  const SlabMesh& mesh = dofs.mesh();
  const ContactSpec& c = scene.effects.contact;
  n_ = mesh.node_columns();
  width_ = mesh.width();
  d_hat_ = c.distance * mesh.min_column_width();
  barrier_.s_hat = d_hat_ * d_hat_;
  barrier_.kappa = c.stiffness * Scales::of(scene).stress / barrier_.s_hat;
  const Map& owned = *dofs.owned_map();
  std::vector<GO> gids;
  for (int k = 0; k < n_; ++k) {
    const std::int64_t node = mesh.node_id(k, mesh.top_row());
    mesh_node_.push_back(node);
    const auto p = mesh.node_position(node);
    X_.insert(X_.end(), {p[0], p[1]});
    std::array<int, 2> own{};
    for (int i = 0; i < 2; ++i) {
      gids.push_back(dofs.dof(node, i));
      own[i] = dofs.owns(node) ? owned.getLocalElement(dofs.dof(node, i)) : -1;
    }
    owned_.push_back(own);
  }
  surface_map_ = Teuchos::rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                      Teuchos::ArrayView<const GO>(gids), 0, dofs.comm()));
  surface_import_ = Teuchos::rcp(new Import(dofs.owned_map(), surface_map_));
  surface_u_ = Teuchos::rcp(new Vector(surface_map_));
}

std::vector<double> SurfaceContactTerm::positions(const AssemblyState& s) const {
  surface_u_->doImport(*s.owned_u, *surface_import_, Tpetra::INSERT);
  const auto u = surface_u_->getData(0);
  std::vector<double> x(X_);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += u[i];
  return x;
}

std::array<int, 3> SurfaceContactTerm::nodes_of(const Pair& p) const {
  return {p.node, p.segment, (p.segment + 1) % n_};
}

Coords6 SurfaceContactTerm::coords(const std::vector<double>& x, const Pair& p) const {
  const int a = p.segment, b = (p.segment + 1) % n_;
  const double b_shift = (b == 0) ? width_ : 0.0;  // the segment across the seam ends at x_0 + L
  return {
      x[2 * p.node] + p.shift * width_, x[2 * p.node + 1], x[2 * a], x[2 * a + 1], x[2 * b] + b_shift, x[2 * b + 1]};
}

double SurfaceContactTerm::apart_along_surface(int node, int segment) const {
  const auto along = [&](int a, int b) {
    const double d = std::abs(X_[2 * std::size_t(a)] - X_[2 * std::size_t(b)]);
    return std::min(d, width_ - d);
  };
  return std::min(along(node, segment), along(node, (segment + 1) % n_));
}

std::vector<SurfaceContactTerm::Pair> SurfaceContactTerm::pairs_within(const std::vector<double>& x,
                                                                       double radius) const {
  // Node images sorted by x: each node at shifts -1, 0, +1 periods.
  struct Image {
    double x, y;
    int node, shift;
  };
  std::vector<Image> images;
  images.reserve(3 * std::size_t(n_));
  for (int k = 0; k < n_; ++k)
    for (int m = -1; m <= 1; ++m) images.push_back({x[2 * k] + m * width_, x[2 * k + 1], k, m});
  std::sort(images.begin(), images.end(), [](const Image& a, const Image& b) { return a.x < b.x; });
  std::vector<Pair> pairs;
  const double r2 = radius * radius;
  for (int k = 0; k < n_; ++k) {
    const Coords6 seg = coords(x, {0, 0, k});
    const double x0 = std::min(seg[2], seg[4]) - radius, x1 = std::max(seg[2], seg[4]) + radius;
    const double y0 = std::min(seg[3], seg[5]) - radius, y1 = std::max(seg[3], seg[5]) + radius;
    auto it = std::lower_bound(images.begin(), images.end(), x0, [](const Image& im, double v) { return im.x < v; });
    for (; it != images.end() && it->x <= x1; ++it) {
      if (it->y < y0 || it->y > y1) continue;
      if (apart_along_surface(it->node, k) < kNeighbourExclusion * d_hat_) continue;
      const Pair p{it->node, it->shift, k};
      if (point_segment_squared_distance(coords(x, p), false).s < r2) pairs.push_back(p);
    }
  }
  return pairs;
}

bool SurfaceContactTerm::admissible(const std::vector<double>& x, const std::vector<Pair>& pairs) const {
  for (const Pair& p : pairs) {
    // A node close to a segment must be on its outer side; near an end point the side is that
    // of the neighbouring segment, which has its own pair.
    const Coords6 q = coords(x, p);
    const SquaredDistance d = point_segment_squared_distance(q, false);
    if (d.s <= 0.0 || (d.interior && side_of_segment(q) <= 0.0)) return false;
  }
  return count_self_intersections(x, width_) == 0;
}

double SurfaceContactTerm::energy(const AssemblyState& s) const {
  const std::vector<double> x = positions(s);
  const auto pairs = pairs_within(x, d_hat_);
  active_ = int(pairs.size());
  if (!admissible(x, pairs)) return std::numeric_limits<double>::infinity();
  if (dofs_.comm()->getRank() != 0) return 0.0;  // replicated pairs: counted once
  double W = 0.0;
  for (const Pair& p : pairs)
    W += barrier_.kappa * barrier_.value(point_segment_squared_distance(coords(x, p), false).s);
  return W;
}

bool SurfaceContactTerm::add_residual(const AssemblyState& s, double* r) const {
  const std::vector<double> x = positions(s);
  const auto pairs = pairs_within(x, d_hat_);
  active_ = int(pairs.size());
  if (!admissible(x, pairs)) {  // every owned surface row infinite: the line search steps back
    for (const auto& own : owned_)
      for (int lid : own)
        if (lid >= 0) r[lid] = std::numeric_limits<double>::infinity();
    return false;
  }
  for (const Pair& p : pairs) {
    const SquaredDistance d = point_segment_squared_distance(coords(x, p), false);
    const double f = barrier_.kappa * barrier_.first(d.s);
    const auto nodes = nodes_of(p);
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) {
        const int lid = owned_[std::size_t(nodes[a])][i];
        if (lid >= 0) r[lid] += f * d.grad[2 * a + i];
      }
  }
  return true;
}

void SurfaceContactTerm::add_jacobian(const AssemblyState& s, CrsMatrix& K) const {
  const std::vector<double> x = positions(s);
  const auto pairs = pairs_within(x, d_hat_);
  const Map& cols = *K.getColMap();
  dropped_ = 0;
  for (const Pair& p : pairs) {
    const SquaredDistance d = point_segment_squared_distance(coords(x, p), true);
    const double b1 = barrier_.kappa * barrier_.first(d.s), b2 = barrier_.kappa * barrier_.second(d.s);
    const auto nodes = nodes_of(p);
    std::array<LO, 6> col;
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 2; ++k)
        col[2 * b + k] = cols.getLocalElement(dofs_.dof(mesh_node_[std::size_t(nodes[b])], k));
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) {
        const int row = owned_[std::size_t(nodes[a])][i];
        if (row < 0) continue;
        const int ri = 2 * a + i;
        for (int c = 0; c < 6; ++c) {
          const double v = b2 * d.grad[ri] * d.grad[c] + b1 * d.hess[ri * 6 + c];
          if (col[c] == Teuchos::OrdinalTraits<LO>::invalid() ||
              K.sumIntoLocalValues(row, Teuchos::ArrayView<const LO>(&col[c], 1),
                                   Teuchos::ArrayView<const double>(&v, 1)) != 1)
            ++dropped_;
        }
      }
  }
}

void SurfaceContactTerm::add_couplings(const AssemblyState& s,
                                       std::vector<std::pair<std::int64_t, std::int64_t>>& out) const {
  const std::vector<double> x = positions(s);
  for (const Pair& p : pairs_within(x, kCouplingRadius * d_hat_)) {
    const auto nodes = nodes_of(p);
    for (int a : nodes)
      for (int b : nodes)
        if (a != b) out.emplace_back(mesh_node_[std::size_t(a)], mesh_node_[std::size_t(b)]);
  }
}

}  // namespace gyrify
