#pragma once
// One result of a script (docs/scripts.md, "Results"): an expect that passed or failed, a
// measure, a command the referee refused. The verdict and the line are typed, so nobody reads
// them back from the text; the text is the line a user reads ("PASS line 12 'one attacker'
// after 1.2 s"). The journal, the status file, gc/event and the launcher's results.json carry
// the three fields.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fourlegs::game_controller {

enum class Verdict : std::uint8_t { Pass, Fail, Measure };

std::string_view verdict_name(Verdict verdict);  // "pass", "fail", "measure"
std::optional<Verdict> verdict_from_name(std::string_view name);

struct ScriptResult {
  Verdict verdict = Verdict::Pass;
  int line = 0;      // the script line (the console's line number for console commands)
  std::string text;  // the whole line as printed
  friend bool operator==(const ScriptResult&, const ScriptResult&) = default;
};

// {"verdict": "pass", "line": 12, "text": "PASS line 12 ..."}
nlohmann::json to_json(const ScriptResult& result);
// Nothing when `value` is not such an object.
std::optional<ScriptResult> script_result_from_json(const nlohmann::json& value);

}  // namespace fourlegs::game_controller
