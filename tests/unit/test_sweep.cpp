// Sweep files and their expansion (jobs/): point counts and parameters for product and zip,
// A as a fraction of T0, ranges, the SLURM array script, and the file:line of every kind of
// rejected sweep, including a value that makes a point's scene invalid.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "jobs/PointStatus.hpp"
#include "jobs/SlurmScript.hpp"
#include "jobs/SweepPoints.hpp"
#include "jobs/SweepSpec.hpp"

namespace gyrify {
namespace {

const char* kProduct = R"(# a sweep
scene:
  geometry:
    width: 4.0
    height: 4.0
    thickness: {base: 0.25, period: 4.0}
  mesh: {cells_x: 32}
axes:
  - {key: geometry.thickness.base, values: [0.2, 0.3]}
  - {key: A_over_T0, range: {from: 0.0, to: 0.9, count: 4}}
  - {key: effects.noise.seed, values: [1, 2, 3]}
output: out/product
resources: {ranks: 2, time: "00:20:00", throttle: 5, partition: short, account: lab}
)";

// kProduct with another resources block.
std::string replace_resources(const std::string& resources) {
  std::string text = kProduct;
  return text.replace(text.find("resources:"), std::string::npos, resources);
}

std::string error_of(const std::string& text) {
  try {
    const SweepSpec spec = parse_sweep(text, "sweep.yaml");
    expand_sweep(spec, "test");
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

std::string value_of(const SweepPoint& p, const std::string& key) {
  for (const auto& [k, v] : p.parameters)
    if (k == key) return v;
  return "";
}

TEST(Sweep, ProductExpandsEveryCombinationLastAxisFastest) {
  const SweepSpec spec = parse_sweep(kProduct, "sweep.yaml");
  const auto points = expand_sweep(spec, "test");
  ASSERT_EQ(points.size(), 2u * 4u * 3u);
  EXPECT_EQ(value_of(points[0], "effects.noise.seed"), "1");
  EXPECT_EQ(value_of(points[1], "effects.noise.seed"), "2");
  EXPECT_EQ(value_of(points[3], "A_over_T0"), "0.3");
  EXPECT_EQ(value_of(points[12], "geometry.thickness.base"), "0.3");
  for (const SweepPoint& p : points) {
    EXPECT_EQ(p.index, &p - &points[0]);
    // A = (A/T0) T0 of the point's own T0; the rest of the scene is the base scene's.
    const double fraction = std::stod(value_of(p, "A_over_T0"));
    EXPECT_DOUBLE_EQ(p.scene.geometry.thickness.amplitude, fraction * p.scene.geometry.thickness.base);
    EXPECT_EQ(p.scene.effects.noise.seed, std::stoull(value_of(p, "effects.noise.seed")));
    EXPECT_EQ(p.scene.mesh.cells_x, 32);
    EXPECT_EQ(p.hash.size(), 16u);
  }
  EXPECT_DOUBLE_EQ(points[23].scene.geometry.thickness.amplitude, 0.27);  // 0.9 x 0.3
  // Distinct scenes, distinct hashes; the same scene under another version, another hash.
  EXPECT_NE(points[0].hash, points[1].hash);
  EXPECT_NE(points[0].hash, expand_sweep(spec, "other")[0].hash);
  EXPECT_EQ(points[0].hash, expand_sweep(spec, "test")[0].hash);
}

TEST(Sweep, ZipPairsTheAxesValueByValue) {
  const std::string text = R"(scene: {geometry: {width: 4.0, height: 4.0, thickness: {base: 0.25, period: 4.0}}}
axes:
  - {key: geometry.thickness.base, values: [0.2, 0.3, 0.4]}
  - {key: geometry.thickness.amplitude, values: [0.0, 0.1, 0.2]}
combine: zip
output: out/zip
)";
  const auto points = expand_sweep(parse_sweep(text, "zip.yaml"), "test");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_DOUBLE_EQ(points[2].scene.geometry.thickness.base, 0.4);
  EXPECT_DOUBLE_EQ(points[2].scene.geometry.thickness.amplitude, 0.2);
  EXPECT_DOUBLE_EQ(points[1].scene.geometry.thickness.amplitude, 0.1);
}

TEST(Sweep, RangesByStepEndInclusiveAndRoundToTheIntendedDecimals) {
  const std::string text = R"(scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}
axes:
  - {key: geometry.thickness.base, range: {from: 0.1, to: 0.5, step: 0.1}}
output: out/range
)";
  const auto points = expand_sweep(parse_sweep(text, "range.yaml"), "test");
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(value_of(points[2], "geometry.thickness.base"), "0.3");
  EXPECT_EQ(points[2].scene.geometry.thickness.base, 0.3);
  EXPECT_EQ(value_of(points[4], "geometry.thickness.base"), "0.5");
}

TEST(Sweep, SceneFileIsReadRelativeToTheSweepFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gyrify_sweep_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scenes");
  std::ofstream(dir / "scenes" / "base.yaml") << "geometry: {width: 3.0, height: 3.0, thickness: {period: 3.0}}\n";
  std::ofstream(dir / "s.yaml") << "scene: scenes/base.yaml\naxes:\n  - {key: mesh.level, values: [8, 9]}\noutput: o\n";
  const auto points = expand_sweep(load_sweep((dir / "s.yaml").string()), "test");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].scene.mesh.level, 9);
  EXPECT_EQ(points[1].scene.geometry.width, 3.0);
  fs::remove_all(dir);
}

