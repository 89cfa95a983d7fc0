// The game controller's journal: format, replay and damage policy are described in journal.hpp.

#include <fourlegs/game_controller/journal.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fourlegs::game_controller {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int kFormatVersion = 2;  // 2: a script record carries the state it left
constexpr std::string_view kHeaderType = "journal";
constexpr std::string_view kStateType = "state";
constexpr std::string_view kEventType = "event";
constexpr std::string_view kScriptType = "script";
constexpr size_t kMaxListedDamage = 5;

std::string hex8(uint32_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(8, '0');
  for (int i = 7; i >= 0; --i) {
    out[static_cast<size_t>(i)] = kDigits[value & 0xFu];
    value >>= 4;
  }
  return out;
}

// A whole line, newline included.
std::string make_line(uint64_t sequence, uint64_t game_time_ms, std::string_view type, std::string_view payload) {
  std::string line;
  line.reserve(payload.size() + type.size() + 48);
  line += std::to_string(sequence);
  line += '\t';
  line += std::to_string(game_time_ms);
  line += '\t';
  line += type;
  line += '\t';
  line += payload;
  const uint32_t crc = crc32(line);
  line += '\t';
  line += hex8(crc);
  line += '\n';
  return line;
}

const std::string& header_line() {
  static const std::string line = make_line(
      0, 0, kHeaderType, json{{"format", "fourlegs-game-controller-journal"}, {"version", kFormatVersion}}.dump());
  return line;
}

std::string_view header_prefix() { return "0\t0\tjournal\t"; }

std::string errno_text() { return std::strerror(errno); }

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// --- snapshot payload -------------------------------------------------------------------------

json to_json_state(const JournalState& s) {
  json players = json::array();
  for (const auto& team : s.players) {
    json team_players = json::array();
    for (const auto& p : team) {
      team_players.push_back({{"penalty", p.penalty},
                              {"secs_till_unpenalised", p.secs_till_unpenalised},
                              {"penalty_remaining_ms", p.penalty_remaining_ms}});
    }
    players.push_back(std::move(team_players));
  }
  return {{"phase", s.phase},
          {"first_half", s.first_half},
          {"kick_off_team", s.kick_off_team},
          {"secs_remaining", s.secs_remaining},
          {"game_time_ms", s.game_time_ms},
          {"drop_in_team", s.drop_in_team},
          {"drop_in_time", s.drop_in_time},
          {"score", s.score},
          {"players", std::move(players)},
          {"formation", s.formation},
          {"first_kick_off_team", s.first_kick_off_team},
          {"revision", s.revision}};
}

struct DecodeError {
  std::string what;
};

template <typename T>
T get_unsigned(const json& value, std::string_view name) {
  if (!value.is_number_unsigned()) throw DecodeError{std::string(name) + " is not an unsigned integer"};
  const auto raw = value.get<uint64_t>();
  if (raw > std::numeric_limits<T>::max()) throw DecodeError{std::string(name) + " is out of range"};
  return static_cast<T>(raw);
}

const json& member(const json& object, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) throw DecodeError{std::string("missing ") + name};
  return *it;
}

template <typename T>
T get_member(const json& object, const char* name) {
  return get_unsigned<T>(member(object, name), name);
}

const json& array_of(const json& object, const char* name, size_t size) {
  const json& value = member(object, name);
  if (!value.is_array() || value.size() != size) {
    throw DecodeError{std::string(name) + " is not an array of " + std::to_string(size)};
  }
  return value;
}

JournalState from_json_state(const json& j) {
  if (!j.is_object()) throw DecodeError{"not an object"};
  JournalState s;
  s.phase = get_member<uint32_t>(j, "phase");
  if (s.phase > 4) throw DecodeError{"phase " + std::to_string(s.phase) + " is not 0..4"};
  const json& first_half = member(j, "first_half");
  if (!first_half.is_boolean()) throw DecodeError{"first_half is not a boolean"};
  s.first_half = first_half.get<bool>();
  s.kick_off_team = get_member<uint32_t>(j, "kick_off_team");
  s.secs_remaining = get_member<uint32_t>(j, "secs_remaining");
  s.game_time_ms = get_member<uint64_t>(j, "game_time_ms");
  s.drop_in_team = get_member<uint32_t>(j, "drop_in_team");
  s.drop_in_time = get_member<uint32_t>(j, "drop_in_time");
  const json& score = array_of(j, "score", 2);
  const json& formation = array_of(j, "formation", 2);
  const json& players = array_of(j, "players", 2);
  for (size_t team = 0; team < 2; ++team) {
    s.score[team] = get_unsigned<uint32_t>(score[team], "score");
    s.formation[team] = get_unsigned<uint32_t>(formation[team], "formation");
    const json& team_players = players[team];
    if (!team_players.is_array() || team_players.size() != 4) throw DecodeError{"players of a team are not 4"};
    for (size_t i = 0; i < 4; ++i) {
      const json& p = team_players[i];
      if (!p.is_object()) throw DecodeError{"a player is not an object"};
      s.players[team][i].penalty = get_member<uint32_t>(p, "penalty");
      s.players[team][i].secs_till_unpenalised = get_member<uint32_t>(p, "secs_till_unpenalised");
      s.players[team][i].penalty_remaining_ms = get_member<uint64_t>(p, "penalty_remaining_ms");
    }
  }
  s.revision = get_member<uint64_t>(j, "revision");
  s.first_kick_off_team = get_member<uint32_t>(j, "first_kick_off_team");
  return s;
}

