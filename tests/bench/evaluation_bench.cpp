// evaluation_bench: issue 7's evaluation. Plays N seeded full matches through the launcher
// (every robot, the controller and the simulator separate processes, lockstep), the thesis's
// team (blue) against the baseline (red), and prints per match and in total: the score, the
// fraction of playing time with exactly one blue attacker (and with none or two or more), the
// ball-holding penalties, the grab success rate, the stalls (issue 14: PLAYING time with the
// ball within 20 cm of one spot; the count over 10 s and the longest), the speed against real
// time, the agents' peak resident memory, and the robots that walked to their kick-off
// positions in READY by themselves (the READYs after goals and half time; the referee places
// the others at the READY limit), and blue's localisation against the truth (results.json's
// "localisation": the median and 95th percentile error of each match, and the runs of team
// messages more than 1 m off).
//
//   build/bin/evaluation_bench [matches=10] [half_secs=600] [keep_dir] [match config]
//
// A match config (e.g. deploy/config/reality_gap.yaml, the reality gap on) is passed to every
// match; without one they are the default match.
//
// The run folders (logs, results.json) go to a temp folder removed at the end, or to keep_dir,
// kept, when it is given (game_controller.log names every penalty with where it happened).
//
// Targets (issue 7): the thesis's team wins at least 8 of 10; exactly one attacker at least
// 90 % of playing time; no ball-holding penalties; at least 5 times faster than real time;
// every agent under 100 MB resident; (issue 14) no stall over 20 s; and at least 90 % of the
// robots judged at the ends of READY in place by themselves; blue's median localisation error at
// most 10 cm and its 95th percentile at most 40 cm in every match, no error over 1 m lasting
// more than 3 s, and at most one illegal-defender or leaving call a match. Each target is printed
// PASS or FAIL; exit 1 on a FAIL. Every stall over 10 s is listed with its start and place.

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Totals {
  int wins = 0;
  int draws = 0;
  int losses = 0;
  int goals_for = 0;
  int goals_against = 0;
  double playing_ms = 0;
  double one_attacker_ms = 0;
  double zero_attackers_ms = 0;
  double two_plus_attackers_ms = 0;
  std::map<std::string, int> penalties[2];  // blue, red: each penalty code's count
  double grab_attempts = 0;
  double grabs = 0;
  double game_s = 0;
  double wall_s = 0;
  double agent_peak_mb = 0;
  int stalls = 0;              // over 10 s
  double longest_still_s = 0;  // the longest stall of any match
  std::vector<std::string> stall_lines;
  int kick_off_robots[2] = {0, 0};  // blue, red: robots judged at the ends of READY
  int kick_off_placed[2] = {0, 0};  // ... and placed by the referee
  // Blue's localisation against the truth (results.json "localisation", from the match log).
  double worst_median_cm = 0;
  double worst_p95_cm = 0;
  double longest_lost_s = 0;
  int long_lost_runs = 0;
  int lost_penalties = 0;  // blue's illegal defender and leaving the field calls
};

constexpr double kLongestStallTargetS = 20.0;

}  // namespace

