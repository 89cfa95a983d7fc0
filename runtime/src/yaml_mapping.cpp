#include <fourlegs/runtime/yaml_mapping.hpp>

#include <stdexcept>

namespace fourlegs::runtime {

namespace {

[[noreturn]] void report(const KeyFailure& fail, const YAML::Node& at, const std::string& key,
                         const std::string& what) {
  fail(at, key, what);
  throw std::logic_error("read_mapping: the failure handler returned for '" + key + "' " + what);
}

}  // namespace

void read_mapping(const YAML::Node& map, const std::string& prefix, const std::map<std::string, KeyHandler>& handlers,
                  const KeyFailure& fail, const std::string& unknown) {
  if (!map.IsMap()) report(fail, map, prefix.empty() ? "(top level)" : prefix, "must be a mapping of keys to values");
  std::map<std::string, int> seen_at_line;
  for (const auto& entry : map) {
    const int line = entry.first.Mark().line + 1;
    if (!entry.first.IsScalar()) {
      report(fail, entry.first, prefix.empty() ? "(top level)" : prefix,
             "has a key at line " + std::to_string(line) + " that is not a plain word; write key: value");
    }
    const std::string name = entry.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (const auto first = seen_at_line.find(name); first != seen_at_line.end()) {
      report(
          fail, entry.first, key,
          "is given twice, at lines " + std::to_string(first->second) + " and " + std::to_string(line) + "; keep one");
    }
    seen_at_line.emplace(name, line);
    const auto handler = handlers.find(name);
    if (handler == handlers.end()) {
      std::string known;
      for (const auto& [candidate, unused] : handlers) known += (known.empty() ? "" : ", ") + candidate;
      report(fail, entry.first, key, unknown + " (known here: " + known + ")");
    }
    handler->second(entry.second, key);
  }
}

}  // namespace fourlegs::runtime
