#pragma once
// The game controller's journal (DESIGN.md "Faults": a restarted process goes on): every change of the game state is
// appended to a text file, so a restarted controller replays it and goes on with the same score, half, time and
// penalties.
//
// Format: one record per line, five fields separated by a tab:
//
//   <sequence>\t<game_time_ms>\t<type>\t<payload JSON>\t<crc32>\n
//
// - sequence: decimal, strictly increasing; the first line is the header with sequence 0.
// - game_time_ms: decimal, the controller's game time when the record was written.
// - type: "journal" (header, line 1 only), "state" (a full JournalState snapshot), "event"
//   (a free-form {"kind", "reason"} record, kept for the record and ignored by replay) or
//   "script" (the script lines that were done in one step and the snapshot of the state they
//   left: {"script", "lines": [{"line", "results"}...], "state"}; "script" names the script by
//   the CRC-32 of its text, so a journal never skips lines of another script).
// - payload: compact JSON on one line (control characters, tabs and newlines are escaped).
// - crc32: 8 lowercase hex digits, CRC-32 (IEEE 802.3, as zlib) of every byte of the line
//   before the last tab.
//
// Line 1 is always the same header:
//   0\t0\tjournal\t{"format":"fourlegs-game-controller-journal","version":2}\t<crc32>
//
// A script line is journaled in the same record as the snapshot of the state it left, so a
// controller killed at any moment, or a record damaged later, has either both (the line is
// skipped on restart) or neither: a goal is never counted twice nor lost. Replay returns every
// valid script record's lines in order; the script runner resumes after the last of them in
// script order, whatever damage lies before it (script_runner.hpp).

// Replay is the last valid snapshot (of a state or a script record): every snapshot is the whole game status, so
// nothing has to be summed up and one lost record costs nothing but its own change. Snapshot payload keys are the
// JournalState field names; players is [team][player - 1] of {penalty, secs_till_unpenalised, penalty_remaining_ms}.
//
// Damage policy:
// - A line is damaged when it has no newline (a torn last write: "line 58: incomplete last
//   line"), a checksum mismatch, a malformed field, a sequence number not above the previous
//   valid one or an unknown record type. Damage is always reported in ReplayResult::damage
//   with line numbers (the first five, then a count) and counted in damaged_lines; it is never
//   dropped silently and never throws.
// - Payloads are decoded only when replay needs them: the last snapshot with a good checksum,
//   and if it does not decode (only a writer bug can do that, since its bytes are exactly what
//   was written) it is damage too and replay steps back to the snapshot before it. Superseded
//   snapshots and events are checked for framing and checksum only, which keeps replay of a
//   long journal fast.
// - Damage in the middle (a bad line followed by good ones): the later good lines ARE used, so
//   the state is the last valid snapshot overall. Each line carries its own checksum and the
//   sequence numbers must keep rising, so a later good line is as trustworthy as an earlier
//   one, and it is the newer state: falling back to the snapshot before the damage would undo
//   goals and penalties that were recorded intact. The damage is still reported.
// - Journal::open on a damaged journal moves the whole damaged file aside, as
//   "<journal>.damaged-<n>" (n = 1, 2, ... the first unused), and puts in its place a clean
//   journal holding the valid lines byte for byte plus an event record "journal_damage" naming
//   the damage and where the file went. New records so never follow garbage, and the damaged
//   bytes are kept for inspection. The swap is crash-safe: the clean copy is written and synced
//   under a temporary name, the old file is hard-linked aside, then the copy is renamed over it.
// - An empty file (a controller killed between creating the file and writing the header) is a
//   journal with nothing in it: no state, no damage.
// - A missing, unreadable or foreign file (line 1 is not the header) or a journal of another
//   format version is an error: JournalError, whose message names the path and the fix.

#include <fourlegs/game_controller/script_result.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::game_controller {

// A missing, unreadable or foreign journal, or a failed write. The message names the path and
// what to do about it.
class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JournalPlayer {
  uint32_t penalty = 0;                // penalty code of reference-facts, 0 = NONE
  uint32_t secs_till_unpenalised = 0;  // as broadcast
  uint64_t penalty_remaining_ms = 0;   // exact remaining time, so a restart loses no precision

  bool operator==(const JournalPlayer&) const = default;
};

