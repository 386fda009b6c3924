// Sweep files: structure and types first (unknown keys, wrong kinds), then values (ranges,
// relations between axes); the points' scenes are checked when they are expanded
// (jobs/SweepPoints.hpp).
#include "jobs/SweepSpec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <regex>
#include <set>

#include "engine/files/SafeFiles.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "engine/scene/YamlChecks.hpp"

namespace gyrify {
namespace {

using yaml_check::integer;
using yaml_check::kind_of;
using yaml_check::number;
using yaml_check::Problems;

// A sweep's size: values per axis and points in all (what a SLURM array and the runner handle;
// clusters often allow less, MaxArraySize).
constexpr long long kMaxAxisValues = 100000;
constexpr double kMaxPoints = 100000;

// SLURM's own character sets: partition and account names (a partition list is comma-separated),
// the MPI plugin name, and a memory size (--mem: an integer with an optional K, M, G or T).
const std::regex kSlurmName(R"([A-Za-z0-9_.\-]+(,[A-Za-z0-9_.\-]+)*)");
const std::regex kSlurmMemory(R"([0-9]+[KMGT]?)");

// "" if `t` is a SLURM time limit [D-]HH:MM:SS with minutes and seconds below 60 (and hours
// below 24 when days are given), else what is wrong.
std::string time_problem(const std::string& t) {
  static const std::regex format(R"((?:(\d{1,4})-)?(\d{1,4}):(\d{2}):(\d{2}))");
  std::smatch m;
  if (!std::regex_match(t, m, format)) return "expected [D-]HH:MM:SS, got '" + t + "'";
  if (std::stoi(m[3]) >= 60 || std::stoi(m[4]) >= 60) return "minutes and seconds must be below 60, got '" + t + "'";
  if (m[1].matched && std::stoi(m[2]) >= 24) return "hours must be below 24 when days are given, got '" + t + "'";
  return "";
}

// Shortest decimal that reads back to the same double, after rounding away the last bits of
// from + k * step (0.1 + 2 * 0.1 is 0.30000000000000004; the sweep means 0.3).
std::string range_value(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// "file:line" of a node of the sweep file.
struct Locate {
  std::string path;
  std::string operator()(const YAML::Node& n) const { return path + ":" + std::to_string(n.Mark().line + 1); }
};

// The sbatch options the script writes itself (from the other resources keys, or needed for
// checkpoints and requeueing): resources.sbatch may not set them.
const std::set<std::string> kScriptOptions = {"array", "ntasks", "time",      "partition",   "account",    "mem",
                                              "chdir", "output", "open-mode", "requeue",     "signal",     "job-name",
                                              "nodes", "error",  "wrap",      "mem-per-cpu", "mem-per-gpu"};

// "" if `option` is an sbatch option "--name" or "--name=value" that the script may carry on an
// #SBATCH line, else what is wrong.
std::string sbatch_problem(const std::string& option) {
  static const std::regex format(R"(--([a-z][a-z0-9-]*)(=([^\s'"`$\\;]+))?)");
  std::smatch m;
  if (!std::regex_match(option, m, format))
    return "expected --name or --name=value (no spaces, quotes, $, ` or \\), got '" + option + "'";
  // sbatch takes any unambiguous abbreviation (--tim= is --time=): a name that begins one of the
  // script's own options is refused too.
  const std::string name = m[1];
  for (const std::string& own : kScriptOptions)
    if (own.rfind(name, 0) == 0)
      return "--" + name + (own == name ? "" : " (--" + own + ")") + " is written from the sweep itself (resources)";
  return "";
}

// A list of strings, each passing `problem_of` ("" when fine).
template <class Check>
std::vector<std::string> string_list(const YAML::Node& x, const std::string& name, const Locate& at, Problems& problems,
                                     Check problem_of) {
  std::vector<std::string> out;
  if (!x.IsSequence()) {
    problems.add(at(x), name, "expected a list of strings, got " + kind_of(x));
    return out;
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::string item = name + "[" + std::to_string(k) + "]";
    if (!x[k].IsScalar()) {
      problems.add(at(x[k]), item, "expected a string, got " + kind_of(x[k]));
    } else if (const std::string bad = problem_of(x[k].Scalar()); !bad.empty()) {
      problems.add(at(x[k]), item, bad);
    } else {
      out.push_back(x[k].Scalar());
    }
  }
  return out;
}

// A line of shell for the script: one line, printable, not an #SBATCH line (those must come
// before the first command: resources.sbatch).
std::string setup_problem(const std::string& line) {
  if (line.empty() || line.size() > 1000) return "expected a line of 1 to 1000 characters";
  for (const char c : line)
    if (c == '\n' || c == '\r' || c == '\0') return "expected one line";
  if (line.rfind("#SBATCH", 0) == 0) return "an #SBATCH line belongs in resources.sbatch (validated there)";
  if (line.back() == '\\') return "ends in a backslash, which would join it to the srun line";
  return "";
}

// The resources block (a map): each key validated, SLURM's formats and character sets included.
void parse_resources(const YAML::Node& v, const Locate& at, SweepResources& r, Problems& problems) {
  const std::set<std::string> resource_keys = {"ranks",    "time",        "partition", "account", "memory", "mpi",
                                               "throttle", "signal_lead", "nodes",     "setup",   "sbatch"};
  for (const auto& f : v) {
    const std::string fk = f.first.Scalar();
    const std::string name = "resources." + fk;
    const YAML::Node& x = f.second;
    if (!resource_keys.count(fk)) {
      problems.add(at(f.first), name,
                   "unknown key (expected ranks, time, partition, account, memory, mpi, throttle, signal_lead, nodes, "
                   "setup or sbatch)");
    } else if (fk == "ranks" || fk == "throttle" || fk == "signal_lead" || fk == "nodes") {
      const auto n = integer(x);
      const long long lo = fk == "ranks" ? 1 : 0;
      if (!n || *n < lo || *n > 100000)
        problems.add(at(x), name, "must be an integer in [" + std::to_string(lo) + ", 100000], got " + kind_of(x));
      else
        (fk == "ranks" ? r.ranks : fk == "throttle" ? r.throttle : fk == "nodes" ? r.nodes : r.signal_lead) = int(*n);
    } else if (fk == "setup") {
      r.setup = string_list(x, name, at, problems, setup_problem);
    } else if (fk == "sbatch") {
      r.sbatch = string_list(x, name, at, problems, sbatch_problem);
    } else if (!x.IsScalar()) {
      problems.add(at(x), name, "expected a single value, got " + kind_of(x));
    } else if (fk == "time") {
      if (const std::string bad = time_problem(x.Scalar()); !bad.empty())
        problems.add(at(x), name, bad);
      else
        r.time = x.Scalar();
    } else if (!std::regex_match(x.Scalar(), fk == "memory" ? kSlurmMemory : kSlurmName)) {
      problems.add(at(x), name,
                   (fk == "memory" ? "expected a size such as 4000M or 16G (SLURM --mem), got "
                                   : "expected a SLURM name (letters, digits, _ . -; a list with commas), got ") +
                       kind_of(x));
    } else {
      (fk == "partition" ? r.partition : fk == "account" ? r.account : fk == "memory" ? r.memory : r.mpi) = x.Scalar();
    }
  }
  if (r.nodes > r.ranks)
    problems.add(at(v), "resources.nodes",
                 "more nodes (" + std::to_string(r.nodes) + ") than ranks (" + std::to_string(r.ranks) + ")");
}

// `scene:` a file next to the sweep file, or an inline scene (kept with its lines' offset, so that
// scene messages name lines of the sweep file).
void parse_scene_entry(const YAML::Node& key, const YAML::Node& v, const std::string& text, const Locate& at,
                       SweepSpec& spec, Problems& problems) {
  if (v.IsScalar()) {
    const std::filesystem::path p = std::filesystem::path(at.path).parent_path() / v.Scalar();
    FileText file = read_regular_file(p.string(), kMaxSceneBytes);
    if (!file.problem.empty()) {
      problems.add(at(key), "scene", "cannot open the scene file " + p.string() + ": " + file.problem);
    } else {
      spec.scene_text = std::move(file.text);
      spec.scene_origin = p.lexically_normal().string();
    }
    return;
  }
  if (!v.IsMap()) {
    problems.add(at(key), "scene", "expected a scene file name or an inline scene (a map), got " + kind_of(v));
    return;
  }
  // The block's own lines: those after `scene:` indented deeper than it; a flow map on the key's
  // line is re-emitted.
  const std::size_t key_line = std::size_t(key.Mark().line);
  if (v.Mark().line == key.Mark().line) {  // flow style: scene: {...}
    YAML::Emitter out;
    out << v;
    spec.scene_text = std::string(out.c_str()) + "\n";
    spec.scene_line_offset = int(key_line);
  } else {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    const std::size_t column = std::size_t(key.Mark().column);
    std::string block;
    for (std::size_t l = key_line + 1; l < lines.size(); ++l) {
      const auto first = lines[l].find_first_not_of(' ');
      if (first != std::string::npos && lines[l][first] != '#' && first <= column) break;
      block += lines[l] + "\n";
    }
    spec.scene_text = block;
    spec.scene_line_offset = int(key_line) + 1;
  }
  spec.scene_origin = kInlineScene;
}

// A value of `set:` or of an axis as the text of a --set override: a scalar as written, a list
// (or a map) in YAML's flow form, so that they take every value a scene takes.
std::string override_value(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter flow;
  flow << YAML::Flow << v;
  return flow.c_str();
}

// `set:` key.path: value pairs applied to every point.
void parse_set(const YAML::Node& key, const YAML::Node& v, const Locate& at, SweepSpec& spec, Problems& problems) {
  if (!v.IsMap()) {
    problems.add(at(key), "set", "expected a map of key.path: value, got " + kind_of(v));
    return;
  }
  for (const auto& s : v) {
    if (s.second.IsNull()) {
      problems.add(at(s.first), "set." + s.first.Scalar(), "has no value");
      continue;
    }
    spec.fixed.push_back(s.first.Scalar() + "=" + override_value(s.second));
    spec.fixed_where.push_back(at(s.first));
  }
}

// An axis' `range:` ({from, to, count} or {from, to, step}) as its values; false on a problem.
bool parse_range(const YAML::Node& r, const std::string& name, const Locate& at, SweepAxis& axis, Problems& problems) {
  if (!r.IsMap()) {
    problems.add(at(r), name + ".range", "expected {from, to, count} or {from, to, step}, got " + kind_of(r));
    return false;
  }
  for (const auto& f : r) {
    const std::string fk = f.first.Scalar();
    if (fk != "from" && fk != "to" && fk != "count" && fk != "step")
      problems.add(at(f.first), name + ".range." + fk, "unknown key (expected from, to, count or step)");
  }
  const auto from = number(r["from"]), to = number(r["to"]);
  if (!from || !to) {
    problems.add(at(r), name + ".range", "from and to must be numbers");
    return false;
  }
  if (bool(r["count"]) == bool(r["step"])) {
    problems.add(at(r), name + ".range", "give exactly one of count and step");
    return false;
  }
  if (r["count"]) {
    const auto count = integer(r["count"]);
    if (!count || *count < 1 || *count > kMaxAxisValues || (*count == 1 && *from != *to)) {
      problems.add(at(r["count"]), name + ".range.count",
                   "must be an integer in [2, " + std::to_string(kMaxAxisValues) + "] (1 only with from = to), got " +
                       kind_of(r["count"]));
      return false;
    }
    for (long long k = 0; k < *count; ++k)
      axis.values.push_back(range_value(*count == 1 ? *from : *from + (*to - *from) * double(k) / double(*count - 1)));
    return true;
  }
  const auto step = number(r["step"]);
  if (!step || *step <= 0 || *to < *from) {
    problems.add(at(r["step"]), name + ".range.step", "must be a number > 0 with to >= from");
    return false;
  }
  const double values = std::floor((*to - *from) / *step + 1e-9) + 1;
  if (!(values <= double(kMaxAxisValues))) {
    problems.add(at(r["step"]), name + ".range.step", "gives more than " + std::to_string(kMaxAxisValues) + " values");
    return false;
  }
  const long long n = (long long)values;
  for (long long k = 0; k < n; ++k) axis.values.push_back(range_value(*from + double(k) * *step));
  return true;
}

// One entry of `axes:`; nullopt on a problem.
std::optional<SweepAxis> parse_axis(const YAML::Node& a, std::size_t i, const Locate& at, Problems& problems) {
  const std::string name = "axes[" + std::to_string(i) + "]";
  if (!a.IsMap()) {
    problems.add(at(a), name, "expected {key: ..., values: [...]} or {key: ..., range: {...}}, got " + kind_of(a));
    return std::nullopt;
  }
  SweepAxis axis;
  axis.where = at(a);
  for (const auto& f : a) {
    const std::string fk = f.first.Scalar();
    if (fk != "key" && fk != "values" && fk != "range")
      problems.add(at(f.first), name + "." + fk, "unknown key (expected key, values or range)");
  }
  if (!a["key"] || !a["key"].IsScalar() || a["key"].Scalar().empty()) {
    problems.add(at(a), name + ".key", "missing: the scene key path (or A_over_T0) this axis varies");
    return std::nullopt;
  }
  axis.key = a["key"].Scalar();
  if (bool(a["values"]) == bool(a["range"])) {
    problems.add(at(a), name, "give exactly one of values (a list) and range ({from, to, count} or {from, to, step})");
    return std::nullopt;
  }
  const YAML::Node vals = a["values"];
  if (!vals) return parse_range(a["range"], name, at, axis, problems) ? std::optional(axis) : std::nullopt;
  if (!vals.IsSequence() || vals.size() == 0) {
    problems.add(at(vals), name + ".values", "expected a non-empty list, got " + kind_of(vals));
    return std::nullopt;
  }
  for (const auto& x : vals) {
    if (x.IsNull())
      problems.add(at(x), name + ".values", "a value is missing");
    else
      axis.values.push_back(override_value(x));
  }
  return axis;
}

void parse_axes(const YAML::Node& key, const YAML::Node& v, const Locate& at, SweepSpec& spec, Problems& problems) {
  if (!v.IsSequence() || v.size() == 0) {
    problems.add(at(key), "axes", "expected a non-empty list of axes, got " + kind_of(v));
    return;
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (auto axis = parse_axis(v[i], i, at, problems)) spec.axes.push_back(std::move(*axis));
}

// One top-level key of the sweep file (known, not a duplicate).
void parse_entry(const std::string& key, const YAML::Node& k, const YAML::Node& v, const std::string& text,
                 const Locate& at, SweepSpec& spec, Problems& problems) {
  if (key == "scene") {
    parse_scene_entry(k, v, text, at, spec, problems);
  } else if (key == "set") {
    parse_set(k, v, at, spec, problems);
  } else if (key == "axes") {
    parse_axes(k, v, at, spec, problems);
  } else if (key == "combine") {
    if (!v.IsScalar() || (v.Scalar() != "product" && v.Scalar() != "zip"))
      problems.add(at(v), key, "must be product or zip, got " + kind_of(v));
    else
      spec.combine = v.Scalar();
  } else if (key == "output") {
    if (!v.IsScalar() || v.Scalar().empty())
      problems.add(at(v), key, "expected a folder name, got " + kind_of(v));
    else
      spec.output = v.Scalar();
  } else if (key == "resources") {
    if (!v.IsMap())
      problems.add(at(v), key, "expected a map, got " + kind_of(v));
    else
      parse_resources(v, at, spec.resources, problems);
  }
}

// Relations between the axes: distinct keys, A/T0 in [0, 1) and not with A, the point count,
// equal lengths for zip.
void check_axes(const SweepSpec& spec, Problems& problems) {
  std::set<std::string> keys;
  bool fraction = false, amplitude = false;
  for (const SweepAxis& a : spec.axes) {
    if (!keys.insert(current_key_path(a.key)).second) problems.add(a.where, a.key, "two axes vary the same key");
    fraction |= a.key == kAmplitudeFraction;
    amplitude |= a.key == "geometry.thickness.amplitude";
    if (a.key == kAmplitudeFraction) {
      for (const std::string& v : a.values) {
        const auto x = yaml_check::parse_whole<double>(v);
        if (!x || !(*x >= 0.0 && *x < 1.0))
          problems.add(a.where, a.key, "values must be numbers in [0, 1) (A < T0), got " + v);
      }
    }
  }
  if (fraction && amplitude)
    problems.add(spec.axes.front().where, "axes", "A_over_T0 and geometry.thickness.amplitude both set the amplitude");
  double points = spec.combine == "zip" ? double(spec.axes.front().values.size()) : 1.0;
  if (spec.combine != "zip")
    for (const SweepAxis& a : spec.axes) points *= double(a.values.size());
  if (points > kMaxPoints)
    problems.add(spec.axes.front().where, "axes",
                 "the sweep would have " + std::to_string((long long)points) + " points (at most " +
                     std::to_string((long long)kMaxPoints) + ")");
  if (spec.combine == "zip")
    for (const SweepAxis& a : spec.axes)
      if (a.values.size() != spec.axes.front().values.size())
        problems.add(a.where, a.key,
                     "combine: zip needs axes of equal length (" + std::to_string(a.values.size()) + " values here, " +
                         std::to_string(spec.axes.front().values.size()) + " in the first)");
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& path) {
  SweepSpec spec;
  spec.path = path;
  spec.text = text;
  spec.name = std::filesystem::path(path).stem().string();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SweepError(path + (e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1)) +
                     ": YAML syntax error: " + e.msg);
  }
  const Locate at{path};
  Problems problems;
  if (!root.IsMap()) throw SweepError(path + ":1: (top level): expected a map of sweep keys, got " + kind_of(root));
  const std::set<std::string> top = {"scene", "set", "axes", "combine", "output", "resources"};
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>("");
    if (!top.count(key))
      problems.add(at(kv.first), key, "unknown key (expected one of scene, set, axes, combine, output, resources)");
    else if (!seen.insert(key).second)
      problems.add(at(kv.first), key, "duplicate key");
    else
      parse_entry(key, kv.first, kv.second, text, at, spec, problems);
  }
  for (const char* required : {"scene", "axes", "output"})
    if (!seen.count(required)) problems.add(path + ":1", required, "missing (a sweep needs scene, axes and output)");
  problems.throw_if_any<SweepError>();
  check_axes(spec, problems);
  problems.throw_if_any<SweepError>();
  return spec;
}

SweepSpec load_sweep(const std::string& path) {
  const FileText file = read_regular_file(path, kMaxSceneBytes);
  if (!file.problem.empty()) throw SweepError(path + ": " + file.problem);
  return parse_sweep(file.text, path);
}

}  // namespace gyrify
