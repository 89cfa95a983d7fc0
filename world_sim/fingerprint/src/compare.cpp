#include "fourlegs/fingerprint/compare.hpp"

#include <fourlegs/league/frames.hpp>
#include <fourlegs/league/robot_id.hpp>

#include <algorithm>
#include <fstream>

namespace fourlegs::fingerprint {
namespace {

// The parts of a digest in a fixed order: ball, ball holder, referee, game, delivery, then the
// robot slots.
constexpr int kParts = 5 + kSlots;

std::string part_name(int part) {
  switch (part) {
    case 0: return "ball";
    case 1: return "ball holder";
    case 2: return "referee";
    case 3: return "game state";
    case 4: return "delivery";
    default: {
      const int slot = part - 5;
      return std::string(league::team_name(league::team_of_slot(slot))) + " " +
             std::to_string(league::player_of_slot(slot));
    }
  }
}

std::uint64_t part_of(const FrameDigest& digest, int part) {
  switch (part) {
    case 0: return digest.ball;
    case 1: return digest.holder;
    case 2: return digest.referee;
    case 3: return digest.game;
    case 4: return digest.delivery;
    default: return digest.robots[static_cast<std::size_t>(part - 5)];
  }
}

}  // namespace

Trace read_trace(const std::filesystem::path& path) {
  Trace trace;
  std::ifstream in(path);
  if (!in) {
    trace.error = path.string() + ": cannot be read (a run folder holds world.fingerprint when world_sim ran)";
    return trace;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    ParsedLine parsed = parse_trace_line(line);
    if (!parsed.error.empty()) {
      trace.error = path.string() + ":" + std::to_string(number) + ": " + parsed.error;
      return trace;
    }
    if (parsed.digest) trace.frames.push_back(*parsed.digest);
  }
  return trace;
}

TraceComparison compare_traces(const std::vector<FrameDigest>& a, const std::vector<FrameDigest>& b) {
  TraceComparison result;
  result.frames_a = a.size();
  result.frames_b = b.size();
  const std::size_t common = std::min(a.size(), b.size());
  std::size_t first = common;
  for (std::size_t i = 0; i < common; ++i) {
    if (a[i].frame != b[i].frame || a[i].chain != b[i].chain) {
      first = i;
      break;
    }
  }
  result.frames_compared = first;
  if (first == common) return result;
  result.first_difference = a[first].frame;
  if (a[first].frame != b[first].frame) {
    result.other_frame = b[first].frame;
    return result;
  }
  // Each part's first difference from there on, while the two runs still step alike.
  std::vector<std::optional<std::uint32_t>> first_of_part(kParts);
  for (std::size_t i = first; i < common && a[i].frame == b[i].frame; ++i) {
    for (int part = 0; part < kParts; ++part) {
      if (!first_of_part[static_cast<std::size_t>(part)] && part_of(a[i], part) != part_of(b[i], part)) {
        first_of_part[static_cast<std::size_t>(part)] = a[i].frame;
      }
    }
  }
  for (int part = 0; part < kParts; ++part) {
    const auto& frame = first_of_part[static_cast<std::size_t>(part)];
    if (!frame) continue;
    if (*frame == a[first].frame) {
      result.parts_at_first.push_back(part_name(part));
    } else {
      result.later.push_back({part_name(part), *frame});
    }
  }
  std::stable_sort(result.later.begin(), result.later.end(),
                   [](const PartDifference& x, const PartDifference& y) { return x.frame < y.frame; });
  return result;
}

}  // namespace fourlegs::fingerprint
