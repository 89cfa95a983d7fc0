#include <fourlegs/league/robot_id.hpp>
#include <fourlegs/runtime/yaml_mapping.hpp>
#include <fourlegs/sweep/plan.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fourlegs::sweep {

namespace {

// Where a plan's words are: the plan file and a line, for every message.
struct Place {
  std::string source;
  std::string where(int line) const { return source + ":" + std::to_string(line); }
  std::string where(const YAML::Node& node) const { return where(node.Mark().line + 1); }
};

[[noreturn]] void fail(const Place& place, const YAML::Node& at, const std::string& key, const std::string& what) {
  throw PlanError(place.where(at) + ": '" + key + "' " + what);
}

template <class T>
T scalar(const Place& place, const YAML::Node& node, const std::string& key, const std::string& expected) {
  if (!node.IsScalar()) fail(place, node, key, "must be " + expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(place, node, key, "is '" + node.Scalar() + "', expected " + expected);
  }
}

int integer(const Place& place, const YAML::Node& node, const std::string& key, int low, int high) {
  const int value = scalar<int>(place, node, key, "an integer");
  if (value < low || value > high) {
    fail(place, node, key,
         "is " + std::to_string(value) + ", expected " + std::to_string(low) + " to " + std::to_string(high));
  }
  return value;
}

bool is_word(const std::string& text) {
  return !text.empty() && text.size() <= 64 && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
}

using Handler = runtime::KeyHandler;

void read_map(const Place& place, const YAML::Node& map, const std::string& prefix,
              const std::map<std::string, Handler>& handlers) {
  runtime::read_mapping(
      map, prefix, handlers,
      [&place](const YAML::Node& at, const std::string& key, const std::string& what) { fail(place, at, key, what); },
      "is not a plan setting");
}

std::vector<std::uint32_t> read_seeds(const Place& place, const YAML::Node& node, const std::string& key) {
  const std::string expected = "a seed (3), a range (1-20) or a list of them ([1-10, 15])";
  std::vector<std::uint32_t> seeds;
  auto add = [&](const YAML::Node& item) {
    const auto parsed = item.IsScalar() ? parse_seed_item(item.Scalar()) : std::nullopt;
    if (!parsed) fail(place, item, key, "has '" + (item.IsScalar() ? item.Scalar() : "?") + "', expected " + expected);
    for (const auto seed : *parsed) {
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
        fail(place, item, key, "names seed " + std::to_string(seed) + " twice; use repeats: for more matches a seed");
      }
      seeds.push_back(seed);
    }
  };
  if (node.IsSequence()) {
    for (const auto& item : node) add(item);
  } else {
    add(node);
  }
  if (seeds.empty()) fail(place, node, key, "names no seed; give " + expected);
  return seeds;
}

// Deep merge: `over`'s keys replace or extend `base`'s, mapping by mapping.
void merge_into(YAML::Node base, const YAML::Node& over) {
  for (const auto& entry : over) {
    const std::string key = entry.first.Scalar();
    YAML::Node target = base[key];
    if (target.IsMap() && entry.second.IsMap()) {
      merge_into(target, entry.second);
    } else {
      base[key] = YAML::Clone(entry.second);
    }
  }
}

// A config section of the plan, checked leaf by leaf by the match config's reader so an error
// names the plan's line; the sweep owns the seed and the domain of every match.
void check_config_leaves(const Place& place, const YAML::Node& node, const std::vector<std::string>& path) {
  if (!node.IsMap()) {
    std::string key;
    for (const auto& part : path) key += (key.empty() ? "" : ".") + part;
    fail(place, node, key.empty() ? "config" : key, "must be a mapping of match config sections (match, game, ...)");
  }
  for (const auto& entry : node) {
    std::vector<std::string> here = path;
    here.push_back(entry.first.IsScalar() ? entry.first.Scalar() : "?");
    const std::string key = [&] {
      std::string joined;
      for (std::size_t i = 1; i < here.size(); ++i) joined += (joined.empty() ? "" : ".") + here[i];
      return joined;
    }();
    if (key == "match.seed") fail(place, entry.first, "config." + key, "is set by the plan's seeds: remove it");
    if (key == "match.domain_id") {
      fail(place, entry.first, "config." + key, "is chosen by the sweep, a free one per match: remove it");
    }
    const bool teams = here.size() == 2 && here[1] == "teams";
    if (entry.second.IsMap() && !teams) {
      check_config_leaves(place, entry.second, here);
      continue;
    }
    // The leaf alone, in its sections, through the match config's reader.
    YAML::Node doc = YAML::Clone(entry.second);
    for (std::size_t i = here.size(); i-- > 1;) {
      YAML::Node parent(YAML::NodeType::Map);
      parent[here[i]] = doc;
      doc = parent;
    }
    YAML::Emitter out;
    out << doc;
    try {
      (void)runtime::parse_match_config(out.c_str(), place.where(entry.first));
    } catch (const runtime::ConfigError& e) {
      throw PlanError(e.what());
    }
  }
}

