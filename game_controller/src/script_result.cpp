#include <fourlegs/game_controller/script_result.hpp>

#include <array>
#include <utility>

namespace fourlegs::game_controller {
namespace {

constexpr std::array<std::pair<Verdict, std::string_view>, 3> kVerdictNames{{
    {Verdict::Pass, "pass"},
    {Verdict::Fail, "fail"},
    {Verdict::Measure, "measure"},
}};

}  // namespace

std::string_view verdict_name(Verdict verdict) {
  for (const auto& [value, name] : kVerdictNames) {
    if (value == verdict) return name;
  }
  return "unknown";
}

std::optional<Verdict> verdict_from_name(std::string_view name) {
  for (const auto& [value, known] : kVerdictNames) {
    if (known == name) return value;
  }
  return std::nullopt;
}

nlohmann::json to_json(const ScriptResult& result) {
  return {{"verdict", verdict_name(result.verdict)}, {"line", result.line}, {"text", result.text}};
}

std::optional<ScriptResult> script_result_from_json(const nlohmann::json& value) {
  if (!value.is_object()) return std::nullopt;
  const auto verdict = value.find("verdict");
  const auto line = value.find("line");
  const auto text = value.find("text");
  if (verdict == value.end() || !verdict->is_string() || line == value.end() || !line->is_number_integer() ||
      text == value.end() || !text->is_string()) {
    return std::nullopt;
  }
  const auto parsed = verdict_from_name(verdict->get<std::string>());
  if (!parsed) return std::nullopt;
  return ScriptResult{*parsed, line->get<int>(), text->get<std::string>()};
}

}  // namespace fourlegs::game_controller
