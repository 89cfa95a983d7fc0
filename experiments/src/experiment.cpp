#include <fourlegs/experiments/experiment.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <ostream>
#include <stdexcept>

namespace fourlegs::experiments {

int ConditionRow::runs() const { return std::accumulate(counts.begin(), counts.end(), 0); }

double ConditionRow::success_rate() const {
  const int total = runs();
  return total > 0 && !counts.empty() ? static_cast<double>(counts.front()) / total : 0.0;
}

std::optional<double> ConditionRow::thesis_success_rate() const {
  const int total = std::accumulate(thesis_counts.begin(), thesis_counts.end(), 0);
  if (total <= 0) return std::nullopt;
  return static_cast<double>(thesis_counts.front()) / total;
}

void RunCounter::each(int runs, const std::function<void(std::uint32_t seed)>& run) {
  for (int i = 0; i < runs; ++i) {
    run(options_.seed + static_cast<std::uint32_t>(i));
    if (options_.progress) options_.progress(++done_, total_);
  }
}

void RunCounter::count(ConditionRow& row, int runs, const std::function<std::size_t(std::uint32_t seed)>& run) {
  each(runs, [&](std::uint32_t seed) {
    const std::size_t outcome = run(seed);
    if (outcome >= row.counts.size()) row.counts.resize(outcome + 1, 0);
    ++row.counts[outcome];
  });
}

bool ExperimentResult::all_checks_hold() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& check) { return check.holds; });
}

bool ExperimentResult::directions_hold() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& check) { return !check.direction || check.holds; });
}

const Experiment* find_experiment(const std::string& name) {
  for (const Experiment& experiment : all_experiments()) {
    if (experiment.name == name) return &experiment;
  }
  return nullptr;
}

namespace {

std::string percent(double rate) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * rate);
  return text;
}

std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

}  // namespace

void print_result(const ExperimentResult& result, std::ostream& out) {
  out << result.title << "\n";
  out << result.runs_per_condition << " runs per condition, seeds " << result.seed << " to "
      << result.seed + static_cast<std::uint32_t>(std::max(result.runs_per_condition, 1)) - 1 << "\n\n";
  std::vector<std::string> header{"variant", "condition"};
  for (const auto& outcome : result.outcomes) header.push_back(outcome);
  header.emplace_back("ours");
  for (const auto& figure : result.figures) header.push_back(figure);
  for (const auto& outcome : result.thesis_outcomes) header.push_back("thesis " + outcome);
  header.emplace_back("thesis");
  for (const auto& figure : result.figures) header.push_back("thesis " + figure);
  const auto figure_text = [](const std::vector<double>& figures, std::size_t i) {
    if (i >= figures.size()) return std::string("-");
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", figures[i]);
    return std::string(text);
  };
  std::vector<std::vector<std::string>> lines{header};
  for (const ConditionRow& row : result.rows) {
    std::vector<std::string> line{row.variant, row.condition};
    for (int count : row.counts) line.push_back(std::to_string(count));
    line.push_back(percent(row.success_rate()));
    for (std::size_t i = 0; i < result.figures.size(); ++i) line.push_back(figure_text(row.figures, i));
    for (std::size_t i = 0; i < result.thesis_outcomes.size(); ++i) {
      line.push_back(i < row.thesis_counts.size() ? std::to_string(row.thesis_counts[i]) : "-");
    }
    const auto thesis = row.thesis_success_rate();
    line.push_back(thesis ? percent(*thesis) : "-");
    for (std::size_t i = 0; i < result.figures.size(); ++i) line.push_back(figure_text(row.thesis_figures, i));
    lines.push_back(std::move(line));
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : lines) {
    for (std::size_t i = 0; i < line.size() && i < widths.size(); ++i) widths[i] = std::max(widths[i], line[i].size());
  }
  for (const auto& line : lines) {
    for (std::size_t i = 0; i < line.size(); ++i) out << pad(line[i], widths[i] + 2);
    out << "\n";
  }
  out << "\n";
  for (const Check& check : result.checks) {
    out << (check.holds ? "  holds  " : "  FAILS  ") << (check.direction ? "direction  " : "bound      ") << check.what
        << "\n";
  }
}

