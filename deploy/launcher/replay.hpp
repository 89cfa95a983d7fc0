#pragma once
// `fourlegs replay LOG`: a match log (match.mcap, docs/match-log.md) read back.
//   --info [--json]     what the log holds: channels and counts, the game time it spans, damage
//   --video FILE        the top-down match video again, rendered from the log's sim/world and gc/state
//   --summary FILE      the pictures of the match (score, attackers, localisation error, penalties)
//   --monitor [PORT]    the live monitor's page (docs/monitor.md) playing the match, with play,
//                       pause, speed and seek; Ctrl-C ends it
// A damaged log is reported (byte offset and record) and what could be read is still used.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace fourlegs::launcher {

struct ReplayOptions {
  std::filesystem::path log;
  bool info = false;
  bool json = false;
  std::filesystem::path video;
  std::filesystem::path summary;
  std::optional<int> monitor_port;
  double speed = 1.0;  // of game time, at the start
};

// 0: done and the log was whole; 1: done, but the log is damaged (what could be read was used),
// or the video could not be written; 2: the log cannot be opened, or no action was asked for.
int replay(const ReplayOptions& options, std::ostream& out, std::ostream& err);

// The summary pictures (monitor::MatchSummary) of the match in `log`, written to `png`. Returns
// why not, or nullopt when written (from a damaged log too: what could be read). With
// `localisation`, also its localisation figures per team (MatchSummary::localisation):
// {lost_cm, long_s, blue: {samples, median_cm, p95_cm, max_cm, longest_lost_s, long_lost_runs}, red}.
std::optional<std::string> write_summary(const std::filesystem::path& log, const std::filesystem::path& png,
                                         nlohmann::json* localisation = nullptr);

}  // namespace fourlegs::launcher