std::filesystem::path existing_file(const Place& place, const YAML::Node& node, const std::string& key,
                                    const std::filesystem::path& dir) {
  const auto text = scalar<std::string>(place, node, key, "a file path");
  if (text.empty()) return {};
  std::filesystem::path path = text;
  if (path.is_relative()) path = dir / path;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    fail(place, node, key,
         "is '" + text + "', which is not a file (" + path.string() + "; paths are from the plan's folder)");
  }
  return std::filesystem::weakly_canonical(path);
}

// The base config as a YAML mapping with its teams written out, so a variant's team settings
// change a team and never drop the other one.
YAML::Node base_node(const Place& place, const YAML::Node& at, const std::filesystem::path& base) {
  YAML::Node node(YAML::NodeType::Map);
  runtime::MatchConfig config;
  if (!base.empty()) {
    std::ifstream file(base);
    std::stringstream text;
    text << file.rdbuf();
    try {
      config = runtime::parse_match_config(text.str(), base.string());
      node = YAML::Load(text.str());
    } catch (const std::exception& e) {
      fail(place, at, "base", std::string("names a config that does not load: ") + e.what());
    }
  }
  if (!node["teams"]) {
    YAML::Node teams(YAML::NodeType::Map);
    for (const auto& team : config.teams) {
      YAML::Node settings(YAML::NodeType::Map);
      settings["robots"] = team.robots;
      settings["behaviour"] = std::string(league::behaviour_name(team.behaviour));
      teams[std::string(league::team_name(team.colour))] = settings;
    }
    node["teams"] = teams;
  }
  return node;
}

struct Defaults {
  std::filesystem::path base;
  YAML::Node base_at;
  YAML::Node config;  // the plan's config: over the base, under each variant's
  std::filesystem::path script;
  std::vector<std::uint32_t> seeds;
  int repeats = 1;
};

// The variant's match config: the base, the plan's and the variant's settings, its teams'
// behaviours; written as the launcher will read it and checked by the match config's reader.
void finish_variant(const Place& place, Variant& variant, const YAML::Node& config,
                    const std::map<std::string, std::string>& behaviours, const Defaults& defaults) {
  YAML::Node merged = base_node(place, defaults.base_at, defaults.base);
  merge_into(merged, config);
  for (const auto& [colour, word] : behaviours) {
    if (!merged["teams"][colour]) {
      throw PlanError(place.where(variant.line) + ": variant '" + variant.name + "' sets " + colour +
                      "'s behaviour, and the base config has no " + colour + " team; add it to the base");
    }
    merged["teams"][colour]["behaviour"] = word;
  }
  YAML::Emitter out;
  out << merged;
  variant.config_yaml = std::string(out.c_str()) + "\n";
  try {
    variant.config = runtime::parse_match_config(variant.config_yaml,
                                                 place.where(variant.line) + ": variant '" + variant.name + "'");
  } catch (const runtime::ConfigError& e) {
    throw PlanError(e.what());
  }
}

