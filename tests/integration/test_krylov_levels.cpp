// Krylov iterations per Newton step stay bounded as the mesh is refined (issue: at most 30 at
// every level is the goal, nearly flat). The quickstart scene is grown for three steps at
// levels 10, 12 and 14 (and 16 under the `slow` label); the Krylov/Newton ratio of every step is
// read from the result file. The Krylov route is asked for by name (`auto` is direct at these
// sizes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "engine/io/ResultFile.hpp"
#include "tests/integration/GyrifyProcess.hpp"

using gyrify::ResultReader;
using namespace gyrify_test;

namespace {

// Largest Krylov iterations per Newton iteration over the steps past theta = start.
double worst_krylov_per_newton(int level) {
  const std::string out = "krylov_level" + std::to_string(level) + ".h5";
  const ProcessResult r = run(std::string("run ") + GYRIFY_SOURCE_DIR + "/configs/scenes/quickstart.yaml -o " + out +
                              " --quiet --set mesh.level=" + std::to_string(level) +
                              " --set growth.stop=1.03 --set solver.linear.method=gmres");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const ResultReader f((work_dir() / out).string());
  const auto newton = f.step_series("newton_iterations");
  const auto krylov = f.step_series("linear_iterations");
  double worst = 0.0;
  for (std::size_t k = 1; k < newton.size(); ++k) worst = std::max(worst, krylov[k] / std::max(newton[k], 1.0));
  std::printf("level %d: at most %.1f Krylov iterations per Newton iteration\n", level, worst);
  return worst;
}

}  // namespace

TEST(KrylovIterations, BoundedFromLevel10To14) {
  const double coarse = worst_krylov_per_newton(10);
  double previous = coarse;
  for (int level : {12, 14}) {
    const double its = worst_krylov_per_newton(level);
    EXPECT_LE(its, 30.0) << "level " << level;
    EXPECT_LE(its, 1.5 * previous + 3.0) << "growth from the previous level, level " << level;
    previous = its;
  }
  EXPECT_LE(coarse, 30.0);
}

TEST(KrylovIterationsSlow, BoundedAtLevel16) { EXPECT_LE(worst_krylov_per_newton(16), 30.0); }
