// gyrify check SCENE.yaml: validate, print the resolved scene and the mesh it gives; no solve.
#include <cstdio>

#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/MemoryEstimate.hpp"
#include "apps/SceneArgument.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/mesh/ThicknessField.hpp"
#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

int check_command(const std::vector<std::string>& args) {
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  const auto input = parse_scene_command(args, "check", root);
  if (!input) return kExitUsage;
  const RunArguments& a = input->args;
  const auto scene = &input->scene;
  if (!root) return 0;
  MeshSize size;
  try {
    size = mesh_size(*scene);
  } catch (const MeshTooLarge& e) {
    std::fprintf(stderr, "gyrify check: %s: mesh: %s (mesh.level, mesh.cells_x, geometry)\n", a.scene_path.c_str(),
                 e.what());
    return kExitUsage;
  }
  const MemoryEstimate memory = estimate_memory(*scene, size, 1);
  const double budget = a.max_memory > 0.0 ? a.max_memory : available_memory();
  const std::string problem = memory_problem(memory, 1, budget);
  if (!problem.empty()) {
    std::fprintf(stderr, "gyrify check: %s: %s\n", a.scene_path.c_str(), problem.c_str());
    return kExitUsage;
  }
  const SlabMesh mesh(*scene);
  const ThicknessField T(scene->geometry.thickness);
  std::printf("# scene %s (valid), with every default filled in:\n%s\n", a.scene_path.c_str(),
              resolved_yaml(*scene).c_str());
  std::printf("# mesh\n");
  std::printf("cells: %lld  (%d along x, %d gray + %d white rows)\n", (long long)mesh.num_cells(), mesh.nx(),
              mesh.n_gray(), mesh.n_white());
  std::printf("nodes: %lld\n", (long long)mesh.num_nodes());
  std::printf("dofs: %lld\n", 2LL * (mesh.num_nodes() - mesh.nx()));
  std::printf("cells across the thinnest cortex: %d  (T from %.4g to %.4g cm)\n", mesh.n_gray(), T.min(), T.max());
  std::printf("cell width: %.4g cm, largest cell aspect ratio: %.3g (white), %.3g (gray)\n", mesh.width() / mesh.nx(),
              mesh.max_aspect_ratio(Region::White), mesh.max_aspect_ratio(Region::Gray));
  std::printf("# memory\nestimated peak: %s on 1 process (%s route); available: %s%s\n",
              format_bytes(memory.bytes_per_process).c_str(), memory.route.c_str(), format_bytes(budget).c_str(),
              a.max_memory > 0.0 ? " (--max-memory)" : "");
  return 0;
}

}  // namespace gyrify
