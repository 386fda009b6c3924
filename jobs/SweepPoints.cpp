#include "jobs/SweepPoints.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "engine/files/SafeFiles.hpp"
#include "engine/io/OutputPath.hpp"
#include "engine/scene/SceneHash.hpp"
#include "engine/scene/SceneLoader.hpp"
#include "jobs/SlurmScript.hpp"

namespace gyrify {
namespace {

constexpr char kManifestHeader[] = "gyrify sweep manifest: written by gyrify sweep expand, do not edit";

// Why the existing file `path` is not one this sweep may replace (it does not begin as the
// program writes it), or "" (absent, empty, or the program's).
std::string not_the_sweeps(const std::string& path, const std::string& header) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, error)) ||
      std::filesystem::file_size(path, error) == 0 || file_starts_with(path, header))
    return "";
  return path + ": is not a file of a gyrify sweep; a sweep replaces only files it wrote itself";
}

// Rewrites the scene loader's messages so that they point into the sweep file: "--set <key>"
// becomes the line of the axis (or set: entry) that gave the value, "<inline scene>:N" the line
// of the sweep file.
std::string in_sweep_terms(const std::string& message, const SweepSpec& spec,
                           const std::map<std::string, std::string>& where_of_key, const std::string& point) {
  std::istringstream in(message);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const std::string set = "--set ";
    const std::string inline_origin = std::string(kInlineScene) + ":";
    if (line.rfind(set, 0) == 0) {
      const std::string rest = line.substr(set.size());
      const std::string key = rest.substr(0, rest.find(':'));
      const auto it = where_of_key.find(key);
      if (it != where_of_key.end()) line = it->second + ": " + point + ": " + rest.substr(rest.find(':') + 2);
    } else if (line.rfind(inline_origin, 0) == 0) {
      const std::string rest = line.substr(inline_origin.size());
      const int n = std::stoi(rest);
      line = spec.path + ":" + std::to_string(n + spec.scene_line_offset) + " (scene)" + rest.substr(rest.find(':')) +
             " [" + point + "]";
    } else {
      line += " [" + point + "]";
    }
    out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

}  // namespace

std::string describe_parameters(const SweepPoint& point) {
  std::string s;
  for (const auto& [k, v] : point.parameters) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s;
}

std::vector<SweepPoint> expand_sweep(const SweepSpec& spec, const std::string& version) {
  std::size_t count = spec.axes.front().values.size();
  if (spec.combine == "product") {
    count = 1;
    for (const SweepAxis& a : spec.axes) count *= a.values.size();
  }
  std::map<std::string, std::string> where_of_key;
  for (std::size_t k = 0; k < spec.fixed.size(); ++k)
    where_of_key[spec.fixed[k].substr(0, spec.fixed[k].find('='))] = spec.fixed_where[k];
  for (const SweepAxis& a : spec.axes)
    where_of_key[a.key == kAmplitudeFraction ? "geometry.thickness.amplitude" : a.key] = a.where;

  std::vector<SweepPoint> points;
  std::string problems;
  std::size_t invalid = 0;  // points with problems (the first few are reported)
  for (std::size_t i = 0; i < count; ++i) {
    SweepPoint p;
    p.index = int(i);
    std::size_t rest = i;
    std::vector<std::size_t> pick(spec.axes.size());
    for (std::size_t k = spec.axes.size(); k-- > 0;) {  // the last axis varies fastest
      const std::size_t n = spec.axes[k].values.size();
      pick[k] = spec.combine == "zip" ? i : rest % n;
      rest /= spec.combine == "zip" ? 1 : n;
    }
    std::vector<std::string> overrides = spec.fixed;
    std::string fraction;
    for (std::size_t k = 0; k < spec.axes.size(); ++k) {
      const SweepAxis& a = spec.axes[k];
      p.parameters.emplace_back(a.key, a.values[pick[k]]);
      if (a.key == kAmplitudeFraction)
        fraction = a.values[pick[k]];
      else
        overrides.push_back(a.key + "=" + a.values[pick[k]]);
    }
    const std::string label = "point " + std::to_string(i) + " (" + describe_parameters(p) + ")";
    try {
      if (!fraction.empty()) {  // A = fraction x the point's own T0
        // T0 of the point, read with no amplitude (the base scene's may not fit this T0)
        std::vector<std::string> flat = overrides;
        flat.push_back("geometry.thickness.amplitude=0");
        const Scene without = parse_scene(spec.scene_text, spec.scene_origin, flat);
        char amplitude[48];
        std::snprintf(amplitude, sizeof amplitude, "%.17g", std::stod(fraction) * without.geometry.thickness.base);
        overrides.push_back(std::string("geometry.thickness.amplitude=") + amplitude);
      }
      p.scene = parse_scene(spec.scene_text, spec.scene_origin, overrides);
      if (spec.scene_origin != kInlineScene) p.scene.source_path = spec.scene_origin;
      p.hash = scene_hash(p.scene, version);
      points.push_back(std::move(p));
    } catch (const SceneError& e) {
      if (++invalid <= 5)
        problems += (problems.empty() ? "" : "\n") + in_sweep_terms(e.what(), spec, where_of_key, label);
    }
  }
  if (invalid > 5) problems += "\n... and " + std::to_string(invalid - 5) + " more invalid points";
  if (!problems.empty()) throw SweepError(problems);
  return points;
}

