// The table of the scene keys: for each key its path, the Scene member it sets, its allowed
// values (an interval or a set of names), the rule it obeys with other keys (as words; the rule
// itself is checked in engine/scene/SceneLoader.cpp, check_relations) and its meaning. Reading,
// range checks, the resolved scene, `gyrify check --explain` and configs/README.md's key tables
// (tools/key_tables.py writes them from `gyrify check --explain --markdown`) all come from it.
// Internal to the scene loader: the public view is KeyDescription (SceneLoader.hpp).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/scene/Scene.hpp"

namespace gyrify {

// Allowed values of a numeric key: an interval, each end open or closed (infinite = no bound).
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  bool bounded() const { return lo != Interval{}.lo || hi != Interval{}.hi; }
};

inline Interval above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
inline Interval at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Interval closed_open(double lo, double hi) { return {lo, hi, false, true}; }
inline Interval open_open(double lo, double hi) { return {lo, hi, true, true}; }

using Names = std::vector<std::string>;

// A name-valued key whose member is an enum of Scene.hpp (ChoiceNames gives the names).
struct ChoiceSlot {
  void* member;
  int (*get)(const void* member);
  void (*set)(void* member, int index);
  const char* const* names;
  int count;

  const char* name() const { return names[get(member)]; }
};

using Slot = std::variant<double*, int*, std::uint64_t*, bool*, std::string*, Names*, ChoiceSlot>;

template <class T>
Slot slot_of(T& member) {
  if constexpr (std::is_enum_v<T>) {
    return ChoiceSlot{&member, [](const void* m) { return static_cast<int>(*static_cast<const T*>(m)); },
                      [](void* m, int i) { *static_cast<T*>(m) = static_cast<T>(i); }, ChoiceNames<T>::names,
                      ChoiceNames<T>::count};
  } else {
    return &member;
  }
}

struct SceneKey {
  std::string path;      // dotted YAML path, e.g. "geometry.thickness.base"
  Slot slot;             // the Scene member it sets
  Interval range;        // numeric keys
  Names choices;         // name-valued and list-of-names keys (empty = any; an enum's names)
  std::string relation;  // the rule with other keys, in words ("" = none)
  std::string meaning;
};

// Every key of `s` (slots into it), grouped by block in the order the resolved scene writes
// them (the keys of one block contiguous); the parameters of every registered material law
// follow their layer's `law` key.
std::vector<SceneKey> scene_key_table(Scene& s);

}  // namespace gyrify
