// Scene loading in four stages, each reporting all of its problems at once:
//   1. structure: the YAML tree (plus overrides) is flattened to leaf key paths; unknown keys,
//      duplicate keys and blocks that are not maps are rejected;
//   2. types: each value is read into its Scene member (numbers, integers, true/false, names);
//   3. ranges: each value against its own allowed range or set of names;
//   4. relations between keys (thickness fits the slab, period divides width, ...).
// The key table (keys_of) is the single list of keys: reading, checking and resolved_yaml all
// walk it, so a key added there is parsed, validated and written back.
#include "engine/scene/SceneLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <variant>

#include "engine/files/SafeFiles.hpp"
#include "engine/material/MaterialLaws.hpp"
#include "engine/scene/SceneKeyTable.hpp"
#include "engine/scene/YamlChecks.hpp"

namespace gyrify {
namespace {

using yaml_check::format_number;
using yaml_check::kind_of;
using yaml_check::kShownValueLength;
using yaml_check::nearest;
using yaml_check::parse_whole;
using yaml_check::Problems;
using yaml_check::scalar_problem;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Input limits (configs/README.md) beside kMaxSceneBytes: these too only stop input that no
// scene needs before it costs memory or time.
constexpr std::size_t kMaxOverrideBytes = 4096;
constexpr std::size_t kMaxKeyLength = 64;  // the longest key path of the table is 45 characters
constexpr std::size_t kMaxListLength = 64;
constexpr double kMaxGrowthSteps = 1e6;
constexpr double kMaxNoiseModes = 65536;  // band-limited perturbation: cost per node grows with it
// Moduli: only their ratio matters to the solution, but the tangent, the tolerances and the noise
// scale with E; beyond these bounds the arithmetic loses the tangent (under- or overflow).
constexpr double kMinModulus = 1e-20, kMaxModulus = 1e20, kMaxModulusRatio = 1e6;

// ---------------------------------------------------------------- the key table (SceneKeyTable.hpp)

using Key = SceneKey;

std::vector<Key> keys_of(Scene& s) { return scene_key_table(s); }

// What a slot holds: the member a pointer points to, or the enum behind a ChoiceSlot.
template <class T>
T& held(T* member) {
  return *member;
}
const ChoiceSlot& held(const ChoiceSlot& choice) { return choice; }

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

std::string join_path(const std::string& block, const std::string& name) {
  return block.empty() ? name : block + "." + name;
}

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string last_part(const std::string& path) { return path.substr(path.rfind('.') + 1); }

// The key paths of the table: leaves (values) and blocks (maps; "" is the top level).
struct Schema {
  std::set<std::string> leaves;
  std::set<std::string> blocks;

