#pragma once
// `fourlegs replay FILE`: reads a match log (match.mcap). With --info it says what the log holds:
// its channels and message counts, the game time it spans, and any damage, with the byte offset
// and the record; --json gives the same as one JSON object.

#include <filesystem>
#include <iosfwd>

namespace fourlegs::launcher {

struct ReplayOptions {
  std::filesystem::path log;
  bool info = false;
  bool json = false;
};

// 0: the log was read whole; 1: it is damaged (what could be read is still reported); 2: it
// cannot be opened, or no action was asked for.
int replay(const ReplayOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fourlegs::launcher