// --- scanning ---------------------------------------------------------------------------------

struct Frame {
  uint64_t sequence = 0;
  uint64_t game_time_ms = 0;
  std::string_view type;
  std::string_view payload;
};

bool parse_decimal(std::string_view text, uint64_t& out) {
  if (text.empty() || (text.size() > 1 && text[0] == '0')) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

// Checks the checksum and splits the fields; returns the reason when the line is damaged.
std::optional<std::string> parse_frame(std::string_view line, Frame& frame) {
  const size_t crc_tab = line.rfind('\t');
  if (crc_tab == std::string_view::npos || line.size() - crc_tab - 1 != 8) return "no checksum field";
  uint32_t stored = 0;
  const char* crc_begin = line.data() + crc_tab + 1;
  // Lowercase only, as written: a flipped case bit in the checksum is damage too.
  if (std::any_of(crc_begin, crc_begin + 8, [](char c) { return c >= 'A' && c <= 'F'; })) {
    return "malformed checksum field";
  }
  const auto [end, ec] = std::from_chars(crc_begin, crc_begin + 8, stored, 16);
  if (ec != std::errc() || end != crc_begin + 8) return "malformed checksum field";
  const std::string_view body = line.substr(0, crc_tab);
  if (crc32(body) != stored) return "checksum mismatch";
  const size_t tab1 = body.find('\t');
  const size_t tab2 = tab1 == std::string_view::npos ? tab1 : body.find('\t', tab1 + 1);
  const size_t tab3 = tab2 == std::string_view::npos ? tab2 : body.find('\t', tab2 + 1);
  if (tab3 == std::string_view::npos) return "too few fields";
  if (!parse_decimal(body.substr(0, tab1), frame.sequence)) return "malformed sequence number";
  if (!parse_decimal(body.substr(tab1 + 1, tab2 - tab1 - 1), frame.game_time_ms)) return "malformed game time";
  frame.type = body.substr(tab2 + 1, tab3 - tab2 - 1);
  frame.payload = body.substr(tab3 + 1);
  return std::nullopt;
}

struct ScriptRecord {
  JournalState state;
  std::vector<JournalScriptLine> lines;
};

// {"script": id, "lines": [{"line", "results"}...], "state": snapshot}; nothing when any part of
// it does not decode.
std::optional<ScriptRecord> decode_script_record(std::string_view text) {
  const json payload = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!payload.is_object() || !payload.contains("script") || !payload["script"].is_string() ||
      !payload.contains("lines") || !payload["lines"].is_array() || payload["lines"].empty() ||
      !payload.contains("state")) {
    return std::nullopt;
  }
  ScriptRecord record;
  try {
    record.state = from_json_state(payload["state"]);
  } catch (const DecodeError&) {
    return std::nullopt;
  }
  const auto script = payload["script"].get<std::string>();
  for (const auto& line : payload["lines"]) {
    if (!line.is_object() || !line.contains("line") || !line["line"].is_number_integer() || !line.contains("results") ||
        !line["results"].is_array()) {
      return std::nullopt;
    }
    JournalScriptLine done{script, line["line"].get<int>(), {}};
    for (const auto& outcome : line["results"]) {
      auto typed = script_result_from_json(outcome);
      if (!typed) return std::nullopt;
      done.results.push_back(std::move(*typed));
    }
    record.lines.push_back(std::move(done));
  }
  return record;
}

struct Scan {
  ReplayResult result;
  std::vector<std::string_view> valid_lines;  // newline included, in file order
  bool header_valid = false;
};

