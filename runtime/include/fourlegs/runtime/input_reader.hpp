#pragma once
// Reads a file descriptor (stdin: the console) on its own thread, in poll() slices of
// kInputPollMs, so that it never holds up a shutdown (SIGINT/SIGTERM end the process as fast as
// without it). The launcher forwards what it reads to the controller's stdin; the controller
// splits it into lines (LineReader). End of input, or an unreadable descriptor, ends the reader,
// never the process.

#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace fourlegs::runtime {

inline constexpr int kInputPollMs = 50;

class InputReader {
 public:
  // `on_data` gets every chunk as it comes, `on_end` once at the end of input; both on the
  // reader's thread. A reader of a terminal that is in the background gets EIO instead of
  // stopping the process (SIGTTIN is ignored), and ends.
  InputReader(int fd, std::function<void(std::string_view)> on_data, std::function<void()> on_end);
  ~InputReader();  // stops the thread and waits for it
  InputReader(const InputReader&) = delete;
  InputReader& operator=(const InputReader&) = delete;

 private:
  void read_loop();

  int fd_;
  std::function<void(std::string_view)> on_data_;
  std::function<void()> on_end_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// One line of input. A line longer than LineReader::kLineLimit is not kept (a console command
// is never that long, and no piece of it may pass for a line of its own): its text is empty and
// `overlong` says how many characters it had.
struct InputLine {
  std::string text;
  std::size_t overlong = 0;
  friend bool operator==(const InputLine&, const InputLine&) = default;
};

// Whole lines from a descriptor: a trailing '\r' is dropped, a line longer than kLineLimit is
// handed on as overlong (memory stays bounded however long it is), the last unterminated line is
// handed on at the end of input.
class LineReader {
 public:
  static constexpr std::size_t kLineLimit = 4096;

  explicit LineReader(int fd);
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  std::vector<InputLine> take_lines();  // the lines since the last call
  bool ended() const { return ended_; }

 private:
  void add(std::string_view chunk);
  void end();
  void push(std::string line);
  void push_overlong();

  std::mutex mutex_;
  std::deque<InputLine> lines_;
  std::string partial_;       // the reader thread's only, as is:
  std::size_t overlong_ = 0;  // the length so far of an overlong line being skipped
  std::atomic<bool> ended_{false};
  InputReader reader_;  // last: its thread uses the members above
};

}  // namespace fourlegs::runtime