// The whole game status: enough for a restarted controller to go on with the same game.
struct JournalState {
  uint32_t phase = 0;  // INITIAL 0, READY 1, SET 2, PLAYING 3, FINISHED 4
  bool first_half = true;
  uint32_t kick_off_team = 0;  // team colour, BLUE 0, RED 1
  uint32_t secs_remaining = 0;
  uint64_t game_time_ms = 0;
  uint32_t drop_in_team = 0;
  uint32_t drop_in_time = 0;  // seconds since the last drop-in, as broadcast
  std::array<uint32_t, 2> score = {0, 0};
  std::array<std::array<JournalPlayer, 4>, 2> players = {};  // [team][player - 1]
  std::array<uint32_t, 2> formation = {0, 0};                // the formation signal per team
  uint64_t revision = 0;                                     // bumped by the controller on every change
  uint32_t first_kick_off_team = 0;                          // kicked off the first half; the halves alternate from it

  bool operator==(const JournalState&) const = default;
};

// One script line that was done, with the results it produced.
struct JournalScriptLine {
  std::string script;  // the script's id: CRC-32 of its text, 8 hex digits
  int line = 0;
  std::vector<ScriptResult> results;

  bool operator==(const JournalScriptLine&) const = default;
};

struct ReplayResult {
  std::optional<JournalState> state;  // the last valid snapshot; empty when there is none
  size_t records_read = 0;            // valid records, the header included
  // Empty when the journal is intact, else e.g. "line 57: checksum mismatch" or
  // "line 58: incomplete last line"; several damaged lines are listed, separated by "; ".
  std::optional<std::string> damage;
  size_t damaged_lines = 0;
  uint64_t last_sequence = 0;                   // of the last valid record
  std::vector<JournalScriptLine> script_lines;  // in journal order
};

// Reads the journal at path. Throws JournalError if it is missing, unreadable, foreign or of
// another format version; damage inside a journal is reported in the result, never thrown.
ReplayResult replay_journal(const std::filesystem::path& path);

struct JournalOptions {
  // Every record is written with one write(2) as soon as it is appended, so a killed controller
  // loses nothing the kernel has. With sync_every_record each record is also fdatasync'ed, so
  // a power cut loses nothing either, at the price of a disk round trip per record.
  bool sync_every_record = false;
};

class Journal {
 public:
  // Creates the journal (with its header) or opens it for appending. A damaged journal is moved
  // aside first (see the damage policy above); moved_aside() then says where it went. Holds an
  // exclusive lock on the file while open, so two controllers cannot write one journal. Throws
  // JournalError when the journal cannot be created, read, locked or repaired, or is foreign.
  static Journal open(const std::filesystem::path& path, JournalOptions options = {});

  Journal(Journal&& other) noexcept;
  Journal& operator=(Journal&& other) noexcept;
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();

  // Appends one record. Throws JournalError when the write fails; the file is then cut back to
  // its last whole record, so a failed write leaves no torn line.
  void append_state(const JournalState& state, uint64_t game_time_ms);
  void append_event(std::string_view kind, std::string_view reason, uint64_t game_time_ms);
  // The script lines done (all of one script) and the snapshot of the state they left, in one
  // record (see above); with no lines, a state record.
  void append_script_lines(const JournalState& state, const std::vector<JournalScriptLine>& lines,
                           uint64_t game_time_ms);

  const std::filesystem::path& path() const { return path_; }
  // Where a damaged journal was moved by open(), if it was.
  const std::optional<std::filesystem::path>& moved_aside() const { return moved_aside_; }
  // What open() found in the journal before appending to it.
  const ReplayResult& replayed() const { return replayed_; }
  uint64_t next_sequence() const { return next_sequence_; }

 private:
  Journal(std::filesystem::path path, int fd, JournalOptions options);
  void append_line(std::string_view type, std::string_view payload_json, uint64_t game_time_ms);
  // Writes whole lines (made with the sequence numbers from next_sequence_ on) in one write(2).
  void append_lines(const std::string& lines, uint64_t count);

  std::filesystem::path path_;
  int fd_ = -1;
  JournalOptions options_;
  uint64_t next_sequence_ = 1;
  uint64_t size_bytes_ = 0;  // the length of the file up to its last whole record
  std::optional<std::filesystem::path> moved_aside_;
  ReplayResult replayed_;
};

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib and PNG).
uint32_t crc32(std::string_view bytes);

}  // namespace fourlegs::game_controller
