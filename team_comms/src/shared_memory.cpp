#include <fourlegs/comms/shared_memory.hpp>

#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace fourlegs::comms {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = "fastrtps_";
constexpr std::string_view kPortPrefix = "fastrtps_port";
constexpr size_t kSegmentIdLength = 16;

bool all_of_chars(std::string_view text, bool (*allowed)(char)) {
  return !text.empty() && std::all_of(text.begin(), text.end(), allowed);
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_id_char(char c) { return is_digit(c) || (c >= 'a' && c <= 'z'); }

// What a lock file belongs to: the segment or port file it guards, or nothing.
struct LockOf {
  std::string owner;  // the segment's or port's file name
  bool port = false;
};

std::optional<LockOf> lock_of(std::string_view name) {
  if (name.size() < 3 || !name.starts_with(kPrefix)) return std::nullopt;
  const std::string_view suffix = name.substr(name.size() - 3);
  const std::string_view base = name.substr(0, name.size() - 3);
  if (base.starts_with(kPortPrefix) && (suffix == "_el" || suffix == "_sl") &&
      all_of_chars(base.substr(kPortPrefix.size()), is_digit)) {
    return LockOf{std::string(base), true};
  }
  const std::string_view id = base.substr(kPrefix.size());
  if (suffix == "_el" && id.size() == kSegmentIdLength && all_of_chars(id, is_id_char)) {
    return LockOf{std::string(base), false};
  }
  return std::nullopt;
}

bool is_port(std::string_view name) {
  return name.starts_with(kPortPrefix) && all_of_chars(name.substr(kPortPrefix.size()), is_digit);
}

// Whether a living process holds a lock on the file (shared or exclusive): an exclusive flock of
// ours would then fail. Ours is released at once.
bool held(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it alone
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  if (!locked) ::flock(fd, LOCK_UN);
  ::close(fd);
  return locked;
}

bool old_enough(const fs::path& file, std::chrono::milliseconds min_age) {
  std::error_code error;
  const auto written = fs::last_write_time(file, error);
  if (error) return false;
  return fs::file_time_type::clock::now() - written >= min_age;
}

void remove_file(const fs::path& file, SharedMemoryCleanup& counts) {
  std::error_code error;
  if (!fs::remove(file, error) && error) {
    ++counts.failed_removals;
    spdlog::warn("could not remove the shared-memory file {}: {}", file.string(), error.message());
  }
}

}  // namespace

SharedMemoryCleanup clean_shared_memory(const fs::path& directory, std::chrono::milliseconds min_age) {
  SharedMemoryCleanup counts;
  std::error_code error;
  // Every owner with its lock files: a port is a zombie only when none of its locks is held.
  std::map<std::string, std::pair<bool, std::vector<fs::path>>> owners;  // name -> (port, locks)
  std::vector<std::string> ports;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (const auto lock = lock_of(name)) {
      auto& owner = owners[lock->owner];
      owner.first = lock->port;
      owner.second.push_back(entry.path());
    } else if (is_port(name)) {
      ports.push_back(name);
    }
  }
  if (error) return counts;  // no such folder: nothing of Fast DDS's to clean
  // A port with no lock file at all has no listener: Fast DDS leaves such ports behind when the
  // last process that wrote to one closes it after its listener has gone, even in a clean stop.
  for (const auto& port : ports) {
    if (owners.contains(port) || !old_enough(directory / port, min_age)) continue;
    remove_file(directory / port, counts);
    remove_file(directory / ("sem." + port + "_mutex"), counts);
    ++counts.ports;
  }
  for (const auto& [owner, what] : owners) {
    const auto& [port, locks] = what;
    const bool alive = std::any_of(locks.begin(), locks.end(),
                                   [&](const fs::path& lock) { return held(lock) || !old_enough(lock, min_age); });
    if (alive) {
      ++counts.in_use;
      continue;
    }
    remove_file(directory / owner, counts);
    if (port) remove_file(directory / ("sem." + owner + "_mutex"), counts);
    for (const auto& lock : locks) remove_file(lock, counts);
    ++(port ? counts.ports : counts.segments);
  }
  return counts;
}

}  // namespace fourlegs::comms
