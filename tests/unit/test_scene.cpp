// Scene loader: defaults, full parse, round trip through resolved_yaml, overrides, and the
// file:line + key of every kind of rejected scene (engine/scene/SceneLoader.hpp).
#include "engine/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef GYRIFY_SOURCE_DIR
#error "GYRIFY_SOURCE_DIR must name the repository root (compile definition)"
#endif

namespace gyrify {
namespace {

// Field-by-field comparison of everything a scene configures (not source_path/source_text).
void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.geometry.width, b.geometry.width);
  EXPECT_EQ(a.geometry.height, b.geometry.height);
  EXPECT_EQ(a.geometry.thickness.base, b.geometry.thickness.base);
  EXPECT_EQ(a.geometry.thickness.amplitude, b.geometry.thickness.amplitude);
  EXPECT_EQ(a.geometry.thickness.period, b.geometry.thickness.period);
  EXPECT_EQ(a.mesh.level, b.mesh.level);
  EXPECT_EQ(a.mesh.cells_x, b.mesh.cells_x);
  EXPECT_EQ(a.mesh.cells_across, b.mesh.cells_across);
  EXPECT_EQ(a.mesh.gray_cells, b.mesh.gray_cells);
  EXPECT_EQ(a.mesh.grading, b.mesh.grading);
  EXPECT_EQ(a.mesh.max_aspect, b.mesh.max_aspect);
  EXPECT_EQ(a.materials.gray.E, b.materials.gray.E);
  EXPECT_EQ(a.materials.gray.nu, b.materials.gray.nu);
  EXPECT_EQ(a.materials.white.E, b.materials.white.E);
  EXPECT_EQ(a.materials.white.nu, b.materials.white.nu);
  EXPECT_EQ(a.growth.start, b.growth.start);
  EXPECT_EQ(a.growth.stop, b.growth.stop);
  EXPECT_EQ(a.growth.step, b.growth.step);
  EXPECT_EQ(a.growth.min_step, b.growth.min_step);
  EXPECT_EQ(a.growth.stop_after_onset, b.growth.stop_after_onset);
  EXPECT_EQ(a.observables.compute, b.observables.compute);
  EXPECT_EQ(a.effects.noise.enabled, b.effects.noise.enabled);
  EXPECT_EQ(a.effects.noise.kind, b.effects.noise.kind);
  EXPECT_EQ(a.effects.noise.amplitude, b.effects.noise.amplitude);
  EXPECT_EQ(a.effects.noise.min_wavelength, b.effects.noise.min_wavelength);
  EXPECT_EQ(a.effects.noise.seed, b.effects.noise.seed);
  EXPECT_EQ(a.effects.noise.redraw_each_step, b.effects.noise.redraw_each_step);
  EXPECT_EQ(a.solver.newton.abs_tolerance, b.solver.newton.abs_tolerance);
  EXPECT_EQ(a.solver.newton.rel_tolerance, b.solver.newton.rel_tolerance);
  EXPECT_EQ(a.solver.newton.max_iterations, b.solver.newton.max_iterations);
  EXPECT_EQ(a.solver.newton.line_search, b.solver.newton.line_search);
  EXPECT_EQ(a.solver.newton.descent, b.solver.newton.descent);
  EXPECT_EQ(a.solver.newton.descent_max_iterations, b.solver.newton.descent_max_iterations);
  EXPECT_EQ(a.solver.linear.method, b.solver.linear.method);
  EXPECT_EQ(a.solver.linear.tolerance, b.solver.linear.tolerance);
  EXPECT_EQ(a.solver.linear.max_iterations, b.solver.linear.max_iterations);
  EXPECT_EQ(a.solver.linear.restart, b.solver.linear.restart);
  EXPECT_EQ(a.solver.multigrid.smoother, b.solver.multigrid.smoother);
  EXPECT_EQ(a.solver.multigrid.smoother_sweeps, b.solver.multigrid.smoother_sweeps);
  EXPECT_EQ(a.solver.multigrid.drop_tolerance, b.solver.multigrid.drop_tolerance);
  EXPECT_EQ(a.solver.multigrid.drop_scheme, b.solver.multigrid.drop_scheme);
  EXPECT_EQ(a.solver.multigrid.coarse_max_size, b.solver.multigrid.coarse_max_size);
  EXPECT_EQ(a.solver.multigrid.max_levels, b.solver.multigrid.max_levels);
  EXPECT_EQ(a.output.fields_every, b.output.fields_every);
  EXPECT_EQ(a.effects.contact.enabled, b.effects.contact.enabled);
  EXPECT_EQ(a.effects.contact.distance, b.effects.contact.distance);
  EXPECT_EQ(a.effects.contact.stiffness, b.effects.contact.stiffness);
  EXPECT_EQ(a.observables.curvature_threshold, b.observables.curvature_threshold);
  EXPECT_EQ(a.observables.onset_interpolation, b.observables.onset_interpolation);
}