  std::vector<std::string> children(const std::string& block) const {
    std::vector<std::string> names;
    for (const auto* set : {&leaves, &blocks})
      for (const std::string& p : *set)
        if (!p.empty() && parent_of(p) == block) names.push_back(last_part(p));
    return names;
  }
};

// Built again when a law has been registered since (its parameters are keys).
const Schema& schema() {
  static Schema built;
  static std::size_t laws = 0;
  if (built.blocks.empty() || laws != material_laws().size()) {
    built = Schema{};
    laws = material_laws().size();
    Scene scene;
    built.blocks.insert("");
    for (const Key& key : keys_of(scene)) {
      built.leaves.insert(key.path);
      for (std::string b = parent_of(key.path); !b.empty(); b = parent_of(b)) built.blocks.insert(b);
    }
  }
  return built;
}

// Keys renamed since scenes were written with them: the old path is read as the new one (in a
// file, a --set, a sweep's axes) and written back under the new name (current_key_path).
const std::map<std::string, std::string>& renamed_keys() {
  static const std::map<std::string, std::string> renamed = {
      {"solver.newton.pseudo_transient", "solver.newton.descent"},
      {"solver.newton.pseudo_transient_max_iterations", "solver.newton.descent_max_iterations"},
  };
  return renamed;
}

// ---------------------------------------------------------------- messages

// format_number with a '.' always ("10.0", "1.0e-08"): YAML 1.1 readers (PyYAML) take "1e-08"
// for a string and "10" for an integer.
std::string yaml_number(double v) {
  std::string text = format_number(v);
  if (std::isfinite(v) && text.find('.') == std::string::npos) text.insert(std::min(text.find('e'), text.size()), ".0");
  return text;
}

std::string describe(const Interval& r) {
  if (r.hi == kInf) return std::string(r.lo_open ? "> " : ">= ") + format_number(r.lo);
  return "in " + std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) +
         (r.hi_open ? ")" : "]");
}

// " (did you mean 'x'?)" for an unknown key path, or "". Looks first for a near name in the
// same block, then for the same name in another block (e.g. "geometry.level" -> "mesh.level").
std::string suggestion(const std::string& path) {
  const Schema& s = schema();
  // The first component that is not a block of the schema is the unknown one.
  std::string block;
  std::string name;
  for (const std::string& part : split_path(path)) {
    name = part;
    if (!s.blocks.count(join_path(block, part))) break;
    block = join_path(block, part);
  }
  const std::string reached = join_path(block, name);
  if (s.leaves.count(reached) && reached != path) return " ('" + reached + "' is a value, not a block)";
  if (auto near = nearest(name, s.children(block))) return " (did you mean '" + *near + "'?)";
  for (const std::string& leaf : s.leaves)
    if (last_part(leaf) == name) return " (did you mean '" + leaf + "'?)";
  return "";
}

// ---------------------------------------------------------------- stage 1: structure

struct Entry {
  YAML::Node value;
  std::string where;  // "<file>:<line>" or "--set <key.path>"
};
using FlatScene = std::map<std::string, Entry>;  // leaf key path -> its value
using Locate = std::function<std::string(const YAML::Node& key)>;

void add_node(const std::string& path, const YAML::Node& key, const YAML::Node& value, const Locate& locate,
              FlatScene& flat, Problems& problems);

// Adds the keys of a block (a YAML map; empty or null = all defaults).
void add_block(const std::string& block, const YAML::Node& key, const YAML::Node& value, const Locate& locate,
               FlatScene& flat, Problems& problems) {
  if (value.IsNull()) return;
  if (!value.IsMap()) {
    problems.add(locate(key), block.empty() ? "(top level)" : block,
                 "expected a block of keys (a map), got " + kind_of(value));
    return;
  }
  for (const auto& kv : value) {
    if (!kv.first.IsScalar()) {
      problems.add(locate(kv.first), block, "keys must be plain names, got " + kind_of(kv.first));
      continue;
    }
    if (kv.first.Scalar().size() > kMaxKeyLength) {
      problems.add(locate(kv.first), block.empty() ? "(top level)" : block,
                   "unknown key " + kind_of(kv.first) + ": no key is longer than " + std::to_string(kMaxKeyLength) +
                       " characters");
      continue;
    }
    // Dotted paths belong to --set only; in YAML, nesting is written with blocks.
    if (kv.first.Scalar().find('.') != std::string::npos) {
      problems.add(locate(kv.first), join_path(block, kv.first.Scalar()),
                   "unknown key (dotted paths are for --set; nest the keys in blocks)");
      continue;
    }
    add_node(join_path(block, kv.first.Scalar()), kv.first, kv.second, locate, flat, problems);
  }
}

// Adds the value at `path`: a leaf as it is (its type is checked in stage 2), a block key by key.
void add_node(const std::string& given, const YAML::Node& key, const YAML::Node& value, const Locate& locate,
              FlatScene& flat, Problems& problems) {
  const Schema& s = schema();
  const std::string path = current_key_path(given);
  if (s.leaves.count(path)) {
    const auto [it, inserted] = flat.emplace(path, Entry{value, locate(key)});
    if (!inserted)
      problems.add(locate(key), path,
                   "duplicate key (first given at " + it->second.where + ")" +
                       (given == path ? "" : "; " + last_part(given) + " is its old name"));
  } else if (s.blocks.count(path)) {
    add_block(path, key, value, locate, flat, problems);
  } else {
    problems.add(locate(key), path, "unknown key" + suggestion(path));
  }
}

YAML::Node parse_yaml(const std::string& text, const std::string& where) {
  try {
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1)
      throw SceneError(where + ":" + std::to_string(documents[1].Mark().line + 1) +
                       ": a second YAML document: a scene is one document (remove the '---' or split the file)");
    return documents.empty() ? YAML::Node() : documents.front();
  } catch (const YAML::Exception& e) {
    const std::string line = e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1);
    throw SceneError(where + line + ": YAML syntax error: " + e.msg);
  }
}

