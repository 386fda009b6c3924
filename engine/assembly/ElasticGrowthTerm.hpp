// The growing body: sum over cells of the Q1 element energy (QuadElement.hpp), each layer with
// its material law (materials.<layer>.law, engine/material/MaterialLaws.hpp) and the scene's
// growth law (engine/material/LayerGrowth.hpp; the study's: F_g = diag(theta, 1) in the gray
// matter, I in the white).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/assembly/QuadElement.hpp"
#include "engine/dofs/DofMap.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/material/LayerGrowth.hpp"

namespace gyrify {

class ElasticGrowthTerm : public AssemblyTerm {
 public:
  ElasticGrowthTerm(const DofMap& dofs, const Scene& scene);
  // Binds the Jacobian's column map (local column indices); again whenever the graph changes.
  void bind(const Map& col_map);

  std::string name() const override { return schema::term::elastic_growth; }
  double energy(const AssemblyState& s) const override;
  bool add_residual(const AssemblyState& s, double* r) const override;
  void add_jacobian(const AssemblyState& s, CrsMatrix& K) const override;

  // Smallest det F over the Gauss points of the local cells.
  double min_det_F(const AssemblyState& s) const;
  // The stress state of each cell this rank counts, in the order of DofMap::counted_cells.
  std::vector<CellStress> cell_stresses(const AssemblyState& s) const;

 private:
  struct Cell {
    CellCoords X;
    std::array<int, kMaxCellDofs> overlap;  // overlap-map LID of each cell DOF, -1 for clamped nodes
    std::array<int, kMaxCellDofs> owned;    // owned-map LID, -1 if another rank owns it or it is clamped
    std::array<GO, kMaxCellDofs> gid;       // global DOF id, -1 for clamped nodes
    std::array<int, kMaxCellDofs> col;      // Jacobian column LID, -1 for clamped nodes
    bool gray = false;
    bool counted = false;  // this rank counts its energy
  };
  CellVector gather(const Cell& c, const double* u) const;
  CellGrowth growth(const Cell& c, const AssemblyState& s) const {
    return {growth_, c.gray ? Layer::gray : Layer::white, s.theta};
  }
  const MaterialLaw& law(const Cell& c) const { return c.gray ? *gray_ : *white_; }
  void evaluate(const Cell& c, const AssemblyState& s, unsigned request, QuadElementResult& out) const;

  const ElementShape& shape_;
  int dofs_ = 8;  // per cell: 2 x the shape's nodes
  std::vector<Cell> cells_;
  std::unique_ptr<MaterialLaw> gray_, white_;
  LayerGrowth growth_;
};

}  // namespace gyrify