// Every key, each with a value different from its default.
const char* const kFullScene = R"(geometry:
  width: 12.0
  height: 8.0
  thickness:
    base: 0.3
    amplitude: 0.1
    period: 4.0
mesh:
  level: 14
  cells_x: 256
  gray_cells: 6
  grading: 1.5
  max_aspect: 20
materials:
  gray:
    E: 5.0
    nu: 0.3
  white:
    E: 2.0
    nu: 0.0
growth:
  start: 1.1
  stop: 3.0
  step: 0.02
  min_step: 1.0e-5
  stop_after_onset: 4
effects:
  noise:
    enabled: false
    kind: band_limited
    amplitude: 0.14
    min_wavelength: 3.5
    seed: 18446744073709551615
    redraw_each_step: true
solver:
  newton:
    abs_tolerance: 1.0e-10
    rel_tolerance: 1.0e-12
    max_iterations: 40
    line_search: polynomial
    descent: false
    descent_max_iterations: 50
  linear:
    method: cg
    tolerance: 0.001
    max_iterations: 1000
    restart: 30
  multigrid:
    smoother: chebyshev
    smoother_sweeps: 3
    drop_tolerance: 0.0
    drop_scheme: classical
    coarse_max_size: 1000
    max_levels: 6
output:
  fields_every: 0
observables:
  compute:
    - spectrum
    - curvature
  curvature_threshold: 1.5
  onset_interpolation: geometric
)";