FlatScene flatten_file(const YAML::Node& root, const std::string& origin, Problems& problems) {
  const Locate at_line = [&origin](const YAML::Node& key) {
    return origin + ":" + std::to_string(key.Mark().line + 1);
  };
  FlatScene flat;
  add_block("", root, root, at_line, flat, problems);
  return flat;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// Applies "key.path=value" (value read as YAML; a block path takes a map) on top of `flat`.
void apply_override(const std::string& text, FlatScene& flat, Problems& problems) {
  if (text.size() > kMaxOverrideBytes) {
    problems.add("--set " + text.substr(0, kShownValueLength) + "...", "",
                 "an override of " + std::to_string(text.size()) + " characters (at most " +
                     std::to_string(kMaxOverrideBytes) + ")");
    return;
  }
  const auto eq = text.find('=');
  const std::string path = trimmed(text.substr(0, eq));
  if (eq == std::string::npos || path.empty()) {
    problems.add("--set " + text, "", "malformed override, expected key.path=value");
    return;
  }
  const Locate here = [where = "--set " + path](const YAML::Node&) { return where; };
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    problems.add(here(value), path, "YAML syntax error in value: " + e.msg);
    return;
  }
  FlatScene patch;
  add_node(path, value, value, here, patch, problems);
  for (auto& [leaf, entry] : patch) flat.insert_or_assign(leaf, entry);
}

// ---------------------------------------------------------------- stage 2: types

std::string read_value(const YAML::Node& v, double& out) {
  if (auto bad = scalar_problem(v, "a number", false); !bad.empty()) return bad;
  const auto value = parse_whole<double>(v.Scalar());
  if (!value || !std::isfinite(*value)) return "expected a finite number (got " + kind_of(v) + ")";
  out = *value;
  return "";
}

std::string read_value(const YAML::Node& v, int& out) {
  if (auto bad = scalar_problem(v, "an integer", false); !bad.empty()) return bad;
  const auto value = parse_whole<long long>(v.Scalar());
  if (!value) return "expected an integer (got " + kind_of(v) + ")";
  if (*value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max())
    return "integer out of range (got " + v.Scalar() + ")";
  out = static_cast<int>(*value);
  return "";
}

std::string read_value(const YAML::Node& v, std::uint64_t& out) {
  if (auto bad = scalar_problem(v, "an integer >= 0", false); !bad.empty()) return bad;
  const auto value = parse_whole<unsigned long long>(v.Scalar());
  if (!value) {
    if (parse_whole<long long>(v.Scalar())) return "must be >= 0 (got " + v.Scalar() + ")";
    return "expected an integer >= 0 (got " + kind_of(v) + ")";
  }
  out = *value;
  return "";
}

// Only the YAML 1.2 spellings true/false: yes/no/on/off are YAML 1.1 flags that other readers
// take as strings, so they are refused rather than guessed.
std::string read_value(const YAML::Node& v, bool& out) {
  if (auto bad = scalar_problem(v, "true or false", false); !bad.empty()) return bad;
  if (v.Scalar() != "true" && v.Scalar() != "false") return "expected true or false (got " + kind_of(v) + ")";
  out = v.Scalar() == "true";
  return "";
}

