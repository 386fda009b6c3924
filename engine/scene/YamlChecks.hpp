// The validation kit of every YAML input the program reads, scenes (engine/scene/SceneLoader.cpp)
// and sweep files (jobs/SweepSpec.cpp), so that both report problems the same way:
//   * one line per problem, "<where>: <key.path>: <what is wrong>", all of a stage together;
//   * a value quoted the same way (control characters escaped, long values cut);
//   * numbers and integers read by the same rules (whole text, locale-independent, a leading
//     '+' allowed, quoted scalars are strings, not numbers);
//   * the near name suggested for a misspelt one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <optional>
#include <string>
#include <vector>

namespace gyrify::yaml_check {

inline constexpr std::size_t kShownValueLength = 60;  // characters of a value quoted in a message

// Collects one line per problem; throw_if_any throws them all together as one Error.
class Problems {
 public:
  void add(const std::string& where, const std::string& path, const std::string& what) {
    lines_.push_back(where + ": " + (path.empty() ? "" : path + ": ") + what);
  }
  bool empty() const { return lines_.empty(); }
  std::string text() const;
  template <class Error>
  void throw_if_any() const {
    if (!empty()) throw Error(text());
  }

 private:
  std::vector<std::string> lines_;
};

// What a node is, for a message: "a map", "a list", "nothing" or the quoted scalar.
std::string kind_of(const YAML::Node& v);

// "" when `v` is a scalar that may hold a value of the `expected` kind, else what is wrong.
// Quoted scalars are strings in YAML, so they are refused where a number or flag is expected.
std::string scalar_problem(const YAML::Node& v, const std::string& expected, bool quoted_ok);

// Whole-text parse with std::from_chars; a leading '+' is allowed.
template <class T>
std::optional<T> parse_whole(std::string text) {
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

// An unquoted scalar that reads as a finite number / an integer; nullopt otherwise.
std::optional<double> number(const YAML::Node& v);
std::optional<long long> integer(const YAML::Node& v);

// Shortest decimal form that reads back to the same double: "0.45", "30", "1e-08".
std::string format_number(double v);

// The candidate closest to `name` (case-insensitive edit distance, a transposition one edit),
// if close enough to be a plausible typo.
std::optional<std::string> nearest(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace gyrify::yaml_check