// The message of the SceneError that parsing `yaml` (named bad.yaml) throws; "" if none.
std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(yaml, "bad.yaml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string source_file(const std::string& relative) { return std::string(GYRIFY_SOURCE_DIR) + "/" + relative; }

TEST(SceneDefaults, EmptyTextGivesTheDefaultsOfSceneHpp) {
  const Scene s = parse_scene("", "<string>");
  expect_same_scene(s, Scene{});
  EXPECT_EQ(s.source_path, "");
  EXPECT_EQ(s.source_text, "");
}

TEST(SceneDefaults, MatchTheSpec) {
  const Scene s = parse_scene("# only a comment\n", "<string>");
  EXPECT_EQ(s.materials.gray.E / s.materials.white.E, 3.0);  // docs/physics.md, Material and growth
  EXPECT_EQ(s.materials.gray.nu, 0.35);
  EXPECT_EQ(s.materials.white.nu, 0.35);
  EXPECT_EQ(s.growth.start, 1.0);  // docs/physics.md, Loading and boundary conditions
  EXPECT_EQ(s.growth.stop, 2.5);
  EXPECT_EQ(s.growth.step, 0.01);
  EXPECT_EQ(s.effects.noise.amplitude, 0.07);
  EXPECT_TRUE(s.effects.noise.enabled);
  EXPECT_FALSE(s.effects.noise.redraw_each_step);
  EXPECT_EQ(s.solver.newton.line_search, LineSearch::backtrack);  // docs/physics.md, Solving a growth step
}

TEST(SceneDefaults, EmptyBlocksKeepDefaults) {
  const Scene s = parse_scene("geometry:\nsolver:\n  newton:\n", "<string>");
  expect_same_scene(s, Scene{});
}

TEST(SceneParse, AllKeys) {
  const Scene s = parse_scene(kFullScene, "full.yaml");
  EXPECT_EQ(s.geometry.width, 12.0);
  EXPECT_EQ(s.geometry.height, 8.0);
  EXPECT_EQ(s.geometry.thickness.base, 0.3);
  EXPECT_EQ(s.geometry.thickness.amplitude, 0.1);
  EXPECT_EQ(s.geometry.thickness.period, 4.0);
  EXPECT_EQ(s.mesh.level, 14);
  EXPECT_EQ(s.mesh.cells_x, 256);
  EXPECT_EQ(s.mesh.gray_cells, 6);
  EXPECT_EQ(s.mesh.grading, 1.5);
  EXPECT_EQ(s.mesh.max_aspect, 20.0);
  EXPECT_EQ(s.materials.gray.E, 5.0);
  EXPECT_EQ(s.materials.gray.nu, 0.3);
  EXPECT_EQ(s.materials.white.E, 2.0);
  EXPECT_EQ(s.materials.white.nu, 0.0);
  EXPECT_EQ(s.growth.start, 1.1);
  EXPECT_EQ(s.growth.stop, 3.0);
  EXPECT_EQ(s.growth.step, 0.02);
  EXPECT_EQ(s.growth.min_step, 1.0e-5);
  EXPECT_FALSE(s.effects.noise.enabled);
  EXPECT_EQ(s.effects.noise.kind, NoiseKind::band_limited);
  EXPECT_EQ(s.effects.noise.amplitude, 0.14);
  EXPECT_EQ(s.effects.noise.min_wavelength, 3.5);
  EXPECT_EQ(s.effects.noise.seed, 18446744073709551615ull);
  EXPECT_TRUE(s.effects.noise.redraw_each_step);
  EXPECT_EQ(s.solver.newton.abs_tolerance, 1.0e-10);
  EXPECT_EQ(s.solver.newton.rel_tolerance, 1.0e-12);
  EXPECT_EQ(s.solver.newton.max_iterations, 40);
  EXPECT_EQ(s.solver.newton.line_search, LineSearch::polynomial);
  EXPECT_FALSE(s.solver.newton.descent);
  EXPECT_EQ(s.solver.newton.descent_max_iterations, 50);
  EXPECT_EQ(s.solver.linear.method, LinearMethod::cg);
  EXPECT_EQ(s.solver.linear.tolerance, 0.001);
  EXPECT_EQ(s.solver.linear.max_iterations, 1000);
  EXPECT_EQ(s.solver.linear.restart, 30);
  EXPECT_EQ(s.solver.multigrid.smoother, Smoother::chebyshev);
  EXPECT_EQ(s.solver.multigrid.smoother_sweeps, 3);
  EXPECT_EQ(s.solver.multigrid.drop_tolerance, 0.0);
  EXPECT_EQ(s.solver.multigrid.drop_scheme, DropScheme::classical);
  EXPECT_EQ(s.solver.multigrid.coarse_max_size, 1000);
  EXPECT_EQ(s.solver.multigrid.max_levels, 6);
  EXPECT_EQ(s.output.fields_every, 0);
  EXPECT_EQ(s.growth.stop_after_onset, 4);
  EXPECT_EQ(s.observables.compute, (std::vector<std::string>{"spectrum", "curvature"}));
  EXPECT_TRUE(s.observables.wants("curvature"));
  EXPECT_FALSE(s.observables.wants("thickness"));
  EXPECT_EQ(s.observables.curvature_threshold, 1.5);
  EXPECT_EQ(s.observables.onset_interpolation, OnsetInterpolation::geometric);
  EXPECT_EQ(s.source_text, kFullScene);
}

TEST(SceneParse, FlowMapsAndNumberForms) {
  const Scene s =
      parse_scene("materials: {gray: {E: +4, nu: .25}}\nsolver: {newton: {abs_tolerance: 2e-9}}\n", "<string>");
  EXPECT_EQ(s.materials.gray.E, 4.0);
  EXPECT_EQ(s.materials.gray.nu, 0.25);
  EXPECT_EQ(s.solver.newton.abs_tolerance, 2e-9);
}

TEST(SceneRoundTrip, AllKeysNonDefault) {
  const Scene s = parse_scene(kFullScene, "full.yaml");
  expect_same_scene(parse_scene(resolved_yaml(s), "resolved"), s);
}

// mesh.cells_across cannot go into kFullScene beside cells_x (one of the two): its own round trip.
TEST(SceneRoundTrip, CellsAcross) {
  const Scene s = parse_scene("mesh: {cells_across: 5, gray_cells: 7}\n", "across.yaml");
  EXPECT_EQ(s.mesh.cells_across, 5);
  expect_same_scene(parse_scene(resolved_yaml(s), "resolved"), s);
}

TEST(SceneRoundTrip, Defaults) {
  const Scene s;
  expect_same_scene(parse_scene(resolved_yaml(s), "resolved"), s);
}

TEST(SceneRoundTrip, DoublesNeedingAllDigits) {
  Scene s;
  s.geometry.thickness.base = 0.1 + 0.2;  // 0.30000000000000004
  s.geometry.thickness.amplitude = 0.1 / 3.0;
  s.geometry.thickness.period = 10.0 / 3.0;  // still divides 10 within 1e-9
  s.growth.min_step = 1.0 / 7.0e5;
  const Scene back = parse_scene(resolved_yaml(s), "resolved");
  expect_same_scene(back, s);
}

TEST(SceneRoundTrip, WritesEveryKeyOnce) {
  const std::string yaml = resolved_yaml(Scene{});
  for (const char* key : {"width:", "base:", "level:", "nu:", "min_step:", "redraw_each_step:",
                          "descent_max_iterations:", "drop_scheme: distance laplacian", "fields_every:"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  // Real numbers always have a '.' so that YAML 1.1 readers (PyYAML) see floats.
  EXPECT_NE(yaml.find("width: 10.0"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("abs_tolerance: 1.0e-08"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("min_step: 1.0e-04"), std::string::npos) << yaml;
}

TEST(SceneOverrides, ChangeValues) {
  const Scene s =
      parse_scene(kFullScene, "full.yaml",
                  {"mesh.level=16", "effects.noise.enabled=true", "solver.multigrid.drop_scheme=distance laplacian",
                   " geometry.height = 9.5", "growth.stop=2.0", "growth.stop=2.25"});
  EXPECT_EQ(s.mesh.level, 16);
  EXPECT_TRUE(s.effects.noise.enabled);
  EXPECT_EQ(s.solver.multigrid.drop_scheme, DropScheme::distance_laplacian);
  EXPECT_EQ(s.geometry.height, 9.5);
  EXPECT_EQ(s.growth.stop, 2.25);        // the last override wins
  EXPECT_EQ(s.mesh.cells_x, 256);        // untouched keys keep the file's values
  EXPECT_EQ(s.source_text, kFullScene);  // the text as read, before overrides
}

TEST(SceneOverrides, AddKeysAbsentFromTheFileAndWholeBlocks) {
  const Scene s = parse_scene("", "<string>", {"effects.noise={seed: 7, amplitude: 0.035}"});
  EXPECT_EQ(s.effects.noise.seed, 7u);
  EXPECT_EQ(s.effects.noise.amplitude, 0.035);
  EXPECT_TRUE(s.effects.noise.enabled);
}

// The energy descent's keys were called pseudo_transient(_max_iterations): the old names are read
// as the new ones, in a file and in --set, and written back under the new names.
TEST(SceneRenamedKeys, OldNamesAreReadAsTheNewOnes) {
  const Scene s = parse_scene("solver:\n  newton:\n    pseudo_transient: false\n", "old.yaml",
                              {"solver.newton.pseudo_transient_max_iterations=70"});
  EXPECT_FALSE(s.solver.newton.descent);
  EXPECT_EQ(s.solver.newton.descent_max_iterations, 70);
  const std::string yaml = resolved_yaml(s);
  EXPECT_NE(yaml.find("descent: false"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("pseudo_transient"), std::string::npos) << yaml;
  EXPECT_EQ(error_of("solver:\n  newton:\n    descent: true\n    pseudo_transient: false\n"),
            "bad.yaml:4: solver.newton.descent: duplicate key (first given at bad.yaml:3); pseudo_transient is its "
            "old name");
  EXPECT_EQ(explain_keys("solver.newton.pseudo_transient").front().path, "solver.newton.descent");
}

TEST(SceneOverrides, AreValidated) {
  EXPECT_EQ(error_of("mesh:\n  level: 12\n", {"mesh.level=30"}),
            "--set mesh.level: mesh.level: must be in [4, 24] (got 30)");
  EXPECT_EQ(error_of("", {"mesh.levl=14"}), "--set mesh.levl: mesh.levl: unknown key (did you mean 'level'?)");
  EXPECT_EQ(error_of("", {"effects.noise.enabled=yes"}),
            "--set effects.noise.enabled: effects.noise.enabled: expected true or false (got 'yes')");
  EXPECT_EQ(error_of("", {"geometry.width=wide"}),
            "--set geometry.width: geometry.width: expected a finite number (got 'wide')");
  EXPECT_EQ(error_of("", {"mesh.level.x=1"}),
            "--set mesh.level.x: mesh.level.x: unknown key ('mesh.level' is a value, not a block)");
  EXPECT_EQ(error_of("", {"growth={step: 0.0}"}), "--set growth: growth.step: must be > 0 (got 0)");
  EXPECT_EQ(error_of("", {"mesh.level"}), "--set mesh.level: malformed override, expected key.path=value");
  EXPECT_EQ(error_of("", {"geometry.thickness.amplitude=0.5"}),
            "--set geometry.thickness.amplitude: geometry.thickness.amplitude: amplitude (0.5) must be "
            "< base (0.45) so that T(x) > 0");
}

TEST(SceneErrors, UnknownKeySuggestsTheClosest) {
  const std::string e = error_of("geometry:\n  width: 10\n  thicknes:\n    base: 0.4\n");
  EXPECT_EQ(e, "bad.yaml:3: geometry.thicknes: unknown key (did you mean 'thickness'?)");
  EXPECT_EQ(error_of("geometry:\n  widht: 10\n"), "bad.yaml:2: geometry.widht: unknown key (did you mean 'width'?)");
  EXPECT_EQ(error_of("geometry:\n  level: 10\n"),
            "bad.yaml:2: geometry.level: unknown key (did you mean 'mesh.level'?)");
  EXPECT_EQ(error_of("meshes:\n  level: 10\n"), "bad.yaml:1: meshes: unknown key (did you mean 'mesh'?)");
  EXPECT_EQ(error_of("colour: red\n"), "bad.yaml:1: colour: unknown key");
  EXPECT_EQ(error_of("mesh.level: 12\n"),
            "bad.yaml:1: mesh.level: unknown key (dotted paths are for --set; nest the keys in blocks)");
}

TEST(SceneErrors, WrongType) {
  EXPECT_EQ(error_of("geometry:\n  width: ten\n"), "bad.yaml:2: geometry.width: expected a finite number (got 'ten')");
  EXPECT_EQ(error_of("geometry:\n  width:\n    value: 10\n"),
            "bad.yaml:2: geometry.width: expected a number, got a map");
  EXPECT_EQ(error_of("geometry:\n  width: [10, 20]\n"), "bad.yaml:2: geometry.width: expected a number, got a list");
  EXPECT_EQ(error_of("geometry:\n  width: \"10\"\n"),
            "bad.yaml:2: geometry.width: expected a number, got the quoted string \"10\"");
  EXPECT_EQ(error_of("geometry:\n  width:\n"), "bad.yaml:2: geometry.width: missing value (expected a number)");
  EXPECT_EQ(error_of("mesh:\n  level: 12.5\n"), "bad.yaml:2: mesh.level: expected an integer (got '12.5')");
  EXPECT_EQ(error_of("mesh: 12\n"), "bad.yaml:1: mesh: expected a block of keys (a map), got '12'");
  EXPECT_EQ(error_of("effects:\n  noise:\n    seed: -1\n"), "bad.yaml:3: effects.noise.seed: must be >= 0 (got -1)");
  EXPECT_EQ(error_of("- 1\n- 2\n"), "bad.yaml:1: (top level): expected a block of keys (a map), got a list");
}

TEST(SceneErrors, BoolMustBeTrueOrFalse) {
  EXPECT_EQ(error_of("effects:\n  noise:\n    enabled: yes\n"),
            "bad.yaml:3: effects.noise.enabled: expected true or false (got 'yes')");
  EXPECT_EQ(error_of("solver:\n  newton:\n    descent: 1\n"),
            "bad.yaml:3: solver.newton.descent: expected true or false (got '1')");
}

TEST(SceneErrors, ThicknessBaseMustBePositive) {
  const char* yaml = "geometry:\n  width: 10\n  thickness:\n    base: -0.1\n";
  EXPECT_EQ(error_of(yaml), "bad.yaml:4: geometry.thickness.base: must be > 0 (got -0.1)");
  EXPECT_EQ(error_of("geometry:\n  thickness:\n    base: 0\n"),
            "bad.yaml:3: geometry.thickness.base: must be > 0 (got 0)");
}

TEST(SceneErrors, AmplitudeMustBeBelowBase) {
  EXPECT_EQ(error_of("geometry:\n  thickness:\n    base: 0.45\n    amplitude: 0.45\n"),
            "bad.yaml:4: geometry.thickness.amplitude: amplitude (0.45) must be < base (0.45) so that "
            "T(x) > 0");
}

TEST(SceneErrors, CortexMustFitInTheSlab) {
  EXPECT_EQ(error_of("geometry:\n  height: 0.5\n  thickness:\n    base: 0.4\n    amplitude: 0.2\n"),
            "bad.yaml:4: geometry.thickness.base: base (0.4) + amplitude (0.2) must be < height (0.5) "
            "so that the cortex fits in the slab (T(x) < H)");
}

TEST(SceneErrors, PoissonRatioBelowOneHalf) {
  EXPECT_EQ(error_of("materials:\n  white:\n    nu: 0.5\n"),
            "bad.yaml:3: materials.white.nu: must be in [0, 0.5) (got 0.5)");
  EXPECT_EQ(error_of("materials:\n  gray: {E: 3, nu: -0.1}\n"),
            "bad.yaml:2: materials.gray.nu: must be in [0, 0.5) (got -0.1)");
}

TEST(SceneErrors, GrowthStepMustBePositive) {
  EXPECT_EQ(error_of("growth:\n  start: 1.0\n  step: 0\n"), "bad.yaml:3: growth.step: must be > 0 (got 0)");
  EXPECT_EQ(error_of("growth:\n  step: -0.01\n"), "bad.yaml:2: growth.step: must be > 0 (got -0.01)");
  EXPECT_EQ(error_of("growth:\n  step: 0.01\n  min_step: 0.02\n"),
            "bad.yaml:3: growth.min_step: min_step (0.02) must be <= step (0.01)");
  EXPECT_EQ(error_of("growth:\n  start: 2\n  stop: 1.5\n"), "bad.yaml:3: growth.stop: stop (1.5) must be >= start (2)");
  EXPECT_EQ(error_of("growth:\n  step: 0.01\n  max_step: 0.025\n"),
            "bad.yaml:3: growth.max_step: max_step (0.025) must be 0 or a whole multiple of step (0.01)");
  EXPECT_EQ(error_of("growth:\n  step: 0.01\n  max_step: 0.005\n"),
            "bad.yaml:3: growth.max_step: max_step (0.005) must be 0 or a whole multiple of step (0.01)");
  EXPECT_EQ(error_of("growth:\n  max_step: 0.08\n"), "");
}

TEST(SceneErrors, PeriodMustDivideWidth) {
  EXPECT_EQ(error_of("geometry:\n  width: 10\n  thickness:\n    amplitude: 0.1\n    period: 3\n"),
            "bad.yaml:5: geometry.thickness.period: period (3) must divide width (10): width / period "
            "= 3.3333333333333335 is not an integer");
  // Only the width is set: the blame goes to it.
  EXPECT_EQ(error_of("geometry:\n  width: 15\n  thickness: {amplitude: 0.1}\n"),
            "bad.yaml:2: geometry.width: period (10) must divide width (15): width / period = 1.5 is "
            "not an integer");
  // With amplitude 0 the period does not matter.
  EXPECT_NO_THROW(parse_scene("geometry:\n  width: 15\n", "<string>"));
  EXPECT_NO_THROW(parse_scene("geometry: {width: 30, thickness: {amplitude: 0.1, period: 7.5}}", "<string>"));
}

TEST(SceneErrors, OtherRangesAndNames) {
  EXPECT_EQ(error_of("mesh:\n  cells_x: 2\n"),
            "bad.yaml:2: mesh.cells_x: must be 0 (resolution from mesh.level) or >= 4 (got 2)");
  EXPECT_EQ(error_of("mesh:\n  cells_across: 1\n"), "bad.yaml:2: mesh.cells_across: must be 0 (off) or >= 2 (got 1)");
  EXPECT_EQ(error_of("mesh:\n  cells_across: 65\n"), "bad.yaml:2: mesh.cells_across: must be in [0, 64] (got 65)");
  EXPECT_EQ(error_of("mesh:\n  cells_x: 100\n  cells_across: 4\n"),
            "bad.yaml:3: mesh.cells_across: set one of them: cells_across (4) fixes the columns itself, cells_x (100) "
            "would contradict it");
  EXPECT_EQ(error_of("solver:\n  linear:\n    tolerance: 1\n"),
            "bad.yaml:3: solver.linear.tolerance: must be in (0, 1) (got 1)");
  EXPECT_EQ(error_of("solver:\n  linear:\n    method: gmress\n"),
            "bad.yaml:3: solver.linear.method: must be one of auto, gmres, cg, direct (got 'gmress'); did you mean "
            "'gmres'?");
  EXPECT_EQ(error_of("effects:\n  noise:\n    kind: band\n"),
            "bad.yaml:3: effects.noise.kind: must be one of nodal, band_limited (got 'band')");
  // The band-limited field's mode count M = floor(width / (min_wavelength (T0 - A))) is bounded.
  EXPECT_EQ(
      error_of("geometry:\n  thickness: {base: 0.1, amplitude: 0.099999}\neffects:\n  noise: {kind: band_limited}\n"),
      "bad.yaml:2: geometry.thickness.amplitude: the band-limited field would need 4999999 modes (width / "
      "(min_wavelength (base - amplitude))), more than 65536");
  EXPECT_EQ(error_of("geometry:\n  thickness: {base: 0.1, amplitude: 0.09}\neffects:\n  noise: {kind: band_limited}\n"),
            "");
  EXPECT_EQ(error_of("solver:\n  multigrid:\n    drop_scheme: laplacian\n"),
            "bad.yaml:3: solver.multigrid.drop_scheme: must be one of distance laplacian, classical "
            "(got 'laplacian')");
}

TEST(SceneErrors, ObservableSelection) {
  EXPECT_EQ(Scene().observables.compute, ObservablesSpec::all());  // default: everything
  EXPECT_TRUE(parse_scene("observables: {compute: []}", "<string>").observables.compute.empty());
  EXPECT_EQ(error_of("observables:\n  compute: [curvature, spectra]\n"),
            "bad.yaml:2: observables.compute: must be one of contour_length, curvature, thickness, "
            "spectrum, self_intersections, folds, bifurcation (got 'spectra'); did you mean 'spectrum'?");
  EXPECT_EQ(error_of("observables:\n  compute: [curvature, curvature]\n"),
            "bad.yaml:2: observables.compute: lists 'curvature' twice");
  EXPECT_EQ(error_of("observables:\n  compute: curvature\n"),
            "bad.yaml:2: observables.compute: expected a list of names, e.g. [a, b] (got 'curvature')");
  EXPECT_EQ(error_of("observables:\n  compute: [[curvature]]\n"),
            "bad.yaml:2: observables.compute: expected a list of names, got an item that is a list");
  EXPECT_EQ(error_of("growth:\n  stop_after_onset: 3\nobservables:\n  compute: [spectrum]\n"),
            "bad.yaml:2: growth.stop_after_onset: needs theta_c, so observables.compute must list "
            "'curvature'");
  EXPECT_EQ(error_of("growth:\n  stop_after_onset: -1\n"),
            "bad.yaml:2: growth.stop_after_onset: must be >= 0 (got -1)");
  const Scene s = parse_scene("", "<string>", {"observables.compute=[thickness]"});
  EXPECT_EQ(s.observables.compute, (std::vector<std::string>{"thickness"}));
}

TEST(SceneErrors, AllProblemsOfAStageOnePerLine) {
  EXPECT_EQ(error_of("mesh:\n  level: 2\n  grading: 3\noutput:\n  fields_every: -1\n"),
            "bad.yaml:2: mesh.level: must be in [4, 24] (got 2)\n"
            "bad.yaml:3: mesh.grading: must be in [1, 2] (got 3)\n"
            "bad.yaml:5: output.fields_every: must be >= 0 (got -1)");
}

TEST(SceneErrors, DuplicateKey) {
  EXPECT_EQ(error_of("mesh:\n  level: 12\n  level: 13\n"),
            "bad.yaml:3: mesh.level: duplicate key (first given at bad.yaml:2)");
}

// Values in range that the arithmetic cannot work with (issue: never run what cannot end).
TEST(SceneErrors, NumericallyImpossibleValues) {
  EXPECT_EQ(error_of("growth:\n  step: 1e-320\n  min_step: 1e-320\n"),
            "bad.yaml:3: growth.min_step: min_step (1e-320) cannot change theta = 2.5 measurably in floating point "
            "(at least 1e-12 theta)\n"
            "bad.yaml:2: growth.step: the schedule would take inf steps (at most 1e+06)");
  EXPECT_EQ(error_of("growth:\n  step: 1e-7\n  min_step: 1e-7\n"),
            "bad.yaml:2: growth.step: the schedule would take 1.5e+07 steps (at most 1e+06)");
  const std::string tiny = error_of("materials:\n  gray: {E: 1e-300}\n");
  EXPECT_EQ(tiny.rfind("bad.yaml:2: materials.gray.E: must be in [1e-20, 1e+20] (got 1e-300)", 0), 0u) << tiny;
  EXPECT_NE(tiny.find("\nbad.yaml:2: materials.gray.E: the ratio gray / white (1e-300) must be in [1e-6, 1e6]"),
            std::string::npos)
      << tiny;
  EXPECT_EQ(error_of("materials:\n  white: {E: 1e-7}\n").rfind("bad.yaml:2: materials.white.E: the ratio", 0), 0u);
  EXPECT_EQ(error_of("materials:\n  gray: {E: 1e-6}\n  white: {E: 1.0}\n"), "");  // the bound itself
}

// Input that no scene needs is refused before it costs memory or time, with messages of
// bounded length: explicit YAML tags, a second document, very long keys, lists and overrides.
TEST(SceneErrors, InputLimits) {
  EXPECT_EQ(error_of("mesh:\n  level: !!str 10\n"),
            "bad.yaml:2: mesh.level: expected an integer, got a value tagged tag:yaml.org,2002:str");
  EXPECT_EQ(error_of("mesh:\n  level: 10\n---\nmesh:\n  level: 12\n"),
            "bad.yaml:4: a second YAML document: a scene is one document (remove the '---' or split the file)");
  const std::string key(300, 'k');
  EXPECT_EQ(error_of("mesh:\n  " + key + ": 1\n"), "bad.yaml:2: mesh: unknown key '" + key.substr(0, 60) +
                                                       "...' (300 characters): no key is longer than 64 characters");
  // Beyond 1024 characters YAML itself has no simple key.
  EXPECT_EQ(error_of("mesh:\n  " + std::string(100000, 'k') + ": 1\n"),
            "bad.yaml:2: YAML syntax error: illegal map value");
  std::string list = "observables:\n  compute: [curvature";
  for (int k = 0; k < 100; ++k) list += ", curvature";
  EXPECT_EQ(error_of(list + "]\n"), "bad.yaml:2: observables.compute: a list of 101 names (at most 64)");
  const std::string value(5000, '1');
  const std::string long_override = error_of("", {"mesh.level=" + value});
  EXPECT_EQ(long_override,
            "--set mesh.level=" + value.substr(0, 49) + "...: an override of 5011 characters (at most 4096)");
  EXPECT_LT(error_of("mesh:\n  level: " + std::string(200000, '7') + "\n").size(), 200u);
}

TEST(SceneErrors, YamlSyntax) {
  EXPECT_EQ(error_of("geometry:\n  width: 10\n   height: 10\n"), "bad.yaml:3: YAML syntax error: illegal map value");
  const std::string e = error_of("geometry:\n  width: [10,\nmesh: 1\n");
  EXPECT_EQ(e.rfind("bad.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find(": YAML syntax error: "), std::string::npos) << e;
}

TEST(SceneFiles, OversizedFileIsRefusedUnread) {
  const std::string path = ::testing::TempDir() + "gyrify_oversized_scene.yaml";
  {
    std::ofstream out(path);
    out << "mesh:\n  level: 10\n# " << std::string(2 << 20, 'x') << "\n";
  }
  try {
    load_scene(path);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": 2097173 bytes: at most 1048576 bytes are read");
  }
  std::remove(path.c_str());
}

TEST(SceneFiles, MissingFile) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.yaml: cannot open: No such file or directory");
  }
}

// A FIFO (or a device, or a folder) given as the scene is refused at once: opening a FIFO for
// reading would wait for a writer, and no stop signal would end that wait.
TEST(SceneFiles, AFifoIsRefusedWithoutBlocking) {
  const std::string path = ::testing::TempDir() + "gyrify_scene_fifo.yaml";
  std::remove(path.c_str());
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  try {
    load_scene(path);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": is a FIFO (named pipe), not a regular file");
  }
  std::remove(path.c_str());
  try {
    load_scene(::testing::TempDir());
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(": is a directory"), std::string::npos) << e.what();
  }
}

TEST(SceneFiles, Quickstart) {
  const std::string path = source_file("configs/scenes/quickstart.yaml");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.source_path, path);
  EXPECT_NE(s.source_text.find("amplitude: 0.08"), std::string::npos);
  EXPECT_EQ(s.geometry.width, 10.0);
  EXPECT_EQ(s.geometry.height, 10.0);
  EXPECT_EQ(s.geometry.thickness.base, 0.25);
  EXPECT_EQ(s.geometry.thickness.amplitude, 0.08);
  EXPECT_EQ(s.geometry.thickness.period, 10.0);
  EXPECT_EQ(s.mesh.level, 9);
  EXPECT_EQ(s.mesh.order, 2);  // the default order, its node lattice that of 2^11 bilinear cells
  EXPECT_EQ(s.mesh.gray_cells, 2);
  EXPECT_TRUE(s.effects.contact.enabled);
  EXPECT_EQ(s.growth.start, 1.0);
  EXPECT_EQ(s.growth.stop, 2.5);
  EXPECT_EQ(s.growth.step, 0.01);
  EXPECT_TRUE(s.effects.noise.enabled);
  EXPECT_EQ(s.effects.noise.amplitude, 0.07);
  EXPECT_EQ(s.effects.noise.seed, 1u);
  EXPECT_EQ(s.output.fields_every, 10);
  expect_same_scene(parse_scene(resolved_yaml(s), "resolved"), s);
}

TEST(SceneFiles, Homogeneous) {
  const Scene s = load_scene(source_file("configs/scenes/homogeneous.yaml"), {"mesh.level=13"});
  EXPECT_EQ(s.geometry.thickness.amplitude, 0.0);
  EXPECT_EQ(s.geometry.thickness.base, 0.25);
  EXPECT_EQ(s.geometry.width, 20.0);
  EXPECT_EQ(s.geometry.height, 20.0);
  EXPECT_EQ(s.mesh.level, 13);
  EXPECT_EQ(load_scene(source_file("configs/scenes/homogeneous.yaml")).mesh.level, 10);
}

TEST(SceneFiles, ErrorsNameTheFile) {
  const std::string path = source_file("configs/scenes/quickstart.yaml");
  try {
    load_scene(path, {"geometry.thickness.base=0.07"});
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    // The override made the file's amplitude (0.08) too large: reported at its line.
    EXPECT_EQ(std::string(e.what()).rfind(path + ":18: geometry.thickness.amplitude: ", 0), 0u) << e.what();
  }
}

}  // namespace
// The key table explains itself (gyrify check --explain): every key that resolved_yaml writes,
// with its type, its default as written there, its own range and a meaning.
TEST(SceneKeys, EveryKeyIsExplained) {
  const std::vector<KeyDescription> keys = scene_keys();
  const std::string resolved = resolved_yaml(Scene{});
  EXPECT_EQ(keys.size(), 66u);
  for (const KeyDescription& k : keys) {
    EXPECT_FALSE(k.meaning.empty()) << k.path;
    EXPECT_FALSE(k.type.empty()) << k.path;
    // The default is the value the resolved scene holds at that path, and a scene that sets only
    // this key to it is the default scene.
    YAML::Node node = YAML::Clone(YAML::Load(resolved));
    std::stringstream parts(k.path);
    for (std::string part; std::getline(parts, part, '.');) node = node[part];
    YAML::Emitter written;
    written << YAML::Flow << node;
    EXPECT_EQ(std::string(written.c_str()), k.default_value) << k.path;
    EXPECT_EQ(resolved_yaml(parse_scene("{}", "<string>", {k.path + "=" + k.default_value})), resolved) << k.path;
  }
  const KeyDescription nu = explain_keys("materials.gray.nu").front();
  EXPECT_EQ(nu.type, "number");
  EXPECT_EQ(nu.default_value, "0.35");
  EXPECT_EQ(nu.allowed, "in [0, 0.5)");
  const KeyDescription method = explain_keys("solver.linear.method").front();
  EXPECT_EQ(method.allowed, "one of auto, gmres, cg, direct");
  EXPECT_EQ(explain_keys("effects.noise.seed").front().type, "integer >= 0");
  EXPECT_EQ(explain_keys("solver.newton").size(), 6u);  // a block: all of its keys
  try {
    explain_keys("mesh.levl");
    FAIL() << "an unknown key was explained";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "mesh.levl: unknown key (did you mean 'level'?)");
  }
}

}  // namespace gyrify
