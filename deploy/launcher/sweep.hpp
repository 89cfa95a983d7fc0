#pragma once
// `fourlegs sweep PLAN --out DIR`: plays every match of a sweep plan (docs/sweeps.md), each as
// its own `fourlegs match` in its own run folder under DIR, on this machine (N at once, each on
// its own DDS domain) or as a Slurm array job. Rerunning the same command plays only what is not
// complete yet. `fourlegs sweep summary DIR` summarises what DIR holds.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace fourlegs::launcher {

struct SweepOptions {
  std::filesystem::path plan;
  std::filesystem::path out;
  std::string engine = "local";   // local or slurm
  int jobs = 0;                   // local: matches at once; 0: the plan's jobs
  bool wait = true;               // slurm: wait for the array job to end
  std::optional<int> task;        // one run of the plan (what a Slurm array task runs)
  std::filesystem::path bin_dir;  // where `fourlegs` itself is
  bool progress = false;          // the progress line on stderr (a terminal)
};

// 0: every match is complete; 1: some failed (listed); 2: a bad plan or folder; 130: stopped.
int run_sweep(const SweepOptions& options, std::ostream& out, std::ostream& err);
// 0, or 2 when DIR is not a sweep's folder.
int sweep_summary(const std::filesystem::path& dir, std::ostream& out, std::ostream& err);

}  // namespace fourlegs::launcher
