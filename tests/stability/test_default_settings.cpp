// No scene-specific solver budgets: every shipped scene of configs/paper/ and configs/stability/
// (the impossible-tolerance case aside, which must fail), and configs/scenes/thin_uneven.yaml
// (columns that follow the thickness), reaches its growth.stop with the default
// solver settings, at its shipped resolution and finer, on 1 and 2 ranks, with every invariant of
// tests/stability/Invariants.hpp. "Finer by k levels" is mesh.level + k for a scene given by
// level; for one given by mesh.cells_x, k = 1 takes 1.5 times and k = 2 twice the columns
// (the rows follow the columns through the cells' aspect bound, so about 2^k times the cells).
// CI runs the shipped resolutions (label stability) but for the costly corners; those and the finer
// resolutions are `slow`. The stability scenes on 1 rank at their shipped resolution are
// tests/stability/test_hard_cases.cpp's, with the same invariants, and are not repeated here.
// Every scene runs with the other element order too, at its shipped resolution on 1 and 2 ranks:
// a scene of the study (shipped biquadratic, the default order) runs bilinear cells on the same
// node lattice (twice the cells each way: mesh.level + 2 or twice cells_x, twice gray_cells), the
// meshes of the hard cases (configs/stability, bilinear) run biquadratic on the same cells. CI
// runs the cheapest two of those on 2 ranks (the hard cases run them on 1), the others are `slow`.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "engine/io/ResultFile.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "tests/integration/GyrifyProcess.hpp"
#include "tests/stability/Invariants.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

struct Corner {
  const char* scene;  // under configs/
  int finer;          // mesh levels finer than shipped
  int ranks;
  bool other_order = false;  // the element order the scene is not shipped with
};

void PrintTo(const Corner& c, std::ostream* os) {
  *os << c.scene << " +" << c.finer << " np" << c.ranks << (c.other_order ? " other order" : "");
}

// The --set that makes the scene `finer` levels finer, in the other element order if asked
// ("" for the shipped mesh).
std::string mesh_settings(const gyrify::Scene& s, const Corner& c) {
  gyrify::MeshSpec m = s.mesh;
  const bool lattice = c.other_order && m.order == 2;  // bilinear cells on the biquadratic nodes
  if (c.other_order) m.order = m.order == 1 ? 2 : 1;
  if (lattice) m.gray_cells *= 2;
  std::string set;
  if (m.cells_x > 0) {
    const double factor = (c.finer == 0 ? 1.0 : c.finer == 1 ? 1.5 : 2.0) * (lattice ? 2.0 : 1.0);
    m.cells_x = static_cast<int>(std::lround(m.cells_x * factor));
    if (m.cells_x != s.mesh.cells_x) set += " --set mesh.cells_x=" + std::to_string(m.cells_x);
  } else {
    m.level += c.finer + (lattice ? 2 : 0);
    if (m.level != s.mesh.level) set += " --set mesh.level=" + std::to_string(m.level);
  }
  if (m.gray_cells != s.mesh.gray_cells) set += " --set mesh.gray_cells=" + std::to_string(m.gray_cells);
  if (m.order != s.mesh.order) set += " --set mesh.order=" + std::to_string(m.order);
  return set;
}

class DefaultSettings : public ::testing::TestWithParam<Corner> {};

TEST_P(DefaultSettings, ReachTheStopOfEveryShippedScene) {
  const Corner& c = GetParam();
  const std::string path = std::string(GYRIFY_SOURCE_DIR) + "/configs/" + c.scene + ".yaml";
  const gyrify::Scene scene = gyrify::load_scene(path);
  std::string name = std::string(c.scene) + "_" + std::to_string(c.finer) + "_" + std::to_string(c.ranks) +
                     (c.other_order ? "_other_order" : "") + ".h5";
  for (char& ch : name) ch = ch == '/' ? '_' : ch;
  const ProcessResult r = run("run " + path + " -o " + name + " --quiet" + mesh_settings(scene, c), c.ranks);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / name).string());
  print_summary(name, f);
  ASSERT_EQ(f.status(), "converged");
  EXPECT_NEAR(f.step_series("theta").back(), scene.growth.stop, 1e-9);
  expect_invariants(f, f.string_attribute("effect_contact") == "on");
}

std::string corner_name(const ::testing::TestParamInfo<Corner>& info) {
  std::string n = std::string(info.param.scene) + "_finer" + std::to_string(info.param.finer) + "_np" +
                  std::to_string(info.param.ranks) + (info.param.other_order ? "_other_order" : "");
  for (char& ch : n) ch = ch == '/' ? '_' : ch;
  return n;
}

// Every shipped scene that must converge.
const char* const kScenes[] = {"paper/brain_section_1",
                               "paper/brain_section_2",
                               "paper/brain_section_3",
                               "paper/growth_history",
                               "paper/homogeneous",
                               "paper/inhomogeneous",
                               "scenes/thin_uneven",
                               "stability/coarsest_mesh",
                               "stability/contact_off",
                               "stability/contact_on",
                               "stability/deep_sulci",
                               "stability/deep_sulci_contact_off",
                               "stability/perfect_bifurcation",
                               "stability/stiffness_ratio_1",
                               "stability/stiffness_ratio_10",
                               "stability/thin_uneven"};

// The scenes left to the slow label although at the shipped resolution (2 to 5 minutes each).
bool costly(const Corner& c) {
  for (const char* scene :
       {"stability/thin_uneven", "scenes/thin_uneven", "paper/homogeneous", "paper/brain_section_3"})
    if (std::string(c.scene) == scene) return true;
  return false;
}

bool covered_by_hard_cases(const Corner& c) {
  return c.finer == 0 && c.ranks == 1 && std::string(c.scene).rfind("stability/", 0) == 0;
}

// The corners of the other order CI runs (biquadratic on the hard cases' cells, about a minute
// each on 2 ranks).
bool cheap_other_order(const Corner& c) {
  return c.ranks == 2 &&
         (std::string(c.scene) == "stability/contact_on" || std::string(c.scene) == "stability/coarsest_mesh");
}

std::vector<Corner> corners(bool slow) {
  std::vector<Corner> all;
  for (const char* scene : kScenes)
    for (int finer = 0; finer <= 2; ++finer)
      for (int ranks : {1, 2}) {
        const Corner c{scene, finer, ranks};
        if (covered_by_hard_cases(c)) continue;
        if ((finer > 0 || costly(c)) == slow) all.push_back(c);
      }
  for (const char* scene : kScenes)
    for (int ranks : {1, 2}) {
      const Corner c{scene, 0, ranks, true};
      if (!covered_by_hard_cases(c) && cheap_other_order(c) != slow) all.push_back(c);
    }
  return all;
}

}  // namespace

#ifdef GYRIFY_SLOW_CASES
INSTANTIATE_TEST_SUITE_P(Slow, DefaultSettings, ::testing::ValuesIn(corners(true)), corner_name);
#else
INSTANTIATE_TEST_SUITE_P(Shipped, DefaultSettings, ::testing::ValuesIn(corners(false)), corner_name);
#endif
