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

std::vector<std::string> lines_until_end(LineReader& reader) {
  std::vector<std::string> lines;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!reader.ended() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& line : reader.take_lines()) lines.push_back(std::move(line));
  return lines;
}

TEST(LineReader, SplitsLinesCutsLongOnesAndEndsWithItsInput) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  LineReader reader(fds[0]);
  constexpr std::size_t kLong = 3 * LineReader::kLineLimit;
  const std::string text =
      "goal blue\r\npenalise red 2 ball_holding\n" + std::string(kLong, 'x') + "\nlast line without newline";
  ASSERT_EQ(::write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fds[1]);
  const auto lines = lines_until_end(reader);
  ::close(fds[0]);
  ASSERT_GE(lines.size(), 5u) << "the overlong line comes in pieces";
  EXPECT_EQ(lines[0], "goal blue") << "the '\\r' of a CRLF line is dropped";
  EXPECT_EQ(lines[1], "penalise red 2 ball_holding");
  std::size_t pieces = 0;
  for (std::size_t i = 2; i + 1 < lines.size(); ++i) {
    EXPECT_EQ(lines[i].find_first_not_of('x'), std::string::npos);
    EXPECT_LE(lines[i].size(), LineReader::kLineLimit + 1024) << "cut near the limit, not buffered forever";
    pieces += lines[i].size();
  }
  EXPECT_EQ(pieces, kLong);
  EXPECT_EQ(lines.back(), "last line without newline");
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