Variant read_variant(const Place& place, const YAML::Node& node, const Defaults& defaults,
                     const std::filesystem::path& dir, int position) {
  Variant variant;
  variant.line = node.Mark().line + 1;
  variant.seeds = defaults.seeds;
  variant.repeats = defaults.repeats;
  variant.script = defaults.script;
  const std::string prefix = "variants[" + std::to_string(position) + "]";
  YAML::Node config = YAML::Clone(defaults.config);
  if (!config.IsMap()) config = YAML::Node(YAML::NodeType::Map);
  std::map<std::string, std::string> behaviours;
  auto behaviour = [&](const std::string& colour) {
    return [&, colour](const YAML::Node& n, const std::string& k) {
      const auto word = scalar<std::string>(place, n, k, std::string(league::kBehaviourNames));
      if (!league::behaviour_from_name(word))
        fail(place, n, k, "is '" + word + "', expected " + std::string(league::kBehaviourNames));
      behaviours[colour] = word;
    };
  };
  read_map(
      place, node, prefix,
      {{"name",
        [&](const YAML::Node& n, const std::string& k) {
          variant.name = scalar<std::string>(place, n, k, "a name");
          if (!is_word(variant.name)) {
            fail(place, n, k, "is '" + variant.name + "', expected 1 to 64 of A-Z a-z 0-9 _ - (it names folders)");
          }
        }},
       {"blue", behaviour("blue")},
       {"red", behaviour("red")},
       {"config",
        [&](const YAML::Node& n, const std::string&) {
          check_config_leaves(place, n, {"config"});
          merge_into(config, n);
        }},
       {"script", [&](const YAML::Node& n, const std::string& k) { variant.script = existing_file(place, n, k, dir); }},
       {"seeds", [&](const YAML::Node& n, const std::string& k) { variant.seeds = read_seeds(place, n, k); }},
       {"repeats",
        [&](const YAML::Node& n, const std::string& k) { variant.repeats = integer(place, n, k, 1, 1000); }}});
  if (variant.name.empty()) fail(place, node, prefix, "has no name: give each variant a name (it names its folder)");
  finish_variant(place, variant, config, behaviours, defaults);
  return variant;
}

// A word made of a matrix value, for the variant's name: "thesis", "300", "goal" (a script's stem).
std::string name_part(const std::string& text) {
  std::string part;
  for (const char c : text) {
    part += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' ? c : '-';
  }
  return part;
}

// One value of a matrix dimension: its part of the variant's name and what it sets.
struct Choice {
  std::string name;
  std::function<void(Variant&, YAML::Node& config, std::map<std::string, std::string>& behaviours)> apply;
};

// A config.SECTION.KEY value: the leaf at that path, checked now with the value's line.
Choice config_choice(const Place& place, const YAML::Node& value, const std::string& dimension,
                     const std::string& key) {
  if (dimension == "config.match.seed" || dimension == "config.match.domain_id") {
    fail(place, value, key, "is the sweep's to set: remove it");
  }
  std::vector<std::string> path;
  std::stringstream parts(dimension.substr(std::string("config.").size()));
  for (std::string part; std::getline(parts, part, '.');) path.push_back(part);
  YAML::Node setting = YAML::Clone(value);
  std::reverse(path.begin(), path.end());  // wrapped from the key outwards
  for (const auto& section : path) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[section] = setting;
    setting = parent;
  }
  YAML::Emitter out;
  out << setting;
  try {
    (void)runtime::parse_match_config(out.c_str(), place.where(value));
  } catch (const runtime::ConfigError& e) {
    throw PlanError(e.what());
  }
  return {
      name_part(path.front()) + "-" + name_part(value.Scalar()),
      [setting](Variant&, YAML::Node& config, std::map<std::string, std::string>&) { merge_into(config, setting); }};
}