std::filesystem::path write_csv(const ExperimentResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  auto path = dir / (result.name + ".csv");
  std::ofstream file(path);
  file << "experiment,variant,condition,x,source,outcome,count,runs,success_rate\n";
  for (const ConditionRow& row : result.rows) {
    const auto line = [&](const char* source, const std::string& outcome, int count, int runs, double rate) {
      char rate_text[16];
      std::snprintf(rate_text, sizeof rate_text, "%.4f", rate);
      file << result.name << ',' << row.variant << ',' << row.condition << ',' << row.x << ',' << source << ','
           << outcome << ',' << count << ',' << runs << ',' << rate_text << "\n";
    };
    for (std::size_t i = 0; i < row.counts.size() && i < result.outcomes.size(); ++i) {
      line("ours", result.outcomes[i], row.counts[i], row.runs(), row.success_rate());
    }
    // A figure's line carries its value in the count column (and our runs it is taken over).
    const auto figure_line = [&](const char* source, const std::string& figure, double value, const std::string& runs) {
      char value_text[32];
      std::snprintf(value_text, sizeof value_text, "%.4f", value);
      file << result.name << ',' << row.variant << ',' << row.condition << ',' << row.x << ',' << source << ','
           << figure << ',' << value_text << ',' << runs << ",\n";
    };
    for (std::size_t i = 0; i < row.figures.size() && i < result.figures.size(); ++i) {
      figure_line("ours", result.figures[i], row.figures[i], std::to_string(result.runs_per_condition));
    }
    for (std::size_t i = 0; i < row.thesis_figures.size() && i < result.figures.size(); ++i) {
      figure_line("thesis", result.figures[i], row.thesis_figures[i], "");
    }
    const int thesis_runs = std::accumulate(row.thesis_counts.begin(), row.thesis_counts.end(), 0);
    for (std::size_t i = 0; i < row.thesis_counts.size() && i < result.thesis_outcomes.size(); ++i) {
      line("thesis", result.thesis_outcomes[i], row.thesis_counts[i], thesis_runs,
           row.thesis_success_rate().value_or(0));
    }
  }
  file.flush();
  if (!file) throw std::runtime_error(path.string() + ": cannot write the results (check the disk and --out)");
  return path;
}

namespace {

constexpr int kPlotWidthPx = 720;
constexpr int kPlotHeightPx = 480;
constexpr int kMarginLeftPx = 70;
constexpr int kMarginRightPx = 180;
constexpr int kMarginTopPx = 50;
constexpr int kMarginBottomPx = 60;

const std::vector<cv::Scalar>& series_colours() {
  static const std::vector<cv::Scalar> colours{{200, 90, 20}, {30, 110, 230}, {40, 160, 40}, {150, 40, 160}};
  return colours;
}

}  // namespace