TEST(Sweep, InvalidSweepsNameFileLineAndKey) {
  const std::string base = "scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}\n";
  // unknown top-level key
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8]}\noutput: o\nresource: {}\n")
                .find("sweep.yaml:5: resource: unknown key"),
            std::string::npos);
  // wrong type of a resource
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8]}\noutput: o\nresources: {ranks: two}\n")
                .find("sweep.yaml:5: resources.ranks: must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8]}\noutput: o\nresources: {time: 20min}\n")
                .find("sweep.yaml:5: resources.time: expected [D-]HH:MM:SS"),
            std::string::npos);
  // zip of unequal axes
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8, 9]}\n  - {key: effects.noise.seed, values: [1]}\n"
                            "combine: zip\noutput: o\n")
                .find("sweep.yaml:4: effects.noise.seed: combine: zip needs axes of equal length"),
            std::string::npos);
  // A/T0 outside [0, 1)
  EXPECT_NE(error_of(base + "axes:\n  - {key: A_over_T0, values: [0.5, 1.2]}\noutput: o\n")
                .find("sweep.yaml:3: A_over_T0: values must be numbers in [0, 1)"),
            std::string::npos);
  // missing output, both values and range
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8]}\n").find("output: missing"), std::string::npos);
  EXPECT_NE(error_of(base + "axes:\n  - {key: mesh.level, values: [8], range: {from: 1, to: 2, count: 2}}\noutput: o\n")
                .find("sweep.yaml:3: axes[0]: give exactly one of values"),
            std::string::npos);
  // an axis value the scene refuses: the axis line, the point and the scene's message
  const std::string bad_value =
      error_of(base + "axes:\n  - {key: geometry.thickness.base, values: [0.2, -0.1]}\noutput: o\n");
  EXPECT_NE(
      bad_value.find("sweep.yaml:3: point 1 (geometry.thickness.base=-0.1): geometry.thickness.base: must be > 0"),
      std::string::npos)
      << bad_value;
  // an axis key the scene does not have
  const std::string bad_key = error_of(base + "axes:\n  - {key: mesh.levels, values: [8]}\noutput: o\n");
  EXPECT_NE(bad_key.find("sweep.yaml:3: point 0 (mesh.levels=8): mesh.levels: unknown key"), std::string::npos)
      << bad_key;
  // an error inside an inline scene block: the line of the sweep file
  const std::string inline_error = error_of(
      "scene:\n  geometry:\n    width: 4.0\n    height: -4.0\naxes:\n  - {key: mesh.level, values: [8]}\noutput: o\n");
  EXPECT_NE(inline_error.find("sweep.yaml:4 (scene): geometry.height: must be > 0"), std::string::npos) << inline_error;
  // a missing scene file
  EXPECT_NE(error_of("scene: nowhere.yaml\naxes:\n  - {key: mesh.level, values: [8]}\noutput: o\n")
                .find("sweep.yaml:1: scene: cannot open the scene file"),
            std::string::npos);
}