std::string point_stem(const SweepSpec& spec, int index, std::size_t points) {
  int digits = 4;
  for (std::size_t n = 10000; n < points; n *= 10) ++digits;
  char name[32];
  std::snprintf(name, sizeof name, "%0*d", digits, index);
  return (std::filesystem::path(spec.output) / "points" / name).string();
}

std::string sweep_paths_problem(const SweepSpec& spec, std::size_t points, int only) {
  namespace fs = std::filesystem;
  const fs::path root(spec.output);
  std::vector<std::string> paths;
  if (only < 0) {
    for (const char* name : {"manifest.yaml", "manifest.yaml.tmp", "sweep.sbatch", "sweep.sbatch.tmp"})
      paths.push_back((root / name).string());
    for (const std::string& companion : output_companions((root / "phase_map.h5").string())) paths.push_back(companion);
  }
  const std::size_t first = only < 0 ? 0 : std::size_t(only), last = only < 0 ? points : first + 1;
  for (std::size_t i = first; i < last; ++i) {
    const std::string stem = point_stem(spec, int(i), points);
    for (const char* suffix : {".yaml", ".yaml.tmp", ".log"}) paths.push_back(stem + suffix);
    for (const std::string& companion : output_companions(stem + ".h5")) paths.push_back(companion);
  }
  for (const std::string& path : paths)
    if (std::string why = symbolic_link_below(spec.output, path); !why.empty())
      return why + " inside the sweep's output " + spec.output + ": a sweep writes only its own files there";
  const std::string scene_header = std::string("# ") + kResolvedSceneHeader;
  std::vector<std::pair<std::string, std::string>> replaced;  // what the sweep rewrites, with its header
  if (only < 0) {
    replaced.emplace_back((root / "manifest.yaml").string(), std::string("# ") + kManifestHeader);
    replaced.emplace_back((root / "sweep.sbatch").string(), kSlurmScriptHeader);
  }
  for (std::size_t i = first; i < last; ++i)
    replaced.emplace_back(point_stem(spec, int(i), points) + ".yaml", scene_header);
  for (const auto& [path, header] : replaced)
    if (std::string why = not_the_sweeps(path, header); !why.empty()) return why;
  return "";
}

void write_manifest(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& version) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(spec.output) / "points");
  YAML::Emitter out;
  out << YAML::Comment(kManifestHeader);
  out << YAML::BeginMap;
  out << YAML::Key << "sweep" << YAML::Value << fs::absolute(spec.path).lexically_normal().string();
  out << YAML::Key << "version" << YAML::Value << version;
  out << YAML::Key << "combine" << YAML::Value << spec.combine;
  out << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const SweepPoint& p : points) {
    const std::string stem = point_stem(spec, p.index, points.size());
    out << YAML::BeginMap << YAML::Key << "index" << YAML::Value << p.index;
    out << YAML::Key << "parameters" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [k, v] : p.parameters) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap;
    out << YAML::Key << "scene" << YAML::Value << "points/" + fs::path(stem + ".yaml").filename().string();
    out << YAML::Key << "result" << YAML::Value << "points/" + fs::path(stem + ".h5").filename().string();
    out << YAML::Key << "hash" << YAML::Value << p.hash << YAML::EndMap;
    // The point's scene as a file of its own (written only when it changed, so that its time
    // stamp tells when the point was last redefined).
    const std::string text = resolved_yaml(p.scene);
    const FileText old_text = read_regular_file(stem + ".yaml", kMaxSceneBytes);
    if (old_text.text != text) write_file_replacing(stem + ".yaml", text);
  }
  out << YAML::EndSeq << YAML::EndMap;
  write_file_replacing((fs::path(spec.output) / "manifest.yaml").string(), std::string(out.c_str()) + "\n");
}

}  // namespace gyrify
