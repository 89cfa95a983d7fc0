#pragma once
// `fourlegs experiment`: runs one of the thesis's experiments (docs/experiments.md) and prints
// our table beside the thesis's, with the CSV and the plot in the output folder.

#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

namespace fourlegs::launcher {

struct ExperimentCommand {
  std::string name;
  int runs = 0;  // 0: the experiment's default
  std::uint32_t seed = 1;
  std::filesystem::path out_dir;
  world_sim::RealityGap gap;
  bool progress = true;
};

// The experiments `--list` names, one per line with its summary.
void list_experiments(std::ostream& out);
// 0 when every check holds, 1 when one fails, 2 for an unknown experiment.
int run_experiment(const ExperimentCommand& command, std::ostream& out, std::ostream& err);

}  // namespace fourlegs::launcher