std::filesystem::path write_plot(const ExperimentResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  cv::Mat image(kPlotHeightPx, kPlotWidthPx, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_min = 0.0;
  double x_max = 1.0;
  if (!result.rows.empty()) {
    const auto [low, high] = std::minmax_element(
        result.rows.begin(), result.rows.end(), [](const ConditionRow& a, const ConditionRow& b) { return a.x < b.x; });
    x_min = low->x;
    x_max = high->x > low->x ? high->x : low->x + 1.0;
  }
  const double span = x_max - x_min;
  x_min -= 0.05 * span;
  x_max += 0.05 * span;
  const int plot_w = kPlotWidthPx - kMarginLeftPx - kMarginRightPx;
  const int plot_h = kPlotHeightPx - kMarginTopPx - kMarginBottomPx;
  const auto to_px = [&](double x, double rate) {
    return cv::Point(kMarginLeftPx + static_cast<int>((x - x_min) / (x_max - x_min) * plot_w),
                     kMarginTopPx + static_cast<int>((1.0 - rate) * plot_h));
  };
  const cv::Scalar ink(40, 40, 40);
  const cv::Scalar grid(225, 225, 225);
  for (int tick = 0; tick <= 10; ++tick) {
    const double rate = tick / 10.0;
    cv::line(image, to_px(x_min, rate), to_px(x_max, rate), grid, 1);
    if (tick % 2 == 0) {
      cv::putText(image, std::to_string(tick * 10) + "%", to_px(x_min, rate) + cv::Point(-50, 5),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
    }
  }
  std::map<double, std::string> x_ticks;
  for (const ConditionRow& row : result.rows) x_ticks.emplace(row.x, row.condition);
  // Labels closer than a label's width take turns on two rows.
  int last_label_px = -1000;
  bool lower_row = false;
  for (const auto& [x, label] : x_ticks) {
    const cv::Point tick = to_px(x, 0.0);
    cv::line(image, tick, tick + cv::Point(0, 5), ink, 1);
    lower_row = tick.x - last_label_px < 60 && !lower_row;
    if (!lower_row) last_label_px = tick.x;
    cv::putText(image, label, tick + cv::Point(-18, lower_row ? 36 : 20), cv::FONT_HERSHEY_SIMPLEX, 0.42, ink, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, to_px(x_min, 1.0), to_px(x_max, 0.0), ink, 1);
  cv::putText(image, result.title, {kMarginLeftPx, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
  cv::putText(image, result.x_label, {kMarginLeftPx + plot_w / 2 - 60, kPlotHeightPx - 8}, cv::FONT_HERSHEY_SIMPLEX,
              0.45, ink, 1, cv::LINE_AA);
  cv::putText(image, "success", {8, kMarginTopPx - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);

  std::vector<std::string> variants;
  for (const ConditionRow& row : result.rows) {
    if (std::find(variants.begin(), variants.end(), row.variant) == variants.end()) variants.push_back(row.variant);
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const cv::Scalar colour = series_colours()[v % series_colours().size()];
    std::vector<const ConditionRow*> rows;
    for (const ConditionRow& row : result.rows) {
      if (row.variant == variants[v]) rows.push_back(&row);
    }
    std::sort(rows.begin(), rows.end(), [](const ConditionRow* a, const ConditionRow* b) { return a->x < b->x; });
    std::optional<cv::Point> previous;
    std::optional<cv::Point> previous_thesis;
    for (const ConditionRow* row : rows) {
      const cv::Point ours = to_px(row->x, row->success_rate());
      if (previous) cv::line(image, *previous, ours, colour, 2, cv::LINE_AA);
      cv::circle(image, ours, 4, colour, cv::FILLED, cv::LINE_AA);
      previous = ours;
      if (const auto thesis = row->thesis_success_rate()) {
        const cv::Point mark = to_px(row->x, *thesis);
        if (previous_thesis) cv::line(image, *previous_thesis, mark, colour, 1, cv::LINE_AA);
        cv::circle(image, mark, 6, colour, 2, cv::LINE_AA);
        previous_thesis = mark;
      }
    }
    const cv::Point legend(kMarginLeftPx + plot_w + 15, kMarginTopPx + 20 + static_cast<int>(v) * 44);
    cv::line(image, legend, legend + cv::Point(24, 0), colour, 2, cv::LINE_AA);
    cv::circle(image, legend + cv::Point(12, 0), 4, colour, cv::FILLED, cv::LINE_AA);
    cv::putText(image, "ours " + variants[v], legend + cv::Point(30, 5), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1,
                cv::LINE_AA);
    cv::circle(image, legend + cv::Point(12, 20), 6, colour, 2, cv::LINE_AA);
    cv::putText(image, "thesis", legend + cv::Point(30, 25), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  auto path = dir / (result.name + ".png");
  if (!cv::imwrite(path.string(), image)) {
    throw std::runtime_error(path.string() + ": cannot write the plot (check the disk and --out)");
  }
  return path;
}

ProgressBar::ProgressBar(std::ostream& out, std::string label) : out_(out), label_(std::move(label)) {}

void ProgressBar::update(int done, int total) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  if (filled == last_drawn_ && done != total) return;
  last_drawn_ = filled;
  out_ << '\r' << label_ << " [" << std::string(static_cast<std::size_t>(filled), '=')
       << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] " << done << '/' << total << " runs"
       << std::flush;
}

void ProgressBar::finish() { out_ << "\n" << std::flush; }

}  // namespace fourlegs::experiments