Scan scan_journal(std::string_view content, const fs::path& path) {
  Scan scan;
  ReplayResult& result = scan.result;
  std::vector<std::pair<size_t, std::string>> damage;  // line number, reason
  auto damaged = [&](size_t line_number, std::string reason) { damage.emplace_back(line_number, std::move(reason)); };
  struct Snapshot {
    size_t line_number;
    std::string_view payload;                            // a state record's, decoded when replay needs it
    size_t valid_index;                                  // in scan.valid_lines
    std::optional<JournalState> decoded = std::nullopt;  // a script record's, decoded with its lines
  };
  std::vector<Snapshot> snapshots;

  size_t pos = 0;
  size_t line_number = 0;
  while (pos < content.size()) {
    ++line_number;
    const size_t newline = content.find('\n', pos);
    if (newline == std::string_view::npos) {
      const std::string_view rest = content.substr(pos);
      if (line_number == 1 && !std::string_view(header_line()).starts_with(rest)) {
        throw JournalError(quoted(path) +
                           " is not a game controller journal (it does not start with the journal "
                           "header); give the path of a journal, or move this file away to start a new game");
      }
      damaged(line_number, "incomplete last line");
      break;
    }
    const std::string_view whole = content.substr(pos, newline + 1 - pos);
    const std::string_view line = whole.substr(0, whole.size() - 1);
    pos = newline + 1;

    if (line_number == 1) {
      if (whole == header_line()) {
        scan.header_valid = true;
        ++result.records_read;
        scan.valid_lines.push_back(whole);
        continue;
      }
      Frame frame;
      if (!parse_frame(line, frame) && frame.type == kHeaderType) {
        throw JournalError(quoted(path) + " is a game controller journal of another format (header " +
                           std::string(frame.payload) + ", this controller reads version " +
                           std::to_string(kFormatVersion) +
                           "); resume it with the controller that wrote it, or move it away to start a new game");
      }
      if (!line.starts_with(header_prefix())) {
        throw JournalError(quoted(path) +
                           " is not a game controller journal (line 1 is not the journal header); "
                           "give the path of a journal, or move this file away to start a new game");
      }
      damaged(line_number, "damaged journal header");
      continue;
    }

    if (line.empty()) {
      damaged(line_number, "empty line");
      continue;
    }
    Frame frame;
    if (auto reason = parse_frame(line, frame)) {
      damaged(line_number, std::move(*reason));
      continue;
    }
    if (frame.sequence <= result.last_sequence) {
      damaged(line_number, "sequence number " + std::to_string(frame.sequence) + " does not follow " +
                               std::to_string(result.last_sequence));
      continue;
    }
    // Payloads are decoded only when replay needs them (see below); an event is never needed.
    if (frame.type == kStateType) {
      snapshots.push_back({line_number, frame.payload, scan.valid_lines.size()});
    } else if (frame.type == kHeaderType) {
      damaged(line_number, "journal header after line 1");
      continue;
    } else if (frame.type == kScriptType) {
      auto decoded = decode_script_record(frame.payload);
      if (!decoded) {
        damaged(line_number, "invalid script record");
        continue;
      }
      snapshots.push_back({line_number, {}, scan.valid_lines.size(), decoded->state});
      for (auto& record : decoded->lines) result.script_lines.push_back(std::move(record));
    } else if (frame.type != kEventType) {
      damaged(line_number, "unknown record type '" + std::string(frame.type) + "'");
      continue;
    }
    ++result.records_read;
    result.last_sequence = frame.sequence;
    scan.valid_lines.push_back(whole);
  }

  // The state is the last snapshot that decodes. A line with a good checksum is exactly what a
  // writer wrote, so only a writer bug makes it undecodable; such a line is damage like any other,
  // and replay steps back to the snapshot before it.
  for (std::size_t i = snapshots.size(); i-- > 0;) {
    const auto& snapshot = snapshots[i];
    if (snapshot.decoded) {
      result.state = snapshot.decoded;
      break;
    }
    const json payload = json::parse(snapshot.payload, nullptr, /*allow_exceptions=*/false);
    std::string reason;
    if (payload.is_discarded()) {
      reason = "payload is not JSON";
    } else {
      try {
        result.state = from_json_state(payload);
        break;
      } catch (const DecodeError& e) {
        reason = "invalid snapshot: " + e.what;
      }
    }
    damaged(snapshot.line_number, std::move(reason));
    --result.records_read;
    scan.valid_lines.erase(scan.valid_lines.begin() + static_cast<std::ptrdiff_t>(snapshot.valid_index));
  }

  if (!damage.empty()) {
    std::sort(damage.begin(), damage.end());
    result.damaged_lines = damage.size();
    std::string text;
    for (size_t i = 0; i < damage.size() && i < kMaxListedDamage; ++i) {
      if (!text.empty()) text += "; ";
      text += "line " + std::to_string(damage[i].first) + ": " + damage[i].second;
    }
    if (damage.size() > kMaxListedDamage) {
      text += "; and " + std::to_string(damage.size() - kMaxListedDamage) + " more damaged lines";
    }
    result.damage = std::move(text);
  }
  return scan;
}