std::string read_value(const YAML::Node& v, std::string& out) {
  if (auto bad = scalar_problem(v, "a name", true); !bad.empty()) return bad;
  out = v.Scalar();
  return "";
}

// A list of names, written [a, b] or as a block list; [] is an empty list.
std::string read_value(const YAML::Node& v, Names& out) {
  if (!v.IsSequence()) return "expected a list of names, e.g. [a, b] (got " + kind_of(v) + ")";
  if (v.size() > kMaxListLength)
    return "a list of " + std::to_string(v.size()) + " names (at most " + std::to_string(kMaxListLength) + ")";
  Names names;
  for (const auto& item : v) {
    if (!item.IsScalar()) return "expected a list of names, got an item that is " + kind_of(item);
    names.push_back(item.Scalar());
  }
  out = std::move(names);
  return "";
}

// "" if `value` is one of `names` (or names is empty: any), else why not.
std::string name_problem(const Names& names, const std::string& value) {
  if (names.empty() || std::find(names.begin(), names.end(), value) != names.end()) return "";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  const auto near = nearest(value, names);
  return "must be one of " + list + " (got '" + value + "')" + (near ? "; did you mean '" + *near + "'?" : "");
}

template <class T>
std::string read_slot(const YAML::Node& v, T* member, const Key&) {
  return read_value(v, *member);
}

// A choice is checked against its names as it is read: its member can only hold one of them.
std::string read_slot(const YAML::Node& v, const ChoiceSlot& choice, const Key& key) {
  std::string name;
  if (auto bad = read_value(v, name); !bad.empty()) return bad;
  if (auto bad = name_problem(key.choices, name); !bad.empty()) return bad;
  const auto at = std::find(key.choices.begin(), key.choices.end(), name);
  choice.set(choice.member, int(at - key.choices.begin()));
  return "";
}

void read_values(const FlatScene& flat, Scene& scene, Problems& problems) {
  for (const Key& key : keys_of(scene)) {
    const auto it = flat.find(key.path);
    if (it == flat.end()) continue;  // default stays
    const std::string bad = std::visit([&](auto member) { return read_slot(it->second.value, member, key); }, key.slot);
    if (!bad.empty()) problems.add(it->second.where, key.path, bad);
  }
}

// ---------------------------------------------------------------- stages 3 and 4: values

// Where a key was given; the scene origin alone for a key left at its default.
std::string where_of(const std::string& path, const FlatScene& flat, const std::string& origin) {
  const auto it = flat.find(path);
  return it == flat.end() ? origin : it->second.where;
}

template <class Number>
std::string range_problem(const Key& key, Number* value) {
  if (!key.range.contains(static_cast<double>(*value)))
    return "must be " + describe(key.range) + " (got " + format_number(static_cast<double>(*value)) + ")";
  return "";
}

std::string range_problem(const Key&, std::uint64_t*) { return ""; }
std::string range_problem(const Key&, bool*) { return ""; }

std::string range_problem(const Key& key, std::string* value) { return name_problem(key.choices, *value); }
std::string range_problem(const Key&, const ChoiceSlot&) { return ""; }  // checked as read

std::string range_problem(const Key& key, Names* value) {
  std::set<std::string> seen;
  for (std::string& name : *value) {
    if (!seen.insert(name).second) return "lists '" + name + "' twice";
    if (auto bad = range_problem(key, &name); !bad.empty()) return bad;
  }
  return "";
}

void check_ranges(Scene& scene, const FlatScene& flat, const std::string& origin, Problems& problems) {
  for (const Key& key : keys_of(scene)) {
    const std::string bad = std::visit([&](auto member) { return range_problem(key, member); }, key.slot);
    if (!bad.empty()) problems.add(where_of(key.path, flat, origin), key.path, bad);
  }
}