int main(int argc, char** argv) {
  const int matches = argc > 1 ? std::atoi(argv[1]) : 10;
  const int half_secs = argc > 2 ? std::atoi(argv[2]) : 600;
  if (matches < 1 || half_secs < 1 || argc > 5) {
    std::cerr << "usage: evaluation_bench [matches >= 1] [half_secs >= 1] [keep_dir] [match config, e.g. "
                 "deploy/config/reality_gap.yaml]\n";
    return 2;
  }
  const std::string config = argc > 4 ? std::string(" ") + argv[4] : std::string();
  if (argc > 4 && !fs::is_regular_file(argv[4])) {
    std::cerr << "evaluation_bench: the match config " << argv[4] << " is not a file\n";
    return 2;
  }
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const bool keep = argc > 3;
  const fs::path work =
      keep ? fs::path(argv[3]) : fs::temp_directory_path() / ("fourlegs-evaluation-" + std::to_string(getpid()));
  std::error_code made;
  fs::create_directories(work, made);
  if (made) {
    std::cerr << "evaluation_bench: cannot make the folder " << work << ": " << made.message()
              << " (give a folder you can write)\n";
    return 2;
  }

  Totals total;
  std::printf("%-5s %7s %10s %8s %8s %8s %8s %9s %7s %9s %10s %9s %9s\n", "seed", "score", "1 attacker", "0 att.",
              "2+ att.", "holding", "penalised", "grabs", "stalls", "longest", "speed", "wall s", "agent MB");
  for (int i = 0; i < matches; ++i) {
    const int seed = i + 1;
    const fs::path run = work / ("run" + std::to_string(seed));
    const std::string command = (bin / "fourlegs").string() + " match" + config + " --half-secs " +
                                std::to_string(half_secs) + " --halves 2 --no-video --seed " + std::to_string(seed) +
                                " --run-dir " + run.string() + " > " + (work / "out.txt").string() + " 2>&1";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "match " << seed << " failed; see " << run << "\n";
      return 1;
    }
    std::ifstream in(run / "results.json");
    const auto results = nlohmann::json::parse(in);
    const int blue = results["final_state"]["score"]["blue"].get<int>();
    const int red = results["final_state"]["score"]["red"].get<int>();
    total.goals_for += blue;
    total.goals_against += red;
    (blue > red ? total.wins : blue == red ? total.draws : total.losses) += 1;
    const auto& stats = results["processes"]["game_controller"]["status"]["team_statistics"];
    const double playing_ms = stats["playing_ms"].get<double>();
    const auto& blue_ms = stats["blue"]["attackers_ms"];
    total.playing_ms += playing_ms;
    total.one_attacker_ms += blue_ms["one"].get<double>();
    total.zero_attackers_ms += blue_ms["zero"].get<double>();
    total.two_plus_attackers_ms += blue_ms["two_or_more"].get<double>();
    const int holding = stats["blue"]["penalties"].value("ball_holding", 0);
    int blue_penalties = 0;  // every call against blue, ball holding included
    for (int team = 0; team < 2; ++team) {
      for (const auto& [code, count] : stats[team == 0 ? "blue" : "red"]["penalties"].items()) {
        total.penalties[team][code] += count.get<int>();
        if (team == 0) blue_penalties += count.get<int>();
      }
    }
    // Every controller instance's count (a restarted controller counts afresh).
    const auto& merged = results["controller"]["team_statistics"];
    for (int team = 0; team < 2; ++team) {
      const auto kick_off = merged.value(team == 0 ? "blue" : "red", nlohmann::json::object())
                                .value("kick_off_positions", nlohmann::json::object());
      total.kick_off_robots[team] += kick_off.value("robots", 0);
      total.kick_off_placed[team] += kick_off.value("placed", 0);
    }
    const auto blue_loc =
        results.value("localisation", nlohmann::json::object()).value("blue", nlohmann::json::object());
    total.worst_median_cm = std::max(total.worst_median_cm, blue_loc.value("median_cm", 0.0));
    total.worst_p95_cm = std::max(total.worst_p95_cm, blue_loc.value("p95_cm", 0.0));
    total.longest_lost_s = std::max(total.longest_lost_s, blue_loc.value("longest_lost_s", 0.0));
    total.long_lost_runs += blue_loc.value("long_lost_runs", 0);
    total.lost_penalties +=
        stats["blue"]["penalties"].value("illegal_defender", 0) + stats["blue"]["penalties"].value("leaving", 0);
    std::printf(
        "      blue localisation: median %.1f cm, p95 %.1f cm, longest over 1 m %.1f s, %d runs over 1 m longer than 3 "
        "s\n",
        blue_loc.value("median_cm", 0.0), blue_loc.value("p95_cm", 0.0), blue_loc.value("longest_lost_s", 0.0),
        blue_loc.value("long_lost_runs", 0));
    double attempts = 0;
    double grabs = 0;
    double peak_mb = 0;
    for (const auto& [name, process] : results["processes"].items()) {
      if (name.rfind("robot_agent/", 0) != 0) continue;
      peak_mb = std::max(peak_mb, process["status"]["memory"]["peak_rss_kb"].get<double>() / 1024.0);
      if (name.rfind("robot_agent/blue/", 0) != 0) continue;
      const auto& g = process["status"]["world_model"]["grabs"];
      attempts += g["attempts"].get<double>();
      grabs += g["successes"].get<double>();
    }
    total.grab_attempts += attempts;
    total.grabs += grabs;
    total.agent_peak_mb = std::max(total.agent_peak_mb, peak_mb);
    const auto& stalls = results["stalls"];
    const int match_stalls = stalls.value("stalls_over_10s", 0);
    const double longest_s = stalls.value("longest_still_ball_s", 0.0);
    total.stalls += match_stalls;
    total.longest_still_s = std::max(total.longest_still_s, longest_s);
    for (const auto& stall : stalls.value("stalls", nlohmann::json::array())) {
      char line[160];
      std::snprintf(line, sizeof line, "seed %d: %.1f s from %.1f s of play (half %d) at (%.0f, %.0f)%s", seed,
                    stall.value("duration_s", 0.0), stall.value("start_game_s", 0.0), stall.value("half", 0),
                    stall.value("x_cm", 0.0), stall.value("y_cm", 0.0),
                    stall.value("ongoing", false) ? ", at the end" : "");
      total.stall_lines.emplace_back(line);
    }
    const double game_s = 2.0 * half_secs;
    const double wall_s = results["wall_s"].get<double>();
    total.game_s += game_s;
    total.wall_s += wall_s;
    auto fraction = [&](double ms) { return playing_ms > 0 ? 100.0 * ms / playing_ms : 0.0; };
    std::printf("%-5d %3d-%-3d %9.1f%% %7.1f%% %7.1f%% %8d %9d %4.0f/%-4.0f %7d %8.1fs %9.1fx %9.1f %9.1f\n", seed,
                blue, red, fraction(blue_ms["one"].get<double>()), fraction(blue_ms["zero"].get<double>()),
                fraction(blue_ms["two_or_more"].get<double>()), holding, blue_penalties, grabs, attempts, match_stalls,
                longest_s, game_s / wall_s, wall_s, peak_mb);
    std::fflush(stdout);
  }
  if (!keep) fs::remove_all(work);

  const int ball_holding = total.penalties[0].count("ball_holding") ? total.penalties[0].at("ball_holding") : 0;
  const double one_fraction = total.playing_ms > 0 ? total.one_attacker_ms / total.playing_ms : 0.0;
  const double speed = total.wall_s > 0 ? total.game_s / total.wall_s : 0.0;
  std::printf("\n%d matches of 2 x %d s: blue (thesis) won %d, drew %d, lost %d; goals %d for, %d against\n", matches,
              half_secs, total.wins, total.draws, total.losses, total.goals_for, total.goals_against);
  std::printf("blue attackers: exactly one %.1f %%, none %.1f %%, two or more %.1f %% of playing time\n",
              100.0 * one_fraction, 100.0 * total.zero_attackers_ms / std::max(1.0, total.playing_ms),
              100.0 * total.two_plus_attackers_ms / std::max(1.0, total.playing_ms));
  std::printf("grab success: %.0f of %.0f grab motions (%.1f %%); ball-holding penalties: %d\n", total.grabs,
              total.grab_attempts, total.grab_attempts > 0 ? 100.0 * total.grabs / total.grab_attempts : 0.0,
              ball_holding);
  for (int team = 0; team < 2; ++team) {
    std::printf("%s penalties:", team == 0 ? "blue" : "red");
    for (const auto& [code, count] : total.penalties[team]) std::printf(" %s %d", code.c_str(), count);
    if (total.penalties[team].empty()) std::printf(" none");
    std::printf("\n");
  }
  std::printf("stalls over 10 s: %d; the longest still ball: %.1f s\n", total.stalls, total.longest_still_s);
  for (const auto& line : total.stall_lines) std::printf("  stall %s\n", line.c_str());
  std::printf("speed: %.1f x real time; agents' peak resident memory at most %.1f MB\n", speed, total.agent_peak_mb);
  const int kick_off_robots = total.kick_off_robots[0] + total.kick_off_robots[1];
  const int kick_off_placed = total.kick_off_placed[0] + total.kick_off_placed[1];
  const double in_place =
      kick_off_robots > 0 ? static_cast<double>(kick_off_robots - kick_off_placed) / kick_off_robots : 1.0;
  std::printf(
      "kick-off positions after goals and half time: %d of %d robots in place by themselves (%.1f %%); "
      "placed by the referee: blue %d of %d, red %d of %d\n",
      kick_off_robots - kick_off_placed, kick_off_robots, 100.0 * in_place, total.kick_off_placed[0],
      total.kick_off_robots[0], total.kick_off_placed[1], total.kick_off_robots[1]);

  std::printf(
      "blue localisation (each match against the truth): worst median %.1f cm, worst 95th percentile %.1f cm; "
      "%d runs over 1 m longer than 3 s, the longest %.1f s; illegal defender and leaving calls %.1f a match\n",
      total.worst_median_cm, total.worst_p95_cm, total.long_lost_runs, total.longest_lost_s,
      static_cast<double>(total.lost_penalties) / std::max(1, matches));

  bool pass = true;
  auto check = [&](bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "PASS" : "FAIL", what.c_str());
    pass = pass && ok;
  };
  check(total.wins * 10 >= matches * 8, "the thesis's team wins at least 8 of 10");
  check(one_fraction >= 0.9, "exactly one attacker at least 90 % of playing time");
  check(ball_holding == 0, "no ball-holding penalties");
  check(total.longest_still_s <= kLongestStallTargetS, "no stall over 20 s");
  check(speed >= 5.0, "at least 5 times faster than real time");
  check(total.agent_peak_mb < 100.0, "every agent under 100 MB resident");
  check(in_place >= 0.9, "at least 90 % of robots walk to their kick-off positions by themselves");
  check(total.worst_median_cm <= 10.0, "blue's median localisation error at most 10 cm in every match");
  check(total.worst_p95_cm <= 40.0, "blue's 95th percentile localisation error at most 40 cm in every match");
  check(total.long_lost_runs == 0, "no blue localisation error over 1 m lasting more than 3 s");
  check(total.lost_penalties <= matches, "blue penalised for illegal defender or leaving at most once a match");
  return pass ? 0 : 1;
}