std::string read_fd(int fd, const fs::path& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw JournalError("cannot stat " + quoted(path) + ": " + errno_text());
  std::string content(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::pread(fd, content.data() + done, content.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw JournalError("cannot read game controller journal " + quoted(path) + ": " + errno_text());
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  content.resize(done);
  return content;
}

std::string read_whole_file(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) {
    throw JournalError("game controller journal " + quoted(path) +
                       " does not exist; check the path, or start a new game, which creates the journal");
  }
  if (fs::is_directory(status)) {
    throw JournalError("game controller journal " + quoted(path) +
                       " is a directory; give the path of the journal file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw JournalError("cannot read game controller journal " + quoted(path) + ": " + errno_text() +
                       "; check its permissions");
  }
  std::string content;
  try {
    content = read_fd(fd, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return content;
}

void write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::system_error(errno ? errno : EIO, std::generic_category());
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void sync_directory(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the records themselves are synced
  ::fsync(fd);
  ::close(fd);
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }
  void reset(int fd) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

int open_locked(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw JournalError("cannot open game controller journal " + quoted(path) + " for appending: " + errno_text() +
                       "; check that its directory exists and is writable");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string reason =
        errno == EWOULDBLOCK ? std::string("it is in use by another game controller") : errno_text();
    ::close(fd);
    throw JournalError("cannot lock game controller journal " + quoted(path) + ": " + reason +
                       "; stop the other controller or give another journal path");
  }
  return fd;
}

fs::path free_damaged_name(const fs::path& path) {
  for (int n = 1;; ++n) {
    fs::path candidate = path;
    candidate += ".damaged-" + std::to_string(n);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(candidate, ec))) return candidate;
  }
}

// Moves the damaged journal aside and puts a clean copy of its valid lines in its place.
// Returns where the damaged file went.
fs::path repair(const fs::path& path, const Scan& scan) {
  fs::path temporary = path;
  temporary += ".repairing";
  {
    Fd out(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (out.get() < 0) {
      throw JournalError("cannot repair game controller journal " + quoted(path) + ": cannot create " +
                         quoted(temporary) + ": " + errno_text() + "; check that its directory is writable");
    }
    std::string clean;
    if (!scan.header_valid) clean += header_line();
    for (const auto line : scan.valid_lines) clean += line;
    try {
      write_all(out.get(), clean);
    } catch (const std::system_error& e) {
      throw JournalError("cannot repair game controller journal " + quoted(path) + ": writing " + quoted(temporary) +
                         ": " + e.code().message() + "; check the free disk space");
    }
    if (::fsync(out.get()) != 0) {
      throw JournalError("cannot repair game controller journal " + quoted(path) + ": syncing " + quoted(temporary) +
                         ": " + errno_text());
    }
  }
  fs::path aside = free_damaged_name(path);
  // A hard link keeps the journal in place until the clean copy replaces it in one rename, so a
  // crash at any point leaves a journal at path. Without hard links, fall back to two renames.
  if (::link(path.c_str(), aside.c_str()) != 0 && ::rename(path.c_str(), aside.c_str()) != 0) {
    throw JournalError("cannot move damaged game controller journal " + quoted(path) + " to " + quoted(aside) + ": " +
                       errno_text() + "; move it away by hand");
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    throw JournalError("cannot put the repaired game controller journal " + quoted(temporary) + " in place of " +
                       quoted(path) + ": " + errno_text() + "; the damaged journal is kept as " + quoted(aside));
  }
  sync_directory(path);
  return aside;
}

}  // namespace

ReplayResult replay_journal(const std::filesystem::path& path) {
  const std::string content = read_whole_file(path);
  return scan_journal(content, path).result;
}

