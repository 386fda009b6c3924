// gyrify check SCENE.yaml: validate, print the resolved scene and the mesh it gives; no solve.
// gyrify check --explain [KEY | BLOCK | --markdown]: what the scene keys mean (the scene's key
// table, engine/scene/SceneKeyTable.cpp); --markdown prints it as the rows of configs/README.md's
// key tables (tools/key_tables.py puts them there).
#include <cstdio>
#include <sstream>
#include <string>

#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/MemoryEstimate.hpp"
#include "apps/SceneArgument.hpp"
#include "engine/mesh/SlabMesh.hpp"
#include "engine/mesh/ThicknessField.hpp"
#include "engine/scene/SceneLoader.hpp"

namespace gyrify {

namespace {

constexpr std::size_t kTextWidth = 96;  // of the meaning, indented by two

void print_key(const KeyDescription& k) {
  std::printf("%s\n  type: %s\n  default: %s\n", k.path.c_str(), k.type.c_str(), k.default_value.c_str());
  if (!k.allowed.empty()) std::printf("  allowed: %s\n", k.allowed.c_str());
  std::istringstream words(k.meaning);
  std::string line;
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > kTextWidth) {
      std::printf("  %s\n", line.c_str());
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) std::printf("  %s\n", line.c_str());
}

// A markdown table cell: '|' would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// | `path` | type | default | allowed | meaning |, one row per key.
void print_markdown_rows() {
  for (const KeyDescription& k : scene_keys())
    std::printf("| `%s` | %s | %s | %s | %s |\n", k.path.c_str(), cell(k.type).c_str(), cell(k.default_value).c_str(),
                cell(k.allowed).c_str(), cell(k.meaning).c_str());
}

// Every key on one line each without a path; the full description of the key or block at it.
int explain(const std::vector<std::string>& args, bool root) {
  if (args.size() > 2) {
    if (root) std::fprintf(stderr, "gyrify check: --explain takes one key or block (got %zu)\n", args.size() - 1);
    return kExitUsage;
  }
  if (args.size() == 1) {
    if (root)
      for (const KeyDescription& k : scene_keys())
        std::printf("%-48s %-14s %s\n", k.path.c_str(), k.type.c_str(), k.default_value.c_str());
    return 0;
  }
  if (args[1] == "--markdown") {
    if (root) print_markdown_rows();
    return 0;
  }
  try {
    const std::vector<KeyDescription> keys = explain_keys(args[1]);
    for (std::size_t i = 0; root && i < keys.size(); ++i) {
      if (i > 0) std::printf("\n");
      print_key(keys[i]);
    }
    return 0;
  } catch (const SceneError& e) {
    if (root) std::fprintf(stderr, "gyrify check --explain: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace

int check_command(const std::vector<std::string>& args) {
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  if (!args.empty() && args[0] == "--explain") return explain(args, root);
  const auto input = parse_scene_command(args, "check", root);
  if (!input) return kExitUsage;
  const RunArguments& a = input->args;
  const auto scene = &input->scene;
  if (!root) return 0;
  MeshSize size;
  try {
    size = mesh_size(*scene);
  } catch (const MeshTooLarge& e) {
    std::fprintf(stderr, "gyrify check: %s: mesh: %s (mesh.level, mesh.cells_x, mesh.cells_across, geometry)\n",
                 a.scene_path.c_str(), e.what());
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
  if (const std::string why = mesh_problem(mesh); !why.empty()) {
    std::fprintf(stderr, "gyrify check: %s: mesh: %s\n", a.scene_path.c_str(), why.c_str());
    return kExitUsage;
  }
  const ThicknessField T(scene->geometry.thickness);
  std::printf("# scene %s (valid), with every default filled in:\n%s\n", a.scene_path.c_str(),
              resolved_yaml(*scene).c_str());
  std::printf("# mesh\n");
  std::printf("cells: %lld  (%d along x, %d gray + %d white rows)\n", (long long)mesh.num_cells(), mesh.nx(),
              mesh.n_gray(), mesh.n_white());
  std::printf("nodes: %lld  (element order %d)\n", (long long)mesh.num_nodes(), mesh.order());
  std::printf("dofs: %lld\n", 2LL * (mesh.num_nodes() - mesh.node_columns()));
  std::printf("cells across the thinnest cortex: %d  (T from %.4g to %.4g cm)\n", mesh.n_gray(), T.min(), T.max());
  std::printf("cell width: %.4g cm%s, largest cell aspect ratio: %.3g (white), %.3g (gray)\n", mesh.min_column_width(),
              scene->mesh.columns == ColumnWidths::uniform ? "" : " at the narrowest column",
              mesh.max_aspect_ratio(Region::White), mesh.max_aspect_ratio(Region::Gray));
  std::printf("# memory\nestimated peak: %s on 1 process (%s route); available: %s%s\n",
              format_bytes(memory.bytes_per_process).c_str(), name_of(memory.route), format_bytes(budget).c_str(),
              a.max_memory > 0.0 ? " (--max-memory)" : "");
  return 0;
}

}  // namespace gyrify