// Rules that involve more than one key. A broken rule is reported at the first of its keys
// (in the order listed) that the scene sets, since that is the one the user wrote.
// Values in range that the arithmetic cannot work with.
template <class Report>
void check_numerics(const Scene& s, const Report& report) {
  const auto n = [](double v) { return format_number(v); };
  const GrowthSpec& g = s.growth;
  // theta + min_step must differ from theta in floating point by far more than rounding.
  if (g.min_step < 1e-12 * g.stop)
    report({"growth.min_step", "growth.step"}, "min_step (" + n(g.min_step) + ") cannot change theta = " + n(g.stop) +
                                                   " measurably in floating point (at least 1e-12 theta)");
  const double steps = (g.stop - g.start) / g.step;
  if (steps > kMaxGrowthSteps)
    report({"growth.step", "growth.stop"},
           "the schedule would take " + n(std::ceil(steps)) + " steps (at most " + n(kMaxGrowthSteps) + ")");
  for (const auto& [key, E] : {std::pair<const char*, double>{"materials.gray.E", s.materials.gray.E},
                               std::pair<const char*, double>{"materials.white.E", s.materials.white.E}})
    if (E < kMinModulus || E > kMaxModulus)
      report({key}, "must be in [" + n(kMinModulus) + ", " + n(kMaxModulus) + "] (got " + n(E) +
                        "): only the ratio of the moduli matters, and beyond these the tangent under- or overflows");
  const double ratio = s.materials.gray.E / s.materials.white.E;
  if (ratio > kMaxModulusRatio || ratio < 1.0 / kMaxModulusRatio)
    report({"materials.gray.E", "materials.white.E"}, "the ratio gray / white (" + n(ratio) +
                                                          ") must be in [1e-6, 1e6]: the tangent would be singular to "
                                                          "working precision");
}

// Each layer's law parameters, by the law's own check ("PARAM: why").
void check_law_parameters(const Scene& s, const FlatScene& flat, const std::string& origin, Problems& problems) {
  for (const auto& [layer, m] : {std::pair<std::string, const LayerMaterial*>{"materials.gray", &s.materials.gray},
                                 std::pair<std::string, const LayerMaterial*>{"materials.white", &s.materials.white}}) {
    const MaterialLawEntry* law = find_material_law(m->law);
    const auto given = m->parameters.find(m->law);
    const std::string problem =
        law == nullptr ? "" : law->check(m->E, m->nu, given == m->parameters.end() ? LawParameters{} : given->second);
    if (!problem.empty()) {
      const std::string key = layer + "." + m->law + "." + problem.substr(0, problem.find(':'));
      problems.add(where_of(key, flat, origin), key, problem.substr(problem.find(':') + 2));
    }
  }
}

// The growth schedule's keys against each other (report as in check_relations).
template <class Report>
void check_schedule(const GrowthSpec& g, Report& report) {
  const auto n = [](double v) { return format_number(v); };
  if (g.stop < g.start)
    report({"growth.stop", "growth.start"}, "stop (" + n(g.stop) + ") must be >= start (" + n(g.start) + ")");
  if (g.min_step > g.step)
    report({"growth.min_step", "growth.step"}, "min_step (" + n(g.min_step) + ") must be <= step (" + n(g.step) + ")");
  const double multiple = g.max_step / g.step;
  if (g.max_step > 0.0 && (multiple < 1.0 - 1e-9 || std::abs(multiple - std::round(multiple)) > 1e-6 * multiple))
    report({"growth.max_step", "growth.step"},
           "max_step (" + n(g.max_step) + ") must be 0 or a whole multiple of step (" + n(g.step) + ")");
}

