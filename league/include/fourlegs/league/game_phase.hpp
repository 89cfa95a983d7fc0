#pragma once
// The game states of the 2005 game-controller header (reference-facts: INITIAL 0, READY 1,
// SET 2, PLAYING 3, FINISHED 4), and their names: upper case as the header and the logs write
// them, lower case as the script language does.

#include <cstdint>
#include <optional>
#include <string_view>

namespace fourlegs::league {

enum class GamePhase : std::uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4 };
inline constexpr int kGamePhases = static_cast<int>(GamePhase::Finished) + 1;

std::string_view game_phase_name(GamePhase phase);  // "INITIAL", "READY", ...
std::string_view game_phase_word(GamePhase phase);  // "initial", "ready", ...
// A code read off the network; codes outside 0..4 are rejected, not cast.
std::optional<GamePhase> game_phase_from_code(int code);
// "initial" ... "finished" (lower case only).
std::optional<GamePhase> game_phase_from_word(std::string_view word);

}  // namespace fourlegs::league
