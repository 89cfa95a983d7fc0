#include <fourlegs/runtime/input_reader.hpp>
#include <fourlegs/runtime/shutdown.hpp>

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <utility>

namespace fourlegs::runtime {

InputReader::InputReader(int fd, std::function<void(std::string_view)> on_data, std::function<void()> on_end)
    : fd_(fd), on_data_(std::move(on_data)), on_end_(std::move(on_end)) {
  std::signal(SIGTTIN, SIG_IGN);
  thread_ = std::thread([this] { read_loop(); });
}

InputReader::~InputReader() {
  stop_ = true;
  thread_.join();
}

void InputReader::read_loop() {
  char chunk[1024];
  while (!stop_ && !shutdown_requested()) {
    pollfd fd{fd_, POLLIN, 0};
    const int ready = ::poll(&fd, 1, kInputPollMs);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) break;
    if (ready == 0) continue;
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // end of input (or an unreadable descriptor)
    on_data_(std::string_view(chunk, static_cast<std::size_t>(n)));
  }
  on_end_();
}

LineReader::LineReader(int fd)
    : reader_(
          fd, [this](std::string_view chunk) { add(chunk); }, [this] { end(); }) {}

std::vector<InputLine> LineReader::take_lines() {
  std::lock_guard lock(mutex_);
  std::vector<InputLine> lines(lines_.begin(), lines_.end());
  lines_.clear();
  return lines;
}

void LineReader::add(std::string_view chunk) {
  while (!chunk.empty()) {
    const std::size_t newline = chunk.find('\n');
    const std::string_view piece = chunk.substr(0, newline);
    if (overlong_ > 0) {
      overlong_ += piece.size();                                   // skipping to the end of an overlong line
    } else if (partial_.size() + piece.size() > kLineLimit + 1) {  // + 1: a '\r' before the '\n'
      overlong_ = partial_.size() + piece.size();
      partial_.clear();
    } else {
      partial_.append(piece);
    }
    if (newline == std::string_view::npos) return;
    if (overlong_ > 0) {
      push_overlong();
    } else {
      push(std::exchange(partial_, {}));
    }
    chunk.remove_prefix(newline + 1);
  }
}

void LineReader::end() {
  if (overlong_ > 0) {
    push_overlong();
  } else if (!partial_.empty()) {
    push(std::exchange(partial_, {}));
  }
  ended_ = true;
}

void LineReader::push_overlong() {
  std::lock_guard lock(mutex_);
  lines_.push_back(InputLine{"", std::exchange(overlong_, 0)});
}

void LineReader::push(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::lock_guard lock(mutex_);
  lines_.push_back(InputLine{std::move(line), 0});
}

}  // namespace fourlegs::runtime