// `matrix:` every combination of its dimensions' values is a variant, named by them
// ("blue-thesis_half_duration_s-300"). A dimension is blue, red, script or config.SECTION.KEY.
std::vector<Variant> read_matrix(const Place& place, const YAML::Node& node, const Defaults& defaults,
                                 const std::filesystem::path& dir) {
  if (!node.IsMap() || node.size() == 0) {
    fail(place, node, "matrix", "must map a dimension (blue, red, script, config.SECTION.KEY) to a list of values");
  }
  std::vector<std::vector<Choice>> dimensions;
  for (const auto& entry : node) {
    const std::string dimension = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    const std::string key = "matrix." + dimension;
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      fail(place, entry.first, key, "must be a list of at least one value, e.g. [thesis, baseline]");
    }
    std::vector<Choice> choices;
    for (const auto& value : entry.second) {
      const auto text = scalar<std::string>(place, value, key, "a value");
      if (dimension == "blue" || dimension == "red") {
        if (!league::behaviour_from_name(text))
          fail(place, value, key, "has '" + text + "', expected " + std::string(league::kBehaviourNames));
        choices.push_back({dimension + "-" + name_part(text),
                           [dimension, text](Variant&, YAML::Node&, std::map<std::string, std::string>& behaviours) {
                             behaviours[dimension] = text;
                           }});
      } else if (dimension == "script") {
        const auto script = existing_file(place, value, key, dir);
        choices.push_back(
            {"script-" + name_part(script.stem().string()),
             [script](Variant& v, YAML::Node&, std::map<std::string, std::string>&) { v.script = script; }});
      } else if (dimension.rfind("config.", 0) == 0 && dimension.size() > std::string("config.").size()) {
        choices.push_back(config_choice(place, value, dimension, key));
      } else {
        fail(place, entry.first, key, "is not a matrix dimension (blue, red, script, or config.SECTION.KEY)");
      }
    }
    dimensions.push_back(std::move(choices));
  }
  std::vector<Variant> variants;
  std::vector<std::size_t> at(dimensions.size(), 0);
  for (bool more = true; more;) {
    Variant variant;
    variant.line = node.Mark().line + 1;
    variant.seeds = defaults.seeds;
    variant.repeats = defaults.repeats;
    variant.script = defaults.script;
    YAML::Node config = YAML::Clone(defaults.config);
    if (!config.IsMap()) config = YAML::Node(YAML::NodeType::Map);
    std::map<std::string, std::string> behaviours;
    for (std::size_t d = 0; d < dimensions.size(); ++d) {
      const Choice& choice = dimensions[d][at[d]];
      variant.name += (variant.name.empty() ? "" : "_") + choice.name;
      choice.apply(variant, config, behaviours);
    }
    if (variant.name.size() > 64) variant.name.resize(64);
    finish_variant(place, variant, config, behaviours, defaults);
    variants.push_back(std::move(variant));
    // The next combination: the last dimension turns fastest.
    more = false;
    for (std::size_t d = dimensions.size(); d-- > 0;) {
      if (++at[d] < dimensions[d].size()) {
        more = true;
        break;
      }
      at[d] = 0;
    }
  }
  return variants;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> parse_seed_item(const std::string& text) {
  auto number = [](const std::string& part) -> std::optional<std::uint32_t> {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) {
      return std::nullopt;
    }
    return static_cast<std::uint32_t>(std::stoul(part));
  };
  const auto dash = text.find('-');
  if (dash == std::string::npos) {
    const auto seed = number(text);
    if (!seed) return std::nullopt;
    return std::vector<std::uint32_t>{*seed};
  }
  const auto first = number(text.substr(0, dash));
  const auto last = number(text.substr(dash + 1));
  if (!first || !last || *last < *first || *last - *first >= 100000) return std::nullopt;
  std::vector<std::uint32_t> seeds;
  for (std::uint32_t seed = *first; seed <= *last; ++seed) seeds.push_back(seed);
  return seeds;
}