// Sizes and values that a SLURM array or a shell would take wrongly are refused, with one line
// each naming the key: unbounded ranges and products, times out of range, names outside
// SLURM's character sets (a ';' or a newline would have reached the script verbatim).
TEST(Sweep, SizesAndResourcesAreBounded) {
  const std::string base = "scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}\n";
  const std::string one_axis = base + "axes:\n  - {key: mesh.level, values: [8]}\noutput: o\n";
  EXPECT_EQ(error_of(base + "axes:\n  - {key: geometry.thickness.base, range: {from: -1e308, to: 1e308, step: 1}}\n"
                            "output: o\n"),
            "sweep.yaml:3: axes[0].range.step: gives more than 100000 values");
  EXPECT_EQ(error_of(base + "axes:\n  - {key: effects.noise.seed, range: {from: 1, to: 2, count: 300000000}}\n"
                            "output: o\n"),
            "sweep.yaml:3: axes[0].range.count: must be an integer in [2, 100000] (1 only with from = to), got "
            "'300000000'");
  EXPECT_EQ(
      error_of(base + "axes:\n  - {key: effects.noise.seed, range: {from: 1, to: 1000, count: 1000}}\n"
                      "  - {key: effects.noise.amplitude, range: {from: 0.01, to: 0.1, count: 1000}}\noutput: o\n"),
      "sweep.yaml:3: axes: the sweep would have 1000000 points (at most 100000)");
  EXPECT_EQ(error_of(one_axis + "resources: {time: \"99:99:99\"}\n"),
            "sweep.yaml:5: resources.time: minutes and seconds must be below 60, got '99:99:99'");
  EXPECT_EQ(error_of(one_axis + "resources: {time: \"2-30:00:00\"}\n"),
            "sweep.yaml:5: resources.time: hours must be below 24 when days are given, got '2-30:00:00'");
  EXPECT_EQ(error_of(one_axis + "resources: {time: \"48:00:00\", partition: \"short,long\", memory: 16G}\n"), "");
  EXPECT_EQ(
      error_of(one_axis + "resources: {partition: \"a;b\"}\n"),
      "sweep.yaml:5: resources.partition: expected a SLURM name (letters, digits, _ . -; a list with commas), got "
      "'a;b'");
  EXPECT_EQ(error_of(one_axis + "resources: {mpi: \"pmix\\n#SBATCH --wrap=x\"}\n"),
            "sweep.yaml:5: resources.mpi: expected a SLURM name (letters, digits, _ . -; a list with commas), got "
            "'pmix\\n#SBATCH --wrap=x'");
  EXPECT_EQ(error_of(one_axis + "resources: {memory: \"16 GB\"}\n"),
            "sweep.yaml:5: resources.memory: expected a size such as 4000M or 16G (SLURM --mem), got '16 GB'");
}

