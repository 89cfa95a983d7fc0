#pragma once
// Conversions between the referee's state and its two records of it: the journal (a restarted
// controller goes on with the same game) and the 2005 RGme packet.

#include <fourlegs/game_controller/gc_packet.hpp>
#include <fourlegs/game_controller/journal.hpp>
#include <fourlegs/game_controller/rules.hpp>

namespace fourlegs::game_controller {

JournalState to_journal_state(const RefereeSnapshot& snapshot);

// What the journal keeps is the game: phase, half, score, clocks, penalties with their exact
// remaining time, formations. The referee's short-lived latches start afresh: the time already
// spent in READY or SET restarts, and the next frame sets the sim-time baseline.
RefereeSnapshot to_referee_snapshot(const JournalState& state, const RulesConfig& config);

GameControlData to_gc_packet(const GameStatus& status);

}  // namespace fourlegs::game_controller
