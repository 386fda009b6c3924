// Reads a Scene (engine/scene/Scene.hpp) from YAML, applies command-line overrides and validates
// every setting before any computation. Keys, types, defaults and ranges: configs/README.md.
//
// Every problem found is reported as one line
//     <where>: <key.path>: <what is wrong>
// where <where> is "<file>:<line>" (1-based) for a key in the file and "--set <key.path>" for an
// override. All problems of one stage (structure and types, then single-key ranges, then
// relations between keys) are reported together, one per line, in a single SceneError.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/scene/Scene.hpp"

namespace gyrify {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the YAML file at `path`, applies `overrides` ("key.path=value", e.g. "mesh.level=14",
// "effects.noise.enabled=false"; the value is read as YAML), validates, and returns the scene
// with defaults filled in. Sets source_path = path and source_text = the file as read.
// Throws SceneError ("<path>: why" when it is not a regular file of at most kMaxSceneBytes that
// can be read: a FIFO or a device is refused without waiting on it).
// The longest scene (or sweep) file read (configs/README.md, input limits): a scene is a few hundred
// bytes; this only stops input that no scene needs before it costs memory or time.
inline constexpr std::size_t kMaxSceneBytes = 1 << 20;

// The comment a resolved scene (resolved_yaml) begins with, after "# ".
inline constexpr char kResolvedSceneHeader[] = "resolved scene: every key with the value in force";

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Same from YAML text; `origin` names the text in messages (e.g. "<string>").
// Sets source_text = yaml_text and leaves source_path empty.
Scene parse_scene(const std::string& yaml_text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});

// One key of the scene, described for a reader (`gyrify check --explain KEY`).
struct KeyDescription {
  std::string path;           // dotted, e.g. "geometry.thickness.base"
  std::string type;           // number, integer, integer >= 0, true/false, name, list of names
  std::string default_value;  // as the resolved scene writes it
  std::string allowed;        // the key's own range or names, then its rule with other keys ("" = any)
  std::string meaning;        // from the key table (configs/README.md's tables are written from it)
};

// Every key, in the order the resolved scene writes them.
std::vector<KeyDescription> scene_keys();
// The key at `path` (or at the path it was renamed to: current_key_path), or every key of the
// block at `path` ("solver.newton"); throws SceneError ("<path>: unknown key (did you mean
// ...?)") if there is none.
std::vector<KeyDescription> explain_keys(const std::string& path);
// The path a key has now: `path` itself, or the new path of a renamed key (an old name a scene
// may still be written with, e.g. solver.newton.pseudo_transient -> solver.newton.descent).
std::string current_key_path(const std::string& path);

// Every key with the value in force, as YAML that parse_scene reads back to an equal scene
// (numbers are written with the fewest digits that read back to the same double).
std::string resolved_yaml(const Scene& scene);

}  // namespace gyrify
