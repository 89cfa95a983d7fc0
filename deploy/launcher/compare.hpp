#pragma once
// `fourlegs compare RUN_A RUN_B` (docs/determinism.md): the first frame where two runs' worlds
// differ, what differs there and what follows, and whether their results agree.

#include <filesystem>
#include <iosfwd>

namespace fourlegs::launcher {

// A run is a run folder (its world.fingerprint and results.json) or a fingerprint file. Prints
// the comparison to `out`; returns 0 when the runs are identical, 1 when they differ and 2 when
// a run cannot be read (the error, on `err`, names the file and the fix).
int compare_runs(const std::filesystem::path& a, const std::filesystem::path& b, std::ostream& out, std::ostream& err);

}  // namespace fourlegs::launcher
