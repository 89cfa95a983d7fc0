#pragma once
// Two runs' traces side by side (`fourlegs compare`, docs/determinism.md): the first frame where
// the world differs, which parts of it differ there, and when each other part follows.

#include <fourlegs/fingerprint/fingerprint.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::fingerprint {

// A trace read from its file: every frame, in order. An error names the file and line.
struct Trace {
  std::vector<FrameDigest> frames;
  std::string error;
};
Trace read_trace(const std::filesystem::path& path);

// "ball", "ball holder", "referee" or a robot: "blue 3".
struct PartDifference {
  std::string part;
  std::uint32_t frame = 0;  // the first frame in which this part differs
};

struct TraceComparison {
  std::size_t frames_a = 0;
  std::size_t frames_b = 0;
  std::size_t frames_compared = 0;  // the frames both runs have, from the start
  // The first frame whose chain differs, or whose number differs (the runs stepped differently).
  std::optional<std::uint32_t> first_difference;
  std::optional<std::uint32_t> other_frame;  // run B's frame there when the frame numbers differ
  std::vector<std::string> parts_at_first;   // what differs in that frame
  std::vector<PartDifference> later;         // the other parts' first differences, in frame order
  bool identical() const { return !first_difference && frames_a == frames_b; }
};
TraceComparison compare_traces(const std::vector<FrameDigest>& a, const std::vector<FrameDigest>& b);

}  // namespace fourlegs::fingerprint
