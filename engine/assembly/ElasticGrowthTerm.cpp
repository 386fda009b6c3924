#include "engine/assembly/ElasticGrowthTerm.hpp"

#include <algorithm>
#include <limits>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include "engine/material/MaterialLaws.hpp"

namespace gyrify {

namespace {

std::unique_ptr<MaterialLaw> layer_law(const LayerMaterial& m) {
  const auto given = m.parameters.find(m.law);
  return make_material_law(m.law, m.E, m.nu, given == m.parameters.end() ? LawParameters{} : given->second);
}

// The growth law's parameters from the scene's growth block.
LayerGrowthParameters layer_growth_parameters(const GrowthSpec& g) {
  return {g.across_ratio, g.field.amplitude, g.field.period, g.white_fraction};
}

}  // namespace

ElasticGrowthTerm::ElasticGrowthTerm(const DofMap& dofs, const Scene& scene)
    : shape_(dofs.mesh().shape()),
      dofs_(2 * shape_.nodes),
      gray_(layer_law(scene.materials.gray)),
      white_(layer_law(scene.materials.white)),
      growth_(layer_growth_parameters(scene.growth)) {
  const SlabMesh& mesh = dofs.mesh();
  const Map& overlap = *dofs.overlap_map();
  const Map& owned = *dofs.owned_map();
  const int rank = dofs.comm()->getRank();
  cells_.reserve(dofs.local_cells().size());
  for (std::int64_t c : dofs.local_cells()) {
    Cell cell;
    cell.X = mesh.cell_coords(c);
    cell.gray = mesh.cell_region(c) == Region::Gray;
    const auto nodes = mesh.cell_nodes(c);
    cell.counted = dofs.owner(nodes[3]) == rank;
    for (int a = 0; a < shape_.nodes; ++a)
      for (int i = 0; i < 2; ++i) {
        const int k = 2 * a + i;
        if (!dofs.is_free(nodes[a])) {
          cell.overlap[k] = cell.owned[k] = cell.col[k] = -1;
          cell.gid[k] = -1;
          continue;
        }
        const GO g = dofs.dof(nodes[a], i);
        cell.overlap[k] = overlap.getLocalElement(g);
        cell.owned[k] = dofs.owns(nodes[a]) ? owned.getLocalElement(g) : -1;
        cell.gid[k] = g;
      }
    cells_.push_back(cell);
  }
}

void ElasticGrowthTerm::bind(const Map& col_map) {
  for (Cell& c : cells_)
    for (int k = 0; k < dofs_; ++k) c.col[k] = c.gid[k] >= 0 ? col_map.getLocalElement(c.gid[k]) : -1;
}

CellVector ElasticGrowthTerm::gather(const Cell& c, const double* u) const {
  CellVector ue{};
  for (int k = 0; k < dofs_; ++k) ue[k] = c.overlap[k] >= 0 ? u[c.overlap[k]] : 0.0;
  return ue;
}

void ElasticGrowthTerm::evaluate(const Cell& c, const AssemblyState& s, unsigned request,
                                 QuadElementResult& out) const {
  evaluate_quad(shape_, c.X, gather(c, s.u), law(c), growth(c, s), request, out);
}

double ElasticGrowthTerm::energy(const AssemblyState& s) const {
  double W = 0.0;
  QuadElementResult res;
  for (const Cell& c : cells_) {
    if (!c.counted) continue;
    evaluate(c, s, kEnergy, res);
    W += res.energy;  // +inf for an inverted cell
  }
  return W;
}

bool ElasticGrowthTerm::add_residual(const AssemblyState& s, double* r) const {
  bool valid = true;
  QuadElementResult res;
  const double inf = std::numeric_limits<double>::infinity();
  for (const Cell& c : cells_) {
    evaluate(c, s, kResidual, res);
    for (int k = 0; k < dofs_; ++k)
      if (c.owned[k] >= 0) r[c.owned[k]] = res.valid ? r[c.owned[k]] + res.residual[k] : inf;
    valid = valid && res.valid;
  }
  return valid;
}

void ElasticGrowthTerm::add_jacobian(const AssemblyState& s, CrsMatrix& K) const {
  QuadElementResult res;
  std::array<LO, kMaxCellDofs> cols;
  std::array<double, kMaxCellDofs> vals;
  for (const Cell& c : cells_) {
    evaluate(c, s, kTangent, res);
    if (!res.valid) continue;  // the residual is infinite there; Newton never accepts this state
    int n = 0;
    std::array<int, kMaxCellDofs> which;
    for (int k = 0; k < dofs_; ++k)
      if (c.col[k] >= 0) {
        cols[n] = c.col[k];
        which[n++] = k;
      }
    for (int k = 0; k < dofs_; ++k) {
      if (c.owned[k] < 0) continue;
      for (int m = 0; m < n; ++m) vals[m] = res.tangent[cell_entry(k, which[m])];
      K.sumIntoLocalValues(c.owned[k], Teuchos::ArrayView<const LO>(cols.data(), n),
                           Teuchos::ArrayView<const double>(vals.data(), n));
    }
  }
}

double ElasticGrowthTerm::min_det_F(const AssemblyState& s) const {
  double m = std::numeric_limits<double>::infinity();
  QuadElementResult res;
  for (const Cell& c : cells_) {
    evaluate(c, s, kEnergy, res);
    m = std::min(m, res.min_J);
  }
  return m;
}

std::vector<CellStress> ElasticGrowthTerm::cell_stresses(const AssemblyState& s) const {
  std::vector<CellStress> out;
  for (const Cell& c : cells_)
    if (c.counted) out.push_back(cell_stress(shape_, c.X, gather(c, s.u), law(c), growth(c, s)));
  return out;
}

}  // namespace gyrify
