#pragma once
// A sweep plan (docs/sweeps.md): a base match config and the variants to play it in, each over a
// list of seeds and repeats. Every variant's config is the base with the plan's and the
// variant's settings merged over it, checked by the match config's own reader, so a typo in a
// plan is an error naming the plan file, the line and the key, before any match starts.

#include <fourlegs/runtime/config.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fourlegs::sweep {

class PlanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How every task of an sbatch array asks for its share of a node (slurm: in the plan).
struct SlurmSettings {
  int cpus_per_task = 2;                // a match is ten processes; two cores give it ~8x real time
  std::string time_limit = "01:00:00";  // per match (sbatch --time)
  std::string partition;                // empty: the cluster's default
  std::string mem;                      // e.g. "2G"; empty: the cluster's default
  int max_parallel = 0;                 // tasks running at once (--array=...%N); 0: no limit
  std::string setup;                    // shell lines each task runs first (module load, ...)
};

struct Variant {
  std::string name;              // a word: A-Z a-z 0-9 _ -
  int line = 0;                  // where the plan defines it
  std::string config_yaml;       // the merged match config, as the launcher reads it
  runtime::MatchConfig config;   // the same, parsed
  std::filesystem::path script;  // a controller script, absolute; empty: none
  std::vector<std::uint32_t> seeds;
  int repeats = 1;
};

// One match of the sweep: variant, seed and repeat, and its run folder under the sweep's.
struct RunSpec {
  int index = 0;  // place in Plan::runs(), the sbatch array index
  std::string variant;
  std::uint32_t seed = 0;
  int repeat = 0;             // 0-based
  std::filesystem::path dir;  // relative: <variant>/seed-<seed>[-r<repeat+1>]
};

struct Plan {
  std::filesystem::path file;  // absolute
  std::string name;
  std::vector<Variant> variants;
  bool video = false;   // match.avi per run
  bool record = false;  // match.mcap per run (about 19 MB a full match)
  int jobs = 1;         // --jobs' default for the local engine
  SlurmSettings slurm;

  // Every match, variant by variant, seed by seed, repeat by repeat.
  std::vector<RunSpec> runs() const;
  const Variant* find_variant(const std::string& variant_name) const;
};

// Throws PlanError ("<file>:<line>: '<key>' ...") for an unknown key, a bad value, a base config
// or script that cannot be read, or a variant whose config the match config reader refuses.
Plan load_plan(const std::filesystem::path& file);
// As load_plan, for a plan's text; relative paths in it are taken from `dir`.
Plan parse_plan(const std::string& text, const std::string& source, const std::filesystem::path& dir);

// "1-20", "3": the seeds a plan's seed item names; nullopt for anything else.
std::optional<std::vector<std::uint32_t>> parse_seed_item(const std::string& text);

}  // namespace fourlegs::sweep
