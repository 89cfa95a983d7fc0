#pragma once
// `fourlegs sweep summary DIR`: every match of a sweep read from its run folder (results.json),
// one row per variant with means and 95 % intervals, every pair of variants compared, a CSV of
// every match and two plots. Blue is the team a variant is about: "for" is blue's.

#include <fourlegs/sweep/stats.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::sweep {

// Missing: not played yet; Running: its folder's lock is held (a match is being played there).
enum class MatchStatus { Finished, Failed, Missing, Running };

// One match of the sweep as its run folder tells it.
struct MatchRow {
  std::string variant;
  std::uint32_t seed = 0;
  int repeat = 0;
  std::filesystem::path dir;  // relative to the sweep's folder
  MatchStatus status = MatchStatus::Missing;
  std::string reason;       // why it failed or is missing
  int goals_for = 0;        // blue's
  int goals_against = 0;    // red's
  double playing_s = 0;     // PLAYING time
  double one_attacker = 0;  // fractions of PLAYING time with exactly one, none, two or more
  double no_attacker = 0;   // blue robots announcing the attacker role
  double two_plus_attackers = 0;
  std::map<std::string, int> blue_penalties;  // per code
  std::map<std::string, int> red_penalties;
  int grabs = 0;  // blue's successful grabs
  int grab_attempts = 0;
  int stalls_over_10s = 0;
  double longest_still_s = 0;
  double game_s = 0;  // game time played (halves times half length)
  double wall_s = 0;
  double speed() const { return wall_s > 0 ? game_s / wall_s : 0.0; }
  int goal_difference() const { return goals_for - goals_against; }
  int blue_penalties_total() const;
};

// A run folder's results.json says the match ran to its end.
bool results_complete(const std::filesystem::path& results_json);
// The lock a match holds on its run folder while its launcher or any of its processes runs
// (DIR/.locks/<variant>/<seed folder>.lock), and whether some process holds it now.
std::filesystem::path run_lock_path(const std::filesystem::path& sweep_dir, const std::filesystem::path& run_dir);
bool run_locked(const std::filesystem::path& sweep_dir, const std::filesystem::path& run_dir);
// Reads <sweep>/<dir>/results.json into a row (status Missing or Failed, with the reason, when it
// cannot). `game_s` is the match's planned game time.
MatchRow read_match(const std::filesystem::path& sweep_dir, const std::string& variant, std::uint32_t seed, int repeat,
                    const std::filesystem::path& dir, double game_s);

struct VariantSummary {
  std::string name;
  int finished = 0;
  int failed = 0;
  int missing = 0;  // not played yet, or being played
  int wins = 0;
  int draws = 0;
  int losses = 0;
  Estimate goals_for;
  Estimate goals_against;
  Estimate goal_difference;
  Estimate one_attacker;  // fraction
  Estimate no_attacker;
  Estimate two_plus_attackers;
  Estimate blue_penalties;                    // all codes, per match
  std::map<std::string, Estimate> penalties;  // blue's, per code, per match
  Estimate grabs;                             // per match
  Estimate grab_success;                      // grabs / attempts, per match
  Estimate speed;
};

struct PairComparison {
  std::string a;
  std::string b;
  Comparison goal_difference;  // a minus b
};

struct SweepSummary {
  std::string name;
  std::vector<MatchRow> matches;  // in the plan's order
  std::vector<VariantSummary> variants;
  std::vector<PairComparison> comparisons;
  std::vector<std::string> penalty_codes;  // every code any blue match had
};

// The sweep's folder holds sweep.json (written by `fourlegs sweep`): its name, variants and runs.
// Throws std::runtime_error naming the file when there is no readable sweep.json.
SweepSummary summarise(const std::filesystem::path& sweep_dir);
SweepSummary summarise(std::string name, std::vector<MatchRow> matches, const std::vector<std::string>& variant_order);

// The variant table, the comparisons and the failed matches, as Markdown.
void print_summary(const SweepSummary& summary, std::ostream& out);
// <out>/matches.csv, <out>/variants.csv, <out>/goal_difference.png, <out>/attackers.png,
// <out>/summary.md; returns the paths written. Throws std::runtime_error when one cannot be.
std::vector<std::filesystem::path> write_summary_files(const SweepSummary& summary, const std::filesystem::path& out);

}  // namespace fourlegs::sweep
