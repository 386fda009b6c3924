#include "engine/dofs/RootGather.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

namespace gyrify {

RootGather::RootGather(const DofMap& dofs) : dofs_(dofs), all_nodes_(true) {
  const GO n = dofs.num_global_dofs();
  const std::size_t local = dofs.comm()->getRank() == 0 ? std::size_t(n) : 0;
  root_map_ = Teuchos::rcp(new Map(Tpetra::global_size_t(n), local, 0, dofs.comm()));
  import_ = Teuchos::rcp(new Import(dofs.owned_map(), root_map_));
}

RootGather::RootGather(const DofMap& dofs, const std::vector<std::int64_t>& nodes) : dofs_(dofs), all_nodes_(false) {
  std::vector<GO> gids;
  if (dofs.comm()->getRank() == 0)
    for (auto n : nodes) gids.insert(gids.end(), {dofs.dof(n, 0), dofs.dof(n, 1)});
  root_map_ = Teuchos::rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                   Teuchos::ArrayView<const GO>(gids), 0, dofs.comm()));
  import_ = Teuchos::rcp(new Import(dofs.owned_map(), root_map_));
}

std::vector<double> RootGather::displacement(const Vector& u) const {
  Vector root(root_map_);
  root.doImport(u, *import_, Tpetra::INSERT);
  if (dofs_.comm()->getRank() != 0) return {};
  const auto data = root.getData(0);
  const std::size_t clamped = all_nodes_ ? 2 * std::size_t(dofs_.mesh().node_columns()) : 0;
  std::vector<double> out(clamped + data.size(), 0.0);
  std::copy(data.begin(), data.end(), out.begin() + clamped);
  return out;
}

void RootGather::scatter(const std::vector<double>& full, Vector& u) const {
  const Map& map = *u.getMap();
  const std::size_t clamped = 2 * std::size_t(dofs_.mesh().node_columns());
  for (LO k = 0; k < LO(map.getNodeNumElements()); ++k)
    u.replaceLocalValue(k, full.at(clamped + std::size_t(map.getGlobalElement(k))));
}

}  // namespace gyrify
