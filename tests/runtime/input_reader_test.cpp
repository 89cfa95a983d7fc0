// The console's reader (input_reader.hpp) on a real pipe: whole lines, a cut overlong line, the
// unterminated last line and the end of input.

#include <fourlegs/runtime/input_reader.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fourlegs::runtime {
namespace {

std::vector<InputLine> lines_until_end(LineReader& reader) {
  std::vector<InputLine> lines;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!reader.ended() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& line : reader.take_lines()) lines.push_back(std::move(line));
  return lines;
}

// A line longer than the limit comes as one overlong line, never in pieces: a 5 kB comment
// with "goal blue" at its end once ran the goal (the reader cut the line at 4096).
TEST(LineReader, SplitsLinesAndHandsOnAnOverlongLineWholeButEmpty) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  LineReader reader(fds[0]);
  const std::string comment = "# " + std::string(5000, 'a') + " goal blue";
  const std::string huge(3 * LineReader::kLineLimit, 'x');
  const std::string text = "goal blue\r\npenalise red 2 ball_holding\n" + comment + "\n" + huge + "\r\n" +
                           std::string(LineReader::kLineLimit, 'y') + "\nlast line without newline";
  // In small writes, so an overlong line spans many chunks of the reader.
  for (std::size_t at = 0; at < text.size(); at += 1000) {
    const std::string piece = text.substr(at, 1000);
    ASSERT_EQ(::write(fds[1], piece.data(), piece.size()), static_cast<ssize_t>(piece.size()));
  }
  ::close(fds[1]);
  const auto lines = lines_until_end(reader);
  ::close(fds[0]);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], (InputLine{"goal blue", 0})) << "the '\\r' of a CRLF line is dropped";
  EXPECT_EQ(lines[1], (InputLine{"penalise red 2 ball_holding", 0}));
  EXPECT_EQ(lines[2], (InputLine{"", comment.size()}));
  EXPECT_EQ(lines[3], (InputLine{"", huge.size() + 1})) << "its '\\r' counted";
  EXPECT_EQ(lines[4], (InputLine{std::string(LineReader::kLineLimit, 'y'), 0})) << "the limit itself is kept";
  EXPECT_EQ(lines[5], (InputLine{"last line without newline", 0}));
  EXPECT_TRUE(reader.ended());
}

TEST(InputReader, HandsOnEveryChunkAndStopsWhenDestroyed) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::string seen;
  std::mutex mutex;
  bool ended = false;
  {
    InputReader reader(
        fds[0],
        [&](std::string_view chunk) {
          std::lock_guard lock(mutex);
          seen.append(chunk);
        },
        [&] { ended = true; });
    ASSERT_EQ(::write(fds[1], "abc", 3), 3);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard lock(mutex);
        if (seen == "abc") break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }  // the write end is still open: only the destructor ends the reader
  EXPECT_EQ(seen, "abc");
  EXPECT_TRUE(ended) << "a stopped reader still says its input ended";
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace fourlegs::runtime
