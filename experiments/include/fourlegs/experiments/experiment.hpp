#pragma once
// The thesis's experiments on the simulator (docs/experiments.md). Each experiment repeats one
// setup of the thesis N times per condition with the real onboard code on the simulator, in one
// process and lock-step, so a run is repeatable from its seed. It counts the outcomes the thesis
// counts, beside the thesis's own table, and judges the directions the thesis found.

#include <fourlegs/world_sim/reality_gap.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace fourlegs::experiments {

struct ExperimentOptions {
  int runs = 0;            // per condition; 0: the experiment's default
  std::uint32_t seed = 1;  // run i of a condition uses seed + i
  world_sim::RealityGap gap;
  // Called after every run with the runs done and the runs in all.
  std::function<void(int done, int total)> progress;
};

// One condition of a table (a variant at a distance, say): our counts per outcome beside the
// thesis's. The first outcome is the success.
struct ConditionRow {
  std::string variant;             // "without clip"; one line of the plot
  double x = 0.0;                  // the condition's value on the plot's axis (a distance, ...)
  std::string condition;           // "130 cm"
  std::vector<int> counts;         // ours, per ExperimentResult::outcomes
  std::vector<int> thesis_counts;  // the thesis's, per ExperimentResult::thesis_outcomes; empty: not measured
  // Figures beside the counts (goals per run), per ExperimentResult::figures: ours and the thesis's.
  std::vector<double> figures;
  std::vector<double> thesis_figures;

  int runs() const;
  double success_rate() const;  // counts[0] / runs; 0 without runs
  std::optional<double> thesis_success_rate() const;
};

// A direction or a bound the thesis's results imply, judged on our counts.
// A direction (one condition beats another) holds at any fair N and is what CI checks at a small
// N; a bound (at most 50 %) is judged at the N the docs report.
struct Check {
  std::string what;
  bool holds = false;
  bool direction = false;
};

struct ExperimentResult {
  std::string name;                          // "spin-tracking"
  std::string title;                         // "2.4.1 tracking when turning (Tables 2.2 and 2.3)"
  std::string x_label;                       // "ball distance (cm)"
  std::vector<std::string> outcomes;         // ours; the first is the success
  std::vector<std::string> thesis_outcomes;  // the thesis's columns
  std::vector<std::string> figures;          // "goals per run": a figure of each row, not a count
  std::vector<ConditionRow> rows;
  std::vector<Check> checks;
  int runs_per_condition = 0;
  std::uint32_t seed = 1;

  bool all_checks_hold() const;
  bool directions_hold() const;
};

// The runs of an experiment: run i of a condition uses seed options.seed + i, and
// options.progress hears of every run done out of `total_runs`.
class RunCounter {
 public:
  RunCounter(const ExperimentOptions& options, int total_runs) : options_(options), total_(total_runs) {}
  // `runs` runs of one condition; `run` plays the run of a seed.
  void each(int runs, const std::function<void(std::uint32_t seed)>& run);
  // The same, counting each run's outcome (the index `run` returns) into row.counts.
  void count(ConditionRow& row, int runs, const std::function<std::size_t(std::uint32_t seed)>& run);

 private:
  const ExperimentOptions& options_;
  int total_;
  int done_ = 0;
};

struct Experiment {
  std::string name;
  std::string summary;
  int default_runs = 0;
  std::function<ExperimentResult(const ExperimentOptions&)> run;
};

// Every experiment `fourlegs experiment` knows, in the thesis's order.
const std::vector<Experiment>& all_experiments();
const Experiment* find_experiment(const std::string& name);

// Our table beside the thesis's, and the checks.
void print_result(const ExperimentResult& result, std::ostream& out);
// <dir>/<name>.csv: one line per condition and outcome, ours and the thesis's.
std::filesystem::path write_csv(const ExperimentResult& result, const std::filesystem::path& dir);
// <dir>/<name>.png: the success rate of each variant against the condition's axis, ours as
// lines with points, the thesis's as hollow marks of the same colour.
std::filesystem::path write_plot(const ExperimentResult& result, const std::filesystem::path& dir);

// A progress bar on `out` ("[=====     ] 120/240 runs"), redrawn in place.
class ProgressBar {
 public:
  ProgressBar(std::ostream& out, std::string label);
  void update(int done, int total);
  void finish();

 private:
  std::ostream& out_;
  std::string label_;
  int last_drawn_ = -1;
};

}  // namespace fourlegs::experiments
