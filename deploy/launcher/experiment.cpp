#include "experiment.hpp"

#include <fourlegs/experiments/experiment.hpp>

#include <ostream>

namespace fourlegs::launcher {

void list_experiments(std::ostream& out) {
  for (const auto& experiment : experiments::all_experiments()) {
    out << experiment.name << "  (" << experiment.default_runs << " runs per condition)\n    " << experiment.summary
        << "\n";
  }
}

int run_experiment(const ExperimentCommand& command, std::ostream& out, std::ostream& err) {
  const experiments::Experiment* experiment = experiments::find_experiment(command.name);
  if (experiment == nullptr) {
    err << "fourlegs experiment: no experiment '" << command.name << "'; `fourlegs experiment --list` names them\n";
    return 2;
  }
  experiments::ExperimentOptions options;
  options.runs = command.runs;
  options.seed = command.seed;
  options.gap = command.gap;
  experiments::ProgressBar bar(err, experiment->name);
  if (command.progress) options.progress = [&bar](int done, int total) { bar.update(done, total); };
  const experiments::ExperimentResult result = experiment->run(options);
  if (command.progress) bar.finish();
  experiments::print_result(result, out);
  out << "\ncsv:  " << experiments::write_csv(result, command.out_dir).string() << "\n";
  out << "plot: " << experiments::write_plot(result, command.out_dir).string() << "\n";
  return result.all_checks_hold() ? 0 : 1;
}

}  // namespace fourlegs::launcher
