#pragma once
// How every fourlegs file (a match config, a sweep plan) reads a YAML mapping: each key to its
// handler. A key that is not a plain word, a key given twice (YAML would let the last one win in
// silence) and a key no handler knows are errors, each reported through `fail` with the node it
// is about (for its line) and the dotted key.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

namespace fourlegs::runtime {

using KeyHandler = std::function<void(const YAML::Node& value, const std::string& key)>;
// Must throw: read_mapping stops at the first error.
using KeyFailure = std::function<void(const YAML::Node& at, const std::string& key, const std::string& what)>;

// `prefix` is the mapping's own dotted key ("" at the top). `unknown` says what an unknown key
// is not: "is not a known setting" gives "'game.half_secs' is not a known setting (known here:
// half_duration_s, halves, ...)".
void read_mapping(const YAML::Node& map, const std::string& prefix, const std::map<std::string, KeyHandler>& handlers,
                  const KeyFailure& fail, const std::string& unknown = "is not a known setting");

}  // namespace fourlegs::runtime
