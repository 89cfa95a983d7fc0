#include "compare.hpp"

#include <fourlegs/fingerprint/compare.hpp>
#include <fourlegs/league/frame_clock.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>

namespace fourlegs::launcher {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTraceFile = "world.fingerprint";

fs::path trace_of(const fs::path& run) { return fs::is_directory(run) ? run / kTraceFile : run; }

std::string frame_text(std::uint32_t frame) {
  char text[64];
  std::snprintf(text, sizeof text, "frame %u (%.2f s)", frame, static_cast<double>(frame) * league::kFrameSeconds);
  return text;
}

// The game's outcome in a run folder's results.json, or null without one.
nlohmann::json game_of(const fs::path& run) {
  if (!fs::is_directory(run)) return nullptr;
  std::ifstream in(run / "results.json");
  if (!in) return nullptr;
  const nlohmann::json results = nlohmann::json::parse(in, nullptr, false);
  if (results.is_discarded() || !results.is_object()) return nullptr;
  return results.value("final_state", nlohmann::json());
}

void print_difference(const fingerprint::TraceComparison& comparison, std::ostream& out) {
  if (comparison.other_frame) {
    out << "first difference: the runs step differently after " << comparison.frames_compared
        << " identical frames: " << frame_text(*comparison.first_difference) << " in A, "
        << frame_text(*comparison.other_frame) << " in B\n";
    return;
  }
  out << "first difference: " << frame_text(*comparison.first_difference) << ", after " << comparison.frames_compared
      << " identical frames\n";
  out << "  differs there:";
  for (const auto& part : comparison.parts_at_first)
    out << " " << part << (&part == &comparison.parts_at_first.back() ? "" : ",");
  out << "\n";
  for (const auto& later : comparison.later)
    out << "  then: " << later.part << " from " << frame_text(later.frame) << "\n";
}

}  // namespace

int compare_runs(const fs::path& a, const fs::path& b, std::ostream& out, std::ostream& err) {
  const fingerprint::Trace trace_a = fingerprint::read_trace(trace_of(a));
  const fingerprint::Trace trace_b = fingerprint::read_trace(trace_of(b));
  for (const auto* trace : {&trace_a, &trace_b}) {
    if (!trace->error.empty()) {
      err << "fourlegs compare: " << trace->error << "\n";
      return 2;
    }
  }
  const fingerprint::TraceComparison comparison = fingerprint::compare_traces(trace_a.frames, trace_b.frames);
  out << "A: " << a.string() << " (" << comparison.frames_a << " frames)\n";
  out << "B: " << b.string() << " (" << comparison.frames_b << " frames)\n";
  bool identical = comparison.identical();
  if (comparison.first_difference) {
    print_difference(comparison, out);
  } else if (comparison.frames_a != comparison.frames_b) {
    out << "the world agrees in all " << comparison.frames_compared << " frames both runs have; "
        << (comparison.frames_a > comparison.frames_b ? "A" : "B") << " ran on for "
        << (comparison.frames_a > comparison.frames_b ? comparison.frames_a - comparison.frames_b
                                                      : comparison.frames_b - comparison.frames_a)
        << " more\n";
  } else {
    out << "the world agrees in all " << comparison.frames_compared << " frames"
        << (trace_a.frames.empty() ? "" : ", chain " + fingerprint::hash_text(trace_a.frames.back().chain)) << "\n";
  }
  const nlohmann::json game_a = game_of(a);
  const nlohmann::json game_b = game_of(b);
  if (!game_a.is_null() && !game_b.is_null()) {
    if (game_a == game_b) {
      out << "final state: the same, " << game_a.dump() << "\n";
    } else {
      out << "final state: A " << game_a.dump() << ", B " << game_b.dump() << "\n";
      identical = false;
    }
  }
  return identical ? 0 : 1;
}

}  // namespace fourlegs::launcher
