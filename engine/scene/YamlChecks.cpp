#include "engine/scene/YamlChecks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace gyrify::yaml_check {

namespace {

// Edit distance with adjacent transpositions counted as one edit (optimal string alignment),
// case-insensitive.
std::size_t edit_distance(std::string a, std::string b) {
  auto lower = [](std::string& s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  lower(a);
  lower(b);
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string Problems::text() const {
  std::string text;
  for (const std::string& line : lines_) text += (text.empty() ? "" : "\n") + line;
  return text;
}

std::string kind_of(const YAML::Node& v) {
  if (v.IsMap()) return "a map";
  if (v.IsSequence()) return "a list";
  if (v.IsNull()) return "nothing";
  // Quoted on one line: control characters escaped, long values cut.
  const std::string& text = v.Scalar();
  std::string shown;
  for (char c : text.substr(0, kShownValueLength))
    shown += c == '\n' ? "\\n" : c == '\r' ? "\\r" : c == '\t' ? "\\t" : std::string(1, c);
  if (text.size() > kShownValueLength) return "'" + shown + "...' (" + std::to_string(text.size()) + " characters)";
  return "'" + shown + "'";
}

std::string scalar_problem(const YAML::Node& v, const std::string& expected, bool quoted_ok) {
  if (v.IsNull()) return "missing value (expected " + expected + ")";
  if (!v.IsScalar()) return "expected " + expected + ", got " + kind_of(v);
  if (!quoted_ok && v.Tag() == "!") return "expected " + expected + ", got the quoted string \"" + v.Scalar() + "\"";
  if (v.Tag() != "?" && v.Tag() != "!") return "expected " + expected + ", got a value tagged " + v.Tag();
  return "";
}

std::optional<double> number(const YAML::Node& v) {
  if (!v.IsScalar() || v.Tag() == "!") return std::nullopt;  // quoted: a string
  const auto x = parse_whole<double>(v.Scalar());
  if (!x || !std::isfinite(*x)) return std::nullopt;
  return x;
}

std::optional<long long> integer(const YAML::Node& v) {
  if (!v.IsScalar() || v.Tag() == "!") return std::nullopt;
  return parse_whole<long long>(v.Scalar());
}

std::string format_number(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::optional<std::string> nearest(const std::string& name, const std::vector<std::string>& candidates) {
  const std::size_t limit = 1 + name.size() / 4;
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace gyrify::yaml_check