Plan parse_plan(const std::string& text, const std::string& source, const std::filesystem::path& dir) {
  const Place place{source};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw PlanError(place.where(e.mark.line + 1) + ": not valid YAML (column " + std::to_string(e.mark.column + 1) +
                    "): " + e.msg);
  }
  if (!root.IsMap()) {
    throw PlanError(source + ": is not a sweep plan: give a mapping with variants: (docs/sweeps.md)");
  }
  Plan plan;
  Defaults defaults;
  defaults.seeds = {1};
  defaults.config = YAML::Node(YAML::NodeType::Map);
  YAML::Node variants;
  YAML::Node matrix;
  bool has_variants = false;
  bool has_matrix = false;
  read_map(
      place, root, "",
      {{"name",
        [&](const YAML::Node& n, const std::string& k) {
          plan.name = scalar<std::string>(place, n, k, "a name");
          if (!is_word(plan.name)) fail(place, n, k, "is '" + plan.name + "', expected 1 to 64 of A-Z a-z 0-9 _ -");
        }},
       {"base",
        [&](const YAML::Node& n, const std::string& k) {
          defaults.base = existing_file(place, n, k, dir);
          defaults.base_at = n;
        }},
       {"seeds", [&](const YAML::Node& n, const std::string& k) { defaults.seeds = read_seeds(place, n, k); }},
       {"repeats",
        [&](const YAML::Node& n, const std::string& k) { defaults.repeats = integer(place, n, k, 1, 1000); }},
       {"script",
        [&](const YAML::Node& n, const std::string& k) { defaults.script = existing_file(place, n, k, dir); }},
       {"config",
        [&](const YAML::Node& n, const std::string&) {
          check_config_leaves(place, n, {"config"});
          defaults.config = YAML::Clone(n);
        }},
       {"video",
        [&](const YAML::Node& n, const std::string& k) { plan.video = scalar<bool>(place, n, k, "true or false"); }},
       {"record",
        [&](const YAML::Node& n, const std::string& k) { plan.record = scalar<bool>(place, n, k, "true or false"); }},
       {"jobs", [&](const YAML::Node& n, const std::string& k) { plan.jobs = integer(place, n, k, 1, 256); }},
       {"slurm",
        [&](const YAML::Node& n, const std::string& prefix) {
          auto& slurm = plan.slurm;
          auto text_of = [&](std::string& field) {
            return [&](const YAML::Node& v, const std::string& k) { field = scalar<std::string>(place, v, k, "text"); };
          };
          // What goes into an #SBATCH line must be one word of Slurm's syntax.
          auto slurm_word = [&](std::string& field, const char* pattern, const std::string& expected) {
            return [&field, &place, pattern, expected](const YAML::Node& v, const std::string& k) {
              field = scalar<std::string>(place, v, k, expected);
              if (!field.empty() && !std::regex_match(field, std::regex(pattern))) {
                fail(place, v, k, "is '" + field + "', expected " + expected);
              }
            };
          };
          read_map(
              place, n, prefix,
              {{"cpus_per_task", [&](const YAML::Node& v,
                                     const std::string& k) { slurm.cpus_per_task = integer(place, v, k, 1, 1024); }},
               {"time_limit", slurm_word(slurm.time_limit, R"((\d+-)?\d+(:\d+){0,2})",
                                         "a Slurm time limit such as 00:30:00, 90 or 1-00:00:00")},
               {"partition", slurm_word(slurm.partition, R"([A-Za-z0-9_.,-]+)", "a partition name (or names, a,b)")},
               {"mem", slurm_word(slurm.mem, R"(\d+[KMGT]?)", "a memory size such as 1G or 800M")},
               {"max_parallel", [&](const YAML::Node& v,
                                    const std::string& k) { slurm.max_parallel = integer(place, v, k, 0, 100000); }},
               {"setup", text_of(slurm.setup)}});
        }},
       {"variants",
        [&](const YAML::Node& n, const std::string&) {
          variants = n;
          has_variants = true;
        }},
       {"matrix", [&](const YAML::Node& n, const std::string&) {
          matrix = n;
          has_matrix = true;
        }}});
  if (has_variants && !variants.IsSequence()) {
    throw PlanError(place.where(variants) +
                    ": 'variants' must be a list of variants, each with a name (docs/sweeps.md)");
  }
  if ((!has_variants || variants.size() == 0) && !has_matrix) {
    throw PlanError(source +
                    ": 'variants' must be a list of at least one variant, each with a name, or give a matrix: "
                    "(docs/sweeps.md)");
  }
  if (plan.name.empty()) plan.name = std::filesystem::path(source).stem().string();
  if (!is_word(plan.name)) plan.name = "sweep";
  std::vector<Variant> all;
  int position = 0;
  if (has_variants) {
    for (const auto& node : variants) all.push_back(read_variant(place, node, defaults, dir, position++));
  }
  if (has_matrix) {
    for (auto& variant : read_matrix(place, matrix, defaults, dir)) all.push_back(std::move(variant));
  }
  for (auto& variant : all) {
    if (plan.find_variant(variant.name)) {
      throw PlanError(place.where(variant.line) + ": variant '" + variant.name +
                      "' is named twice; give every variant its own name");
    }
    plan.variants.push_back(std::move(variant));
  }
  return plan;
}

Plan load_plan(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw PlanError(file.string() + ": cannot open the sweep plan (check the path)");
  std::stringstream text;
  text << in.rdbuf();
  const auto absolute = std::filesystem::absolute(file);
  Plan plan = parse_plan(text.str(), file.string(), absolute.parent_path());
  plan.file = absolute;
  return plan;
}

std::vector<RunSpec> Plan::runs() const {
  std::vector<RunSpec> runs;
  for (const auto& variant : variants) {
    for (const auto seed : variant.seeds) {
      for (int repeat = 0; repeat < variant.repeats; ++repeat) {
        RunSpec run;
        run.index = static_cast<int>(runs.size());
        run.variant = variant.name;
        run.seed = seed;
        run.repeat = repeat;
        std::string leaf = "seed-" + std::to_string(seed);
        if (variant.repeats > 1) leaf += "-r" + std::to_string(repeat + 1);
        run.dir = std::filesystem::path(variant.name) / leaf;
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

const Variant* Plan::find_variant(const std::string& variant_name) const {
  for (const auto& variant : variants) {
    if (variant.name == variant_name) return &variant;
  }
  return nullptr;
}

}  // namespace fourlegs::sweep