TEST(Sweep, SlurmScriptRunsEveryPointAsAnArrayTask) {
  const SweepSpec spec = parse_sweep(kProduct, "/data/sweeps/product.yaml");
  const std::string s = slurm_array_script(spec, 24, "/opt/gyrify", "/data/sweeps/product.yaml", "/scratch/me");
  for (const char* line :
       {"#SBATCH --array=0-23%5\n", "#SBATCH --ntasks=2\n", "#SBATCH --time=00:20:00\n", "#SBATCH --partition=short\n",
        "#SBATCH --account=lab\n", "#SBATCH --chdir=/scratch/me\n", "#SBATCH --requeue\n",
        "#SBATCH --signal=USR1@120\n",
        "srun --ntasks=2 '/opt/gyrify' sweep task '/data/sweeps/product.yaml' --index \"$SLURM_ARRAY_TASK_ID\"\n",
        "scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\""})
    EXPECT_NE(s.find(line), std::string::npos) << line;
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --nodes=1\n"), std::string::npos);  // a point's ranks on one node
}

// The cluster's own set-up before srun and further sbatch options, from the sweep file (so that an
// expand does not lose hand edits); the script is valid bash (bash -n) and every #SBATCH line
// comes before the first command, where sbatch reads them.
TEST(Sweep, SlurmScriptCarriesSetupLinesAndFurtherOptions) {
  const std::string extra = replace_resources(
      "resources:\n  ranks: 4\n  nodes: 2\n  setup: ['module load openmpi/4.1 hdf5', 'source $HOME/gyrify.env']\n"
      "  sbatch: [--constraint=haswell, --qos=long, --exclusive]\n");
  const SweepSpec spec = parse_sweep(extra, "/data/sweeps/product.yaml");
  const std::string s = slurm_array_script(spec, 24, "/opt/gyrify", "/data/sweeps/product.yaml", "/scratch/me");
  for (const char* line : {"#SBATCH --nodes=2\n", "#SBATCH --constraint=haswell\n", "#SBATCH --qos=long\n",
                           "#SBATCH --exclusive\n", "\nmodule load openmpi/4.1 hdf5\nsource $HOME/gyrify.env\n\nsrun "})
    EXPECT_NE(s.find(line), std::string::npos) << line << "\n" << s;
  const auto first_command = s.find("\nmodule load");
  EXPECT_GT(first_command, s.rfind("#SBATCH"));
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "gyrify_test_sweep.sbatch";
  std::ofstream(path) << s;
  EXPECT_EQ(std::system(("bash -n " + path.string()).c_str()), 0) << s;
  std::filesystem::remove(path);
}

TEST(Sweep, SetupAndSbatchOptionsAreValidated) {
  const std::string base =
      "scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}\n"
      "axes:\n  - {key: mesh.level, values: [8]}\noutput: o\n";
  EXPECT_EQ(error_of(base + "resources: {sbatch: [--time=10:00:00]}\n"),
            "sweep.yaml:5: resources.sbatch[0]: --time is written from the sweep itself (resources)");
  EXPECT_EQ(error_of(base + "resources: {sbatch: [\"--comment=a b\"]}\n"),
            "sweep.yaml:5: resources.sbatch[0]: expected --name or --name=value (no spaces, quotes, $, ` or \\), got "
            "'--comment=a b'");
  EXPECT_EQ(error_of(base + "resources: {sbatch: [\"--qos=x;rm -rf ~\"]}\n")
                .rfind("sweep.yaml:5: resources.sbatch[0]: expected", 0),
            0u);
  EXPECT_EQ(error_of(base + "resources: {sbatch: --qos=long}\n"),
            "sweep.yaml:5: resources.sbatch: expected a list of strings, got '--qos=long'");
  EXPECT_EQ(error_of(base + "resources: {setup: [\"#SBATCH --qos=long\"]}\n"),
            "sweep.yaml:5: resources.setup[0]: an #SBATCH line belongs in resources.sbatch (validated there)");
  EXPECT_EQ(error_of(base + "resources: {setup: [\"module load foo \\\\\"]}\n"),
            "sweep.yaml:5: resources.setup[0]: ends in a backslash, which would join it to the srun line");
  EXPECT_EQ(error_of(base + "resources: {sbatch: [--tim=10:00:00]}\n"),
            "sweep.yaml:5: resources.sbatch[0]: --tim (--time) is written from the sweep itself (resources)");
  EXPECT_EQ(error_of(base + "resources: {setup: [\"a\\nb\"]}\n"),
            "sweep.yaml:5: resources.setup[0]: expected one line");
  EXPECT_EQ(error_of(base + "resources: {ranks: 2, nodes: 3}\n"),
            "sweep.yaml:5: resources.nodes: more nodes (3) than ranks (2)");
  EXPECT_EQ(error_of(base + "resources: {ranks: 8, nodes: 0, setup: [module load x], sbatch: [--qos=long]}\n"), "");
}