void check_relations(const Scene& s, const FlatScene& flat, const std::string& origin, Problems& problems) {
  auto report = [&](std::initializer_list<const char*> keys, const std::string& what) {
    const char* blamed = *keys.begin();
    for (const char* k : keys)
      if (flat.count(k)) {
        blamed = k;
        break;
      }
    problems.add(where_of(blamed, flat, origin), blamed, what);
  };
  const auto n = [](double v) { return format_number(v); };
  const ThicknessSpec& t = s.geometry.thickness;

  // T(x) = base + amplitude sin(2 pi x / period) lies in [base - amplitude, base + amplitude].
  if (t.amplitude >= t.base)
    report({"geometry.thickness.amplitude", "geometry.thickness.base"},
           "amplitude (" + n(t.amplitude) + ") must be < base (" + n(t.base) + ") so that T(x) > 0");
  if (t.base + t.amplitude >= s.geometry.height)
    report({"geometry.thickness.base", "geometry.thickness.amplitude", "geometry.height"},
           "base (" + n(t.base) + ") + amplitude (" + n(t.amplitude) + ") must be < height (" + n(s.geometry.height) +
               ") so that the cortex fits in the slab (T(x) < H)");
  // The slab is periodic in x, so T and the growth field must be too; irrelevant (not checked)
  // when their amplitude is 0.
  const auto check_period = [&](const char* key, double amplitude, double period) {
    const double periods = s.geometry.width / period;
    if (amplitude != 0 && (std::round(periods) < 1 || std::abs(periods - std::round(periods)) > 1e-9 * periods))
      report({key, "geometry.width"}, "period (" + n(period) + ") must divide width (" + n(s.geometry.width) +
                                          "): width / period = " + n(periods) + " is not an integer");
  };
  check_period("geometry.thickness.period", t.amplitude, t.period);
  check_period("growth.field.period", s.growth.field.amplitude, s.growth.field.period);
  const double modes = s.geometry.width / (s.effects.noise.min_wavelength * (t.base - t.amplitude));
  if (s.effects.noise.kind == NoiseKind::band_limited && t.amplitude < t.base && !(modes <= kMaxNoiseModes))
    report({"effects.noise.min_wavelength", "geometry.thickness.amplitude", "geometry.width"},
           "the band-limited field would need " + n(std::floor(modes)) +
               " modes (width / (min_wavelength (base - amplitude))), more than " + n(kMaxNoiseModes));
  if (s.mesh.cells_x != 0 && s.mesh.cells_x < 4)
    report({"mesh.cells_x"},
           "must be 0 (resolution from mesh.level) or >= 4 (got " + std::to_string(s.mesh.cells_x) + ")");
  if (s.mesh.cells_across == 1) report({"mesh.cells_across"}, "must be 0 (off) or >= 2 (got 1)");
  if (s.mesh.cells_across > 0 && s.mesh.cells_x > 0)
    report({"mesh.cells_across", "mesh.cells_x"},
           "set one of them: cells_across (" + std::to_string(s.mesh.cells_across) +
               ") fixes the columns itself, cells_x (" + std::to_string(s.mesh.cells_x) + ") would contradict it");
  check_law_parameters(s, flat, origin, problems);
  if (s.growth.stop_after_onset > 0 && !s.observables.wants(schema::group::curvature))
    report({"growth.stop_after_onset", "observables.compute"},
           "needs theta_c, so observables.compute must list 'curvature'");
  check_schedule(s.growth, report);
  check_numerics(s, report);
}

// ---------------------------------------------------------------- writing

void emit(YAML::Emitter& out, double v) { out << yaml_number(v); }
void emit(YAML::Emitter& out, int v) { out << v; }
void emit(YAML::Emitter& out, std::uint64_t v) { out << v; }
void emit(YAML::Emitter& out, bool v) { out << (v ? "true" : "false"); }
void emit(YAML::Emitter& out, const std::string& v) { out << v; }
void emit(YAML::Emitter& out, const Names& v) { out << YAML::Flow << v; }
void emit(YAML::Emitter& out, const ChoiceSlot& v) { out << v.name(); }

// ---------------------------------------------------------------- describing

std::string type_of(double*) { return "number"; }
std::string type_of(int*) { return "integer"; }
std::string type_of(std::uint64_t*) { return "integer >= 0"; }
std::string type_of(bool*) { return "true/false"; }
std::string type_of(std::string*) { return "name"; }
std::string type_of(Names*) { return "list of names"; }
std::string type_of(const ChoiceSlot&) { return "name"; }

