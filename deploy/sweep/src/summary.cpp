#include <fourlegs/sweep/summary.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fourlegs::sweep {

namespace fs = std::filesystem;

namespace {

std::optional<nlohmann::json> read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// The last line with text in a file: what a launcher that ended early said last.
std::string last_line(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

double number(const nlohmann::json& json, const char* key) {
  const auto it = json.find(key);
  return it != json.end() && it->is_number() ? it->get<double>() : 0.0;
}

const nlohmann::json& object(const nlohmann::json& json, const char* key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const auto it = json.find(key);
  return it != json.end() && it->is_object() ? *it : kEmpty;
}

std::map<std::string, int> penalty_counts(const nlohmann::json& team) {
  std::map<std::string, int> counts;
  for (const auto& [code, count] : object(team, "penalties").items()) {
    if (count.is_number_integer()) counts[code] = count.get<int>();
  }
  return counts;
}

// Fills the figures of a finished match; throws nlohmann::json::exception on a results.json
// that lacks what a finished match has.
void read_figures(const nlohmann::json& results, MatchRow& row) {
  const auto& score = results.at("final_state").at("score");
  row.goals_for = score.at("blue").get<int>();
  row.goals_against = score.at("red").get<int>();
  row.wall_s = results.at("wall_s").get<double>();
  const auto& controller = object(results, "controller");
  nlohmann::json stats = object(controller, "team_statistics");
  if (stats.empty()) {
    stats = object(object(object(object(results, "processes"), "game_controller"), "status"), "team_statistics");
  }
  const double playing_ms = number(stats, "playing_ms");
  row.playing_s = playing_ms / 1000.0;
  const auto& blue = object(stats, "blue");
  const auto& attackers = object(blue, "attackers_ms");
  auto fraction = [&](const char* key) { return playing_ms > 0 ? number(attackers, key) / playing_ms : 0.0; };
  row.one_attacker = fraction("one");
  row.no_attacker = fraction("zero");
  row.two_plus_attackers = fraction("two_or_more");
  row.blue_penalties = penalty_counts(blue);
  row.red_penalties = penalty_counts(object(stats, "red"));
  for (const auto& [name, process] : object(results, "processes").items()) {
    if (name.rfind("robot_agent/blue/", 0) != 0) continue;
    const auto& grabs = object(object(object(process, "status"), "world_model"), "grabs");
    row.grabs += static_cast<int>(number(grabs, "successes"));
    row.grab_attempts += static_cast<int>(number(grabs, "attempts"));
  }
  const auto& stalls = object(results, "stalls");
  row.stalls_over_10s = static_cast<int>(number(stalls, "stalls_over_10s"));
  row.longest_still_s = number(stalls, "longest_still_ball_s");
}

std::string failure_reason(const nlohmann::json& results, const fs::path& run) {
  const std::string outcome = results.value("outcome", std::string("?"));
  if (outcome == "interrupted") return "interrupted: the match was stopped before its end";
  std::string reason;
  for (const auto& failure : results.value("failures", nlohmann::json::array())) {
    if (!failure.is_string()) continue;
    reason += (reason.empty() ? "" : "; ") + failure.get<std::string>();
  }
  // A script's failed expects say what did not hold: the reason names them.
  for (const auto& result : object(results, "script").value("results", nlohmann::json::array())) {
    const std::string text = result.is_object() ? result.value("text", std::string()) : std::string();
    if (text.rfind("FAIL", 0) == 0) reason += (reason.empty() ? "" : "; ") + text;
  }
  if (reason.empty()) reason = "the match " + outcome + " (see " + (run / "launcher.log").string() + ")";
  return reason;
}

Estimate estimate_of(const std::vector<const MatchRow*>& rows, double (*value)(const MatchRow&)) {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto* row : rows) values.push_back(value(*row));
  return estimate(values);
}

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

// "6.10 [5.05, 7.15]"; the interval needs two matches.
std::string with_interval(const Estimate& e, int decimals, double scale = 1.0, const std::string& unit = "") {
  if (e.n == 0) return "-";
  std::string text = fixed(e.mean * scale, decimals) + unit;
  if (e.has_interval()) {
    text += " [" + fixed(e.low() * scale, decimals) + ", " + fixed(e.high() * scale, decimals) + "]";
  }
  return text;
}

std::string p_text(double p) {
  if (p < 1e-4) {
    std::ostringstream out;
    out << std::scientific << std::setprecision(1) << p;
    return out.str();
  }
  return fixed(p, 4);
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

std::string status_name(MatchStatus status) {
  switch (status) {
    case MatchStatus::Finished: return "finished";
    case MatchStatus::Failed: return "failed";
    case MatchStatus::Missing: return "missing";
    case MatchStatus::Running: return "running";
  }
  return "?";
}

// The plots: one white canvas, a title, a y axis with ticks and a label, variants along x.
struct Axes {
  cv::Mat image;
  cv::Rect area;
  double low = 0;
  double high = 1;
  int y(double value) const {
    return area.y + area.height - static_cast<int>(std::lround((value - low) / (high - low) * area.height));
  }
  int x(std::size_t i, std::size_t count) const {
    return area.x + static_cast<int>((static_cast<double>(i) + 0.5) * area.width / static_cast<double>(count));
  }
};

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kBlue(180, 100, 30);
const cv::Scalar kGrey(150, 150, 150);

double nice_step(double span) {
  const double raw = span / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10.0 * power;
}

void draw_axes(Axes& axes, const std::string& title, const std::string& y_label, double scale,
               const std::vector<std::string>& names, int decimals) {
  auto& image = axes.image;
  cv::putText(image, title, {axes.area.x, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
  const double step = nice_step(axes.high - axes.low);
  for (double tick = std::ceil(axes.low / step) * step; tick <= axes.high + 1e-9; tick += step) {
    const int y = axes.y(tick);
    cv::line(image, {axes.area.x, y}, {axes.area.x + axes.area.width, y}, kGrid, 1);
    const double label = std::fabs(tick) < 1e-9 ? 0.0 : tick * scale;  // no "-0"
    cv::putText(image, fixed(label, decimals), {axes.area.x - 52, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, axes.area, kInk, 1);
  cv::putText(image, y_label, {axes.area.x, axes.area.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int x = axes.x(i, names.size());
    int baseline = 0;
    const auto size = cv::getTextSize(names[i], cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &baseline);
    cv::putText(image, names[i], {x - size.width / 2, axes.area.y + axes.area.height + 22}, cv::FONT_HERSHEY_SIMPLEX,
                0.42, kInk, 1, cv::LINE_AA);
  }
}

void error_bar(cv::Mat& image, int x, int y_low, int y_high, const cv::Scalar& colour) {
  cv::line(image, {x, y_low}, {x, y_high}, colour, 2, cv::LINE_AA);
  cv::line(image, {x - 8, y_low}, {x + 8, y_low}, colour, 2, cv::LINE_AA);
  cv::line(image, {x - 8, y_high}, {x + 8, y_high}, colour, 2, cv::LINE_AA);
}

void write_png(const cv::Mat& image, const fs::path& path) {
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error(path.string() + ": cannot write the plot");
}

void goal_difference_plot(const SweepSummary& summary, const fs::path& path) {
  Axes axes{cv::Mat(440, std::max(640, 120 + 150 * static_cast<int>(summary.variants.size())), CV_8UC3,
                    cv::Scalar(255, 255, 255)),
            {}};
  axes.area = cv::Rect(70, 64, axes.image.cols - 100, axes.image.rows - 114);
  double low = 0;
  double high = 0;
  for (const auto& row : summary.matches) {
    if (row.status != MatchStatus::Finished) continue;
    low = std::min(low, static_cast<double>(row.goal_difference()));
    high = std::max(high, static_cast<double>(row.goal_difference()));
  }
  axes.low = low - 1;
  axes.high = high + 1;
  std::vector<std::string> names;
  for (const auto& v : summary.variants) names.push_back(v.name);
  draw_axes(axes, summary.name + ": goal difference per match (grey), mean and 95% interval", "blue - red", 1.0, names,
            0);
  cv::line(axes.image, {axes.area.x, axes.y(0)}, {axes.area.x + axes.area.width, axes.y(0)}, kInk, 1);
  for (std::size_t i = 0; i < summary.variants.size(); ++i) {
    const auto& variant = summary.variants[i];
    const int x = axes.x(i, names.size());
    int k = 0;
    for (const auto& row : summary.matches) {
      if (row.variant != variant.name || row.status != MatchStatus::Finished) continue;
      const int jitter = (k++ % 7 - 3) * 4;  // spread equal values so each match shows
      cv::circle(axes.image, {x - 30 + jitter, axes.y(row.goal_difference())}, 3, kGrey, cv::FILLED, cv::LINE_AA);
    }
    const auto& e = variant.goal_difference;
    if (e.n == 0) continue;
    if (e.has_interval()) error_bar(axes.image, x, axes.y(e.low()), axes.y(e.high()), kBlue);
    cv::circle(axes.image, {x, axes.y(e.mean)}, 6, kBlue, cv::FILLED, cv::LINE_AA);
  }
  write_png(axes.image, path);
}

void attackers_plot(const SweepSummary& summary, const fs::path& path) {
  const int width = std::max(700, 160 + 220 * static_cast<int>(summary.variants.size()));
  cv::Mat image(440, width, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<std::string> names;
  for (const auto& v : summary.variants) names.push_back(v.name);
  // Left: exactly one attacker (the thesis's goal: one robot goes to the ball), right: none and
  // two or more, on their own scale, since they are a few percent.
  const int half = width / 2;
  Axes one{image, cv::Rect(70, 64, half - 100, 320), 0, 1};
  Axes other{image, cv::Rect(half + 60, 64, half - 90, 320), 0, 0.05};
  double lowest = 1.0;
  double highest_other = 0.01;
  for (const auto& v : summary.variants) {
    if (v.one_attacker.n == 0) continue;
    lowest = std::min(lowest, v.one_attacker.low());
    highest_other = std::max({highest_other, v.no_attacker.high(), v.two_plus_attackers.high()});
  }
  one.low = std::max(0.0, std::floor((lowest - 0.02) * 20.0) / 20.0);
  other.high = std::ceil(highest_other * 1.2 * 100.0) / 100.0;
  draw_axes(one, "exactly one blue attacker", "% of playing time", 100.0, names, 0);
  draw_axes(other, "none (grey), two or more (blue)", "% of playing time", 100.0, names, 1);
  for (std::size_t i = 0; i < summary.variants.size(); ++i) {
    const auto& v = summary.variants[i];
    if (v.one_attacker.n == 0) continue;
    const int x = one.x(i, names.size());
    cv::rectangle(image, cv::Point(x - 25, one.y(v.one_attacker.mean)), cv::Point(x + 25, one.y(one.low)),
                  cv::Scalar(230, 200, 170), cv::FILLED);
    if (v.one_attacker.has_interval())
      error_bar(image, x, one.y(v.one_attacker.low()), one.y(v.one_attacker.high()), kBlue);
    const int xo = other.x(i, names.size());
    const std::pair<const Estimate*, cv::Scalar> bars[] = {{&v.no_attacker, kGrey}, {&v.two_plus_attackers, kBlue}};
    int offset = -22;
    for (const auto& [e, colour] : bars) {
      cv::rectangle(image, cv::Point(xo + offset - 14, other.y(e->mean)), cv::Point(xo + offset + 14, other.y(0)),
                    colour, cv::FILLED);
      if (e->has_interval()) error_bar(image, xo + offset, other.y(std::max(0.0, e->low())), other.y(e->high()), kInk);
      offset += 44;
    }
  }
  write_png(image, path);
}

}  // namespace

int MatchRow::blue_penalties_total() const {
  int total = 0;
  for (const auto& [code, count] : blue_penalties) total += count;
  return total;
}

fs::path run_lock_path(const fs::path& sweep_dir, const fs::path& run_dir) {
  return sweep_dir / ".locks" / (run_dir.string() + ".lock");
}

bool run_locked(const fs::path& sweep_dir, const fs::path& run_dir) {
  const int fd = ::open(run_lock_path(sweep_dir, run_dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // never locked: never played by a sweep
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
  ::close(fd);
  return held;
}

bool results_complete(const fs::path& results_json) {
  const auto results = read_json_file(results_json);
  return results && results->is_object() && results->value("outcome", std::string()) == "finished" &&
         results->contains("final_state");
}

MatchRow read_match(const fs::path& sweep_dir, const std::string& variant, std::uint32_t seed, int repeat,
                    const fs::path& dir, double game_s) {
  MatchRow row;
  row.variant = variant;
  row.seed = seed;
  row.repeat = repeat;
  row.dir = dir;
  row.game_s = game_s;
  const fs::path run = sweep_dir / dir;
  std::error_code error;
  if (!fs::is_directory(run, error)) {
    row.reason = "not played yet";
    return row;
  }
  const auto results = read_json_file(run / "results.json");
  if ((!results || results->value("outcome", std::string()) != "finished") && run_locked(sweep_dir, dir)) {
    row.status = MatchStatus::Running;
    row.reason = "being played";
    return row;
  }
  if (!results || !results->is_object()) {
    row.status = MatchStatus::Failed;
    const std::string said = last_line(run / "launcher.log");
    row.reason = fs::exists(run / "results.json", error) ? "results.json is not valid JSON"
                 : said.empty()                          ? "no results.json: the match did not end"
                                                         : "no results.json; the launcher said: " + said;
    return row;
  }
  if (results->value("outcome", std::string()) != "finished") {
    row.status = MatchStatus::Failed;
    row.reason = failure_reason(*results, run);
    return row;
  }
  try {
    read_figures(*results, row);
    row.status = MatchStatus::Finished;
  } catch (const nlohmann::json::exception& e) {
    row.status = MatchStatus::Failed;
    row.reason = std::string("results.json lacks the figures of a finished match: ") + e.what();
  }
  return row;
}

SweepSummary summarise(std::string name, std::vector<MatchRow> matches, const std::vector<std::string>& variant_order) {
  SweepSummary summary;
  summary.name = std::move(name);
  summary.matches = std::move(matches);
  std::set<std::string> codes;
  for (const auto& row : summary.matches) {
    if (row.status != MatchStatus::Finished) continue;
    for (const auto& [code, count] : row.blue_penalties) codes.insert(code);
  }
  summary.penalty_codes.assign(codes.begin(), codes.end());
  for (const auto& name_of_variant : variant_order) {
    VariantSummary v;
    v.name = name_of_variant;
    std::vector<const MatchRow*> rows;
    for (const auto& row : summary.matches) {
      if (row.variant != v.name) continue;
      if (row.status == MatchStatus::Finished) rows.push_back(&row);
      if (row.status == MatchStatus::Failed) ++v.failed;
      if (row.status == MatchStatus::Missing || row.status == MatchStatus::Running) ++v.missing;
    }
    v.finished = static_cast<int>(rows.size());
    for (const auto* row : rows) {
      (row->goals_for > row->goals_against ? v.wins : row->goals_for == row->goals_against ? v.draws : v.losses) += 1;
    }
    v.goals_for = estimate_of(rows, [](const MatchRow& r) { return double(r.goals_for); });
    v.goals_against = estimate_of(rows, [](const MatchRow& r) { return double(r.goals_against); });
    v.goal_difference = estimate_of(rows, [](const MatchRow& r) { return double(r.goal_difference()); });
    v.one_attacker = estimate_of(rows, [](const MatchRow& r) { return r.one_attacker; });
    v.no_attacker = estimate_of(rows, [](const MatchRow& r) { return r.no_attacker; });
    v.two_plus_attackers = estimate_of(rows, [](const MatchRow& r) { return r.two_plus_attackers; });
    v.blue_penalties = estimate_of(rows, [](const MatchRow& r) { return double(r.blue_penalties_total()); });
    v.grabs = estimate_of(rows, [](const MatchRow& r) { return double(r.grabs); });
    v.speed = estimate_of(rows, [](const MatchRow& r) { return r.speed(); });
    std::vector<double> success;
    for (const auto* row : rows) {
      if (row->grab_attempts > 0) success.push_back(double(row->grabs) / row->grab_attempts);
    }
    v.grab_success = estimate(success);
    for (const auto& code : summary.penalty_codes) {
      std::vector<double> counts;
      for (const auto* row : rows) {
        const auto it = row->blue_penalties.find(code);
        counts.push_back(it == row->blue_penalties.end() ? 0.0 : it->second);
      }
      v.penalties[code] = estimate(counts);
    }
    summary.variants.push_back(std::move(v));
  }
  // Every pair on the goal difference: paired by (seed, repeat) where both played it, which
  // takes the seed's own luck out of the difference; Welch's test otherwise.
  for (std::size_t i = 0; i < summary.variants.size(); ++i) {
    for (std::size_t j = i + 1; j < summary.variants.size(); ++j) {
      PairComparison pair{summary.variants[i].name, summary.variants[j].name, {}};
      std::map<std::pair<std::uint32_t, int>, double> of_a;
      std::vector<double> all_a;
      std::vector<double> all_b;
      std::vector<double> paired_a;
      std::vector<double> paired_b;
      for (const auto& row : summary.matches) {
        if (row.status != MatchStatus::Finished || row.variant != pair.a) continue;
        of_a[{row.seed, row.repeat}] = row.goal_difference();
        all_a.push_back(row.goal_difference());
      }
      for (const auto& row : summary.matches) {
        if (row.status != MatchStatus::Finished || row.variant != pair.b) continue;
        all_b.push_back(row.goal_difference());
        if (const auto it = of_a.find({row.seed, row.repeat}); it != of_a.end()) {
          paired_a.push_back(it->second);
          paired_b.push_back(row.goal_difference());
        }
      }
      pair.goal_difference = paired_a.size() >= 2 ? paired_t_test(paired_a, paired_b) : welch_t_test(all_a, all_b);
      summary.comparisons.push_back(pair);
    }
  }
  return summary;
}

SweepSummary summarise(const fs::path& sweep_dir) {
  const fs::path file = sweep_dir / "sweep.json";
  const auto sweep = read_json_file(file);
  if (!sweep || !sweep->is_object()) {
    throw std::runtime_error(file.string() +
                             ": missing or not valid JSON; is this a folder `fourlegs sweep PLAN --out DIR` wrote?");
  }
  std::vector<std::string> order;
  std::map<std::string, double> game_s;
  try {
    for (const auto& variant : sweep->at("variants")) {
      order.push_back(variant.at("name").get<std::string>());
      game_s[order.back()] = variant.at("game_s").get<double>();
    }
    std::vector<MatchRow> rows;
    for (const auto& run : sweep->at("runs")) {
      const auto variant = run.at("variant").get<std::string>();
      rows.push_back(read_match(sweep_dir, variant, run.at("seed").get<std::uint32_t>(), run.at("repeat").get<int>(),
                                run.at("dir").get<std::string>(), game_s[variant]));
    }
    return summarise(sweep->value("name", std::string("sweep")), std::move(rows), order);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not a sweep description (" + e.what() + ")");
  }
}

void print_summary(const SweepSummary& summary, std::ostream& out) {
  out << "## Sweep " << summary.name << "\n\n"
      << "Means per match with their 95 % confidence intervals (Student's t); blue is the variant's team, "
         "\"for\" is blue's.\n\n";
  out << "| variant | finished | failed | to play | won-drawn-lost | goals for | goals against | goal difference | "
         "exactly one "
         "attacker | none | two or more | blue penalties | grabs | grab success | speed |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& v : summary.variants) {
    out << "| " << v.name << " | " << v.finished << " | " << v.failed << " | " << v.missing << " | " << v.wins << "-"
        << v.draws << "-" << v.losses << " | " << with_interval(v.goals_for, 2) << " | "
        << with_interval(v.goals_against, 2) << " | " << with_interval(v.goal_difference, 2) << " | "
        << with_interval(v.one_attacker, 1, 100.0, " %") << " | " << with_interval(v.no_attacker, 1, 100.0, " %")
        << " | " << with_interval(v.two_plus_attackers, 1, 100.0, " %") << " | " << with_interval(v.blue_penalties, 1)
        << " | " << with_interval(v.grabs, 1) << " | " << with_interval(v.grab_success, 1, 100.0, " %") << " | "
        << with_interval(v.speed, 1, 1.0, "x") << " |\n";
  }
  if (!summary.penalty_codes.empty()) {
    out << "\nBlue's penalties per match, by code:\n\n| variant |";
    for (const auto& code : summary.penalty_codes) out << " " << code << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < summary.penalty_codes.size(); ++i) out << "---|";
    out << "\n";
    for (const auto& v : summary.variants) {
      out << "| " << v.name << " |";
      for (const auto& code : summary.penalty_codes) out << " " << with_interval(v.penalties.at(code), 2) << " |";
      out << "\n";
    }
  }
  if (!summary.comparisons.empty()) {
    out << "\nComparisons of the goal difference (a minus b), two-sided:\n\n";
    for (const auto& pair : summary.comparisons) {
      const auto& c = pair.goal_difference;
      out << "- " << pair.a << " - " << pair.b << ": ";
      if (!c.valid) {
        out << "too few finished matches to test (" << c.n_a << " and " << c.n_b << "; 2 each needed)\n";
        continue;
      }
      out << (c.difference >= 0 ? "+" : "") << fixed(c.difference, 2);
      if (std::isfinite(c.t) && c.half_width > 0) {
        out << " [" << fixed(c.difference - c.half_width, 2) << ", " << fixed(c.difference + c.half_width, 2) << "]";
      }
      out << (c.paired ? ", paired t-test over " + std::to_string(c.n_a) + " seeds played by both"
                       : ", Welch's t-test (" + std::to_string(c.n_a) + " and " + std::to_string(c.n_b) +
                             " matches; no seeds in common to pair)")
          << ", t = " << (std::isfinite(c.t) ? fixed(c.t, 2) : std::string(c.t > 0 ? "inf" : "-inf"))
          << ", df = " << fixed(c.df, 1) << ", p = " << p_text(c.p) << "\n";
    }
  }
  bool any_failed = false;
  for (const auto& row : summary.matches) {
    if (row.status == MatchStatus::Finished) continue;
    if (!any_failed) out << "\nNot finished:\n\n";
    any_failed = true;
    out << "- " << row.dir.string() << " (" << status_name(row.status) << "): " << row.reason << "\n";
  }
}

std::vector<fs::path> write_summary_files(const SweepSummary& summary, const fs::path& out_dir) {
  fs::create_directories(out_dir);
  std::vector<fs::path> written;
  auto open = [&](const std::string& leaf) {
    written.push_back(out_dir / leaf);
    std::ofstream file(written.back());
    if (!file) throw std::runtime_error(written.back().string() + ": cannot write (check the folder)");
    return file;
  };
  {
    auto csv = open("matches.csv");
    csv << "variant,seed,repeat,dir,status,reason,goals_for,goals_against,goal_difference,one_attacker,no_attacker,"
           "two_plus_attackers,blue_penalties,red_penalties";
    for (const auto& code : summary.penalty_codes) csv << ",blue_" << code;
    csv << ",grabs,grab_attempts,stalls_over_10s,longest_still_s,playing_s,game_s,wall_s,speed\n";
    for (const auto& row : summary.matches) {
      const bool done = row.status == MatchStatus::Finished;
      int red_total = 0;
      for (const auto& [code, count] : row.red_penalties) red_total += count;
      csv << csv_field(row.variant) << "," << row.seed << "," << row.repeat + 1 << "," << csv_field(row.dir.string())
          << "," << status_name(row.status) << "," << csv_field(row.reason);
      if (!done) {
        csv << std::string(16 + summary.penalty_codes.size(), ',') << "\n";
        continue;
      }
      csv << "," << row.goals_for << "," << row.goals_against << "," << row.goal_difference() << ","
          << fixed(row.one_attacker, 5) << "," << fixed(row.no_attacker, 5) << "," << fixed(row.two_plus_attackers, 5)
          << "," << row.blue_penalties_total() << "," << red_total;
      for (const auto& code : summary.penalty_codes) {
        const auto it = row.blue_penalties.find(code);
        csv << "," << (it == row.blue_penalties.end() ? 0 : it->second);
      }
      csv << "," << row.grabs << "," << row.grab_attempts << "," << row.stalls_over_10s << ","
          << fixed(row.longest_still_s, 2) << "," << fixed(row.playing_s, 1) << "," << fixed(row.game_s, 1) << ","
          << fixed(row.wall_s, 1) << "," << fixed(row.speed(), 2) << "\n";
    }
  }
  {
    auto csv = open("variants.csv");
    csv << "variant,finished,failed,missing,wins,draws,losses,metric,n,mean,ci_low,ci_high\n";
    for (const auto& v : summary.variants) {
      const std::vector<std::pair<std::string, const Estimate*>> metrics = {
          {"goals_for", &v.goals_for},
          {"goals_against", &v.goals_against},
          {"goal_difference", &v.goal_difference},
          {"one_attacker", &v.one_attacker},
          {"no_attacker", &v.no_attacker},
          {"two_plus_attackers", &v.two_plus_attackers},
          {"blue_penalties", &v.blue_penalties},
          {"grabs", &v.grabs},
          {"grab_success", &v.grab_success},
          {"speed", &v.speed}};
      auto line = [&](const std::string& metric, const Estimate& e) {
        csv << csv_field(v.name) << "," << v.finished << "," << v.failed << "," << v.missing << "," << v.wins << ","
            << v.draws << "," << v.losses << "," << metric << "," << e.n << "," << fixed(e.mean, 5) << ",";
        if (e.has_interval())
          csv << fixed(e.low(), 5) << "," << fixed(e.high(), 5);
        else
          csv << ",";
        csv << "\n";
      };
      for (const auto& [metric, e] : metrics) line(metric, *e);
      for (const auto& [code, e] : v.penalties) line("blue_penalty_" + code, e);
    }
  }
  {
    auto md = open("summary.md");
    print_summary(summary, md);
  }
  written.push_back(out_dir / "goal_difference.png");
  goal_difference_plot(summary, written.back());
  written.push_back(out_dir / "attackers.png");
  attackers_plot(summary, written.back());
  return written;
}

}  // namespace fourlegs::sweep