// `set:` and axis values take every value a scene takes, lists included, as --set does.
TEST(Sweep, SetAndAxisValuesTakeLists) {
  const SweepSpec spec = parse_sweep(R"(scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}
set: {observables.compute: [curvature, spectrum], effects.noise.seed: 3}
axes:
  - {key: mesh.level, values: [8, 9]}
  - {key: observables.compute, values: [[curvature], [curvature, thickness]]}
output: o
)",
                                     "sweep.yaml");
  const std::vector<SweepPoint> points = expand_sweep(spec, "test");
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].scene.effects.noise.seed, 3);
  EXPECT_EQ(value_of(points[1], "observables.compute"), "[curvature, thickness]");
  EXPECT_TRUE(points[0].scene.observables.wants("curvature"));
  EXPECT_FALSE(points[0].scene.observables.wants("spectrum"));  // the axis overrides set:
  EXPECT_TRUE(points[1].scene.observables.wants("thickness"));
  const SweepSpec only_set = parse_sweep(R"(scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}
set: {observables.compute: [curvature, spectrum]}
axes:
  - {key: mesh.level, values: [8]}
output: o
)",
                                         "sweep.yaml");
  const SweepPoint p = expand_sweep(only_set, "test").front();
  EXPECT_TRUE(p.scene.observables.wants("spectrum"));
  EXPECT_FALSE(p.scene.observables.wants("thickness"));
  // A value the scene does not take is still refused, at its line.
  EXPECT_NE(error_of("scene: {geometry: {width: 4.0, height: 4.0, thickness: {period: 4.0}}}\n"
                     "set: {observables.compute: [curvatures]}\naxes:\n  - {key: mesh.level, values: [8]}\noutput: o\n")
                .find("sweep.yaml:2: "),
            std::string::npos);
}

// A FIFO given as the sweep file, or as its scene file, is refused at once (it would block).
TEST(Sweep, AFifoIsRefusedWithoutBlocking) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "gyrify_sweep_fifo";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fifo = dir / "pipe.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  try {
    load_sweep(fifo.string());
    FAIL() << "no SweepError";
  } catch (const SweepError& e) {
    EXPECT_EQ(std::string(e.what()), fifo.string() + ": is a FIFO (named pipe), not a regular file");
  }
  std::ofstream(dir / "sweep.yaml") << "scene: pipe.yaml\naxes:\n  - {key: mesh.level, values: [8]}\noutput: o\n";
  try {
    load_sweep((dir / "sweep.yaml").string());
    FAIL() << "no SweepError";
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find(":1: scene: cannot open the scene file " + fifo.string() +
                                         ": is a FIFO (named pipe), not a regular file"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(Sweep, PointFilesAndTheStatusOfAPointWithoutThem) {
  const SweepSpec spec = parse_sweep(kProduct, "sweep.yaml");
  EXPECT_EQ(point_result(spec, 7, 24), "out/product/points/0007.h5");
  EXPECT_EQ(point_result(spec, 12345, 20000), "out/product/points/12345.h5");
  EXPECT_EQ(point_status("/nonexistent/0007.h5", "0123456789abcdef").state, PointState::pending);
}

}  // namespace
}  // namespace gyrify