// The key's own range or names, then its rule with other keys.
std::string allowed_of(const Key& key) {
  std::string own;
  if (!key.choices.empty()) {
    for (const std::string& c : key.choices) own += (own.empty() ? "" : ", ") + c;
    own = (std::holds_alternative<Names*>(key.slot) ? "each one of " : "one of ") + own;
  }
  const bool numeric = std::holds_alternative<double*>(key.slot) || std::holds_alternative<int*>(key.slot);
  if (numeric && key.range.bounded()) own = describe(key.range);
  return own.empty() || key.relation.empty() ? own + key.relation : own + ", " + key.relation;
}

KeyDescription description_of(const Key& key) {
  KeyDescription d;
  d.path = key.path;
  d.type = std::visit([](auto member) { return type_of(member); }, key.slot);
  YAML::Emitter out;
  out << YAML::Flow;
  std::visit([&](auto member) { emit(out, held(member)); }, key.slot);
  d.default_value = out.c_str();
  d.allowed = allowed_of(key);
  d.meaning = key.meaning;
  return d;
}

std::string read_file(const std::string& path) {
  FileText file = read_regular_file(path, kMaxSceneBytes);
  if (!file.problem.empty()) throw SceneError(path + ": " + file.problem);
  return std::move(file.text);
}

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& origin, const std::vector<std::string>& overrides) {
  const YAML::Node root = parse_yaml(yaml_text, origin);
  Problems problems;
  FlatScene flat = flatten_file(root, origin, problems);
  for (const std::string& o : overrides) apply_override(o, flat, problems);
  Scene scene;
  read_values(flat, scene, problems);
  problems.throw_if_any<SceneError>();
  check_ranges(scene, flat, origin, problems);
  problems.throw_if_any<SceneError>();
  check_relations(scene, flat, origin, problems);
  problems.throw_if_any<SceneError>();
  scene.source_text = yaml_text;
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene scene = parse_scene(read_file(path), path, overrides);
  scene.source_path = path;
  return scene;
}

std::vector<KeyDescription> scene_keys() {
  Scene defaults;
  std::vector<KeyDescription> all;
  for (const Key& key : keys_of(defaults)) all.push_back(description_of(key));
  return all;
}

std::vector<KeyDescription> explain_keys(const std::string& given) {
  const std::string path = current_key_path(given);
  std::vector<KeyDescription> found;
  for (KeyDescription& d : scene_keys())
    if (d.path == path || d.path.rfind(path + ".", 0) == 0) found.push_back(std::move(d));
  if (found.empty()) throw SceneError(path + ": unknown key" + suggestion(path));
  return found;
}

std::string current_key_path(const std::string& path) {
  const auto it = renamed_keys().find(path);
  return it == renamed_keys().end() ? path : it->second;
}

std::string resolved_yaml(const Scene& scene) {
  Scene copy = scene;  // keys_of hands out mutable member pointers; they are only read here
  YAML::Emitter out;
  out << YAML::Comment(std::string(kResolvedSceneHeader) +
                       (scene.source_path.empty() ? std::string() : " (from " + scene.source_path + ")"));
  out << YAML::BeginMap;
  std::vector<std::string> open_blocks;  // outermost first
  for (const Key& key : keys_of(copy)) {
    std::vector<std::string> parts = split_path(key.path);
    const std::string name = parts.back();
    parts.pop_back();
    // Close the blocks this key is not in, open the ones it is in.
    std::size_t common = 0;
    while (common < open_blocks.size() && common < parts.size() && open_blocks[common] == parts[common]) ++common;
    for (std::size_t i = open_blocks.size(); i > common; --i) out << YAML::EndMap;
    open_blocks.resize(common);
    for (std::size_t i = common; i < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open_blocks.push_back(parts[i]);
    }
    out << YAML::Key << name << YAML::Value;
    std::visit([&](auto member) { emit(out, held(member)); }, key.slot);
  }
  for (std::size_t i = 0; i < open_blocks.size(); ++i) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace gyrify
