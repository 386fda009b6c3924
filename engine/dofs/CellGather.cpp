#include "engine/dofs/CellGather.hpp"

#include <stdexcept>

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

namespace gyrify {

CellGather::CellGather(const DofMap& dofs) : dofs_(dofs) {
  const std::vector<GO> ids(dofs.counted_cells().begin(), dofs.counted_cells().end());
  const auto n = Tpetra::global_size_t(dofs.mesh().num_cells());
  counted_map_ = Teuchos::rcp(new Map(n, Teuchos::ArrayView<const GO>(ids), 0, dofs.comm()));
  root_map_ = Teuchos::rcp(new Map(n, dofs.comm()->getRank() == 0 ? std::size_t(n) : 0, 0, dofs.comm()));
  import_ = Teuchos::rcp(new Import(counted_map_, root_map_));
}

std::vector<double> CellGather::gather(const std::vector<double>& counted, std::size_t per_cell) const {
  const std::size_t cells = dofs_.counted_cells().size();
  if (counted.size() != cells * per_cell) throw std::invalid_argument("CellGather: one row per counted cell");
  MultiVector local(counted_map_, per_cell), root(root_map_, per_cell);
  for (std::size_t c = 0; c < per_cell; ++c) {
    auto column = local.getDataNonConst(c);
    for (std::size_t k = 0; k < cells; ++k) column[k] = counted[k * per_cell + c];
  }
  root.doImport(local, *import_, Tpetra::INSERT);
  if (dofs_.comm()->getRank() != 0) return {};
  const std::size_t all = root_map_->getNodeNumElements();
  std::vector<double> out(all * per_cell);
  for (std::size_t c = 0; c < per_cell; ++c) {
    const auto column = root.getData(c);
    for (std::size_t k = 0; k < all; ++k) out[k * per_cell + c] = column[k];
  }
  return out;
}

}  // namespace gyrify
