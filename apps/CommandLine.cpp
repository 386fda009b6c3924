#include "apps/CommandLine.hpp"

#include "apps/MemoryEstimate.hpp"

namespace gyrify {

namespace {
std::string default_output(const std::string& scene_path) {
  std::string name = scene_path.substr(scene_path.find_last_of('/') + 1);
  const auto dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name + ".h5";
}
}  // namespace

RunArguments parse_run_arguments(const std::vector<std::string>& args) {
  RunArguments a;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    auto value = [&](const char* flag) -> std::string {
      if (k + 1 >= args.size()) throw UsageError(std::string(flag) + " needs a value");
      return args[++k];
    };
    if (s == "-o" || s == "--output") {
      a.output_path = value("-o");
    } else if (s == "--set") {
      a.overrides.push_back(value("--set"));
    } else if (s.rfind("--set=", 0) == 0) {
      a.overrides.push_back(s.substr(6));
    } else if (s == "--from") {
      a.initial_state = value("--from");
    } else if (s == "--resume") {
      a.resume = true;
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (s == "--max-memory") {
      const std::string text = value("--max-memory");
      const auto bytes = parse_memory_size(text);
      if (!bytes) throw UsageError("--max-memory " + text + ": expected a size such as 512M, 8G or 1.5T");
      a.max_memory = *bytes;
    } else if (!s.empty() && s[0] == '-') {
      throw UsageError("unknown option " + s);
    } else if (a.scene_path.empty()) {
      a.scene_path = s;
    } else {
      throw UsageError("more than one scene given: " + a.scene_path + ", " + s);
    }
  }
  if (a.scene_path.empty()) throw UsageError("no scene file given");
  if (a.resume && !a.initial_state.empty()) throw UsageError("--resume and --from exclude each other");
  if (a.output_path.empty()) a.output_path = default_output(a.scene_path);
  return a;
}

}  // namespace gyrify