Journal Journal::open(const std::filesystem::path& path, JournalOptions options) {
  Fd fd(open_locked(path));
  const std::string content = read_fd(fd.get(), path);
  std::optional<fs::path> aside;
  ReplayResult replayed;
  if (content.empty()) {
    try {
      write_all(fd.get(), header_line());
    } catch (const std::system_error& e) {
      throw JournalError("cannot write the header of game controller journal " + quoted(path) + ": " +
                         e.code().message() + "; check the free disk space");
    }
    if (::fsync(fd.get()) != 0) {
      throw JournalError("cannot sync the header of game controller journal " + quoted(path) + ": " + errno_text() +
                         "; check the disk");
    }
    sync_directory(path);
  } else {
    const Scan scan = scan_journal(content, path);
    replayed = scan.result;
    if (scan.result.damage) {
      aside = repair(path, scan);
      // The lock is on the damaged file, which is now aside; lock the repaired one.
      fd.reset(open_locked(path));
    }
  }
  Journal journal(path, fd.release(), options);
  journal.replayed_ = replayed;
  journal.next_sequence_ = replayed.last_sequence + 1;
  journal.moved_aside_ = aside;
  if (aside) {
    const uint64_t game_time_ms = replayed.state ? replayed.state->game_time_ms : 0;
    journal.append_event("journal_damage", *replayed.damage + "; the damaged journal was moved to " + aside->string(),
                         game_time_ms);
  }
  return journal;
}

Journal::Journal(std::filesystem::path path, int fd, JournalOptions options)
    : path_(std::move(path)), fd_(fd), options_(options) {
  struct stat st {};
  if (::fstat(fd_, &st) == 0) size_bytes_ = static_cast<uint64_t>(st.st_size);
}

Journal::Journal(Journal&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      options_(other.options_),
      next_sequence_(other.next_sequence_),
      size_bytes_(other.size_bytes_),
      moved_aside_(std::move(other.moved_aside_)),
      replayed_(std::move(other.replayed_)) {}

Journal& Journal::operator=(Journal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    options_ = other.options_;
    next_sequence_ = other.next_sequence_;
    size_bytes_ = other.size_bytes_;
    moved_aside_ = std::move(other.moved_aside_);
    replayed_ = std::move(other.replayed_);
  }
  return *this;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append_state(const JournalState& state, uint64_t game_time_ms) {
  append_line(kStateType, to_json_state(state).dump(), game_time_ms);
}

void Journal::append_event(std::string_view kind, std::string_view reason, uint64_t game_time_ms) {
  const json payload = {{"kind", kind}, {"reason", reason}};
  append_line(kEventType, payload.dump(-1, ' ', false, json::error_handler_t::replace), game_time_ms);
}

void Journal::append_script_lines(const JournalState& state, const std::vector<JournalScriptLine>& lines,
                                  uint64_t game_time_ms) {
  if (lines.empty()) {
    append_state(state, game_time_ms);
    return;
  }
  json done = json::array();
  for (const auto& line : lines) {
    if (line.script != lines.front().script) {
      throw JournalError("game controller journal " + quoted(path_) +
                         ": one script record holds the lines of one script (a writer bug)");
    }
    json results = json::array();
    for (const auto& result : line.results) results.push_back(to_json(result));
    done.push_back({{"line", line.line}, {"results", std::move(results)}});
  }
  const json payload = {{"script", lines.front().script}, {"lines", std::move(done)}, {"state", to_json_state(state)}};
  append_line(kScriptType, payload.dump(-1, ' ', false, json::error_handler_t::replace), game_time_ms);
}

void Journal::append_line(std::string_view type, std::string_view payload_json, uint64_t game_time_ms) {
  append_lines(make_line(next_sequence_, game_time_ms, type, payload_json), 1);
}

void Journal::append_lines(const std::string& line, uint64_t count) {
  if (fd_ < 0) throw JournalError("game controller journal " + quoted(path_) + " is not open");
  try {
    write_all(fd_, line);
  } catch (const std::system_error& e) {
    // Cut a partly written record off again, so the next one does not follow garbage.
    if (::ftruncate(fd_, static_cast<off_t>(size_bytes_)) != 0) {
      // Nothing more to do here: replay reports the torn line and open() moves it aside.
    }
    throw JournalError("cannot append to game controller journal " + quoted(path_) + ": " + e.code().message() +
                       "; check the free disk space");
  }
  if (options_.sync_every_record && ::fdatasync(fd_) != 0) {
    throw JournalError("cannot sync game controller journal " + quoted(path_) + ": " + errno_text());
  }
  size_bytes_ += line.size();
  next_sequence_ += count;
}

}  // namespace fourlegs::game_controller
