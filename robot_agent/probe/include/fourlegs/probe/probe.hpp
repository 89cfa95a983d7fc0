#pragma once
// The behaviour probe (DESIGN.md, "Behaviour probe"): one JSON request a line names a query
// and a world in the team frame (cm, degrees); the answer is one JSON object a line with the
// result of the thesis's function for it (chapters 5-7, the head kinematics of 2.2.6).
// `robot_agent probe` runs run_probe on stdin/stdout; tests and benchmarks feed it recorded
// situations. The format is docs/probe.md.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace fourlegs::probe {

// The queries a request may name, in the order docs/probe.md lists them.
inline constexpr std::string_view kQueryNames[] = {
    "supporter_position",
    "striker_position",
    "defender_position",
    "goalie_position",
    "attacker_action",
    "time_to_reach_ball",
    "role",
    "head_angles",
    "wireless_down",
    "ball_finding",
};

// One probe session, e.g. one run of `robot_agent probe`: it answers requests and counts its
// error answers and unmet expectations (the counts are the session's own, DESIGN.md: state
// lives in the object that owns it). One thread at a time.
class ProbeSession {
 public:
  // Answers one request. Never throws: a bad request gets {"ok": false, "error": ...} naming
  // the key and the fix, and counts as an error. A request with an "expect" object is also
  // checked against its own answer ("expect": {"met": ..., "mismatches": [...]}).
  nlohmann::json answer_request(const nlohmann::json& request);
  // The same for one line of text: one JSON object out, without a newline.
  std::string answer_line(std::string_view line);

  // Error answers and unmet "expect" objects of this session so far.
  std::uint64_t errors() const { return errors_; }
  std::uint64_t expect_failures() const { return expect_failures_; }

 private:
  nlohmann::json answer_checked(const nlohmann::json& request);
  nlohmann::json error_answer(const nlohmann::json& id, const nlohmann::json& query, const std::string& message);

  std::uint64_t errors_ = 0;
  std::uint64_t expect_failures_ = 0;
};

// Reads requests a line from `in` until EOF in one session and writes each answer as a line on
// `out`, flushed at once so a caller can talk to it interactively. Blank lines are skipped. At
// EOF it writes a one-line summary (lines, errors, unmet expectations) to `err` and returns 0:
// bad input never ends the loop.
int run_probe(std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace fourlegs::probe
