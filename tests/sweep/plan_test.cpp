#include "support/temp_dir.hpp"

#include <fourlegs/sweep/plan.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace fourlegs::sweep {
namespace {

namespace fs = std::filesystem;
using fourlegs::testing::TempDir;

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The message of the PlanError that loading `text` as dir/plan.yaml throws ("" when none).
std::string error_of(const TempDir& dir, const std::string& text) {
  try {
    (void)load_plan(write(dir.path(), "plan.yaml", text));
  } catch (const PlanError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepPlan, ExpandsVariantsSeedsAndRepeatsOverTheBase) {
  TempDir dir;
  write(dir.path(), "base.yaml", "match: {clock: lockstep}\ngame: {half_duration_s: 60}\n");
  write(dir.path(), "goal.gcs", "at 5 expect state PLAYING\n");
  const Plan plan = load_plan(write(dir.path(), "plan.yaml", R"(name: study
base: base.yaml
seeds: [1-3, 7]
config:
  game: {halves: 1}
variants:
  - name: thesis
  - name: both-baseline
    blue: baseline
    config: {game: {half_duration_s: 30}, teams: {red: {robots: 2}}}
    script: goal.gcs
    seeds: 4
    repeats: 2
)"));
  EXPECT_EQ(plan.name, "study");
  ASSERT_EQ(plan.variants.size(), 2u);
  const Variant& thesis = plan.variants[0];
  EXPECT_EQ(thesis.seeds, (std::vector<std::uint32_t>{1, 2, 3, 7}));
  EXPECT_EQ(thesis.config.half_duration_s, 60);  // the base's
  EXPECT_EQ(thesis.config.halves, 1);            // the plan's config over it
  ASSERT_EQ(thesis.config.teams.size(), 2u);     // the base names no teams: the default two
  EXPECT_EQ(thesis.config.teams[0].behaviour, league::Behaviour::Thesis);
  EXPECT_TRUE(thesis.script.empty());
  const Variant& other = plan.variants[1];
  EXPECT_EQ(other.config.half_duration_s, 30);
  EXPECT_EQ(other.config.halves, 1);
  ASSERT_EQ(other.config.teams.size(), 2u);
  EXPECT_EQ(other.config.teams[0].behaviour, league::Behaviour::Baseline);
  EXPECT_EQ(other.config.teams[1].robots, 2);
  EXPECT_EQ(other.config.teams[1].behaviour, league::Behaviour::Baseline);
  EXPECT_EQ(other.script, fs::canonical(dir.path() / "goal.gcs"));
  // The config is what the launcher reads back: the same settings from the text.
  const auto reread = runtime::parse_match_config(other.config_yaml, "reread");
  EXPECT_EQ(reread.half_duration_s, 30);
  EXPECT_EQ(reread.teams[1].robots, 2);

  const auto runs = plan.runs();
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].dir, fs::path("thesis/seed-1"));
  EXPECT_EQ(runs[3].dir, fs::path("thesis/seed-7"));
  EXPECT_EQ(runs[4].dir, fs::path("both-baseline/seed-4-r1"));
  EXPECT_EQ(runs[5].dir, fs::path("both-baseline/seed-4-r2"));
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, static_cast<int>(i));
}

TEST(SweepPlan, ErrorsNameTheFileTheLineAndTheKey) {
  TempDir dir;
  const std::string file = (dir.path() / "plan.yaml").string();
  struct Case {
    std::string text;
    std::string line;  // "plan.yaml:N"
    std::string key;
  };
  const std::vector<Case> cases = {
      {"name: x\ncolour: blue\nvariants: [{name: a}]\n", ":2:", "'colour' is not a plan setting"},
      {"variants:\n  - name: a\n    config:\n      game: {half_secs: 30}\n",
       ":4:", "'game.half_secs' is not a known setting"},
      {"variants:\n  - name: a\n    config:\n      game:\n        halves: 3\n",
       ":5:", "'game.halves' is 3, expected 1 to 2"},
      {"repeats: 0\nvariants: [{name: a}]\n", ":1:", "'repeats' is 0, expected 1 to 1000"},
      {"seeds: 5-2\nvariants: [{name: a}]\n", ":1:", "'seeds' has '5-2'"},
      {"seeds: [1, 1-3]\nvariants: [{name: a}]\n", ":1:", "names seed 1 twice"},
      {"variants:\n  - name: a\n    config: {match: {seed: 4}}\n",
       ":3:", "'config.match.seed' is set by the plan's seeds"},
      {"variants:\n  - name: a\n    blue: champion\n",
       ":3:", "'variants[0].blue' is 'champion', expected thesis, strong or baseline"},
      {"variants:\n  - name: a b\n", ":2:", "'variants[0].name' is 'a b'"},
      {"variants:\n  - name: a\n  - name: a\n", ":3:", "variant 'a' is named twice"},
      {"variants:\n  - blue: thesis\n", ":2:", "has no name"},
      {"base: nowhere.yaml\nvariants: [{name: a}]\n", ":1:", "'base' is 'nowhere.yaml', which is not a file"},
      {"slurm: {cpus: 4}\nvariants: [{name: a}]\n", ":1:", "'slurm.cpus' is not a plan setting"},
      {"slurm:\n  mem: 2 GB\nvariants: [{name: a}]\n", ":2:", "'slurm.mem' is '2 GB', expected a memory size"},
      {"slurm:\n  time_limit: \"1h\\n#SBATCH --x\"\nvariants: [{name: a}]\n", ":2:", "'slurm.time_limit' is '1h"},
      {"name: x\n", "", "'variants' must be a list of at least one variant"},
      {"variants: [{name: a}\n", ":2:", "not valid YAML"},
      {"variants:\n  - name: a\n    config: {match: {hosts: netns, fault_injection: true}}\n",
       ":2:", "cannot be true with match.hosts: netns"},
  };
  for (const auto& c : cases) {
    const std::string error = error_of(dir, c.text);
    EXPECT_NE(error.find(file + c.line), std::string::npos) << "plan:\n" << c.text << "error: " << error;
    EXPECT_NE(error.find(c.key), std::string::npos) << "plan:\n" << c.text << "error: " << error;
  }
}

TEST(SweepPlan, AMatrixPlaysEveryCombination) {
  TempDir dir;
  write(dir.path(), "goal.gcs", "at 5 expect state PLAYING\n");
  const Plan plan = load_plan(write(dir.path(), "plan.yaml", R"(seeds: 1-2
variants:
  - name: reference
matrix:
  blue: [thesis, baseline]
  config.game.half_duration_s: [60, 120]
  script: [goal.gcs]
)"));
  ASSERT_EQ(plan.variants.size(), 5u);
  EXPECT_EQ(plan.variants[0].name, "reference");
  EXPECT_EQ(plan.variants[1].name, "blue-thesis_half_duration_s-60_script-goal");
  EXPECT_EQ(plan.variants[2].name, "blue-thesis_half_duration_s-120_script-goal");
  EXPECT_EQ(plan.variants[3].name, "blue-baseline_half_duration_s-60_script-goal");
  EXPECT_EQ(plan.variants[4].name, "blue-baseline_half_duration_s-120_script-goal");
  EXPECT_EQ(plan.variants[3].config.teams[0].behaviour, league::Behaviour::Baseline);
  EXPECT_EQ(plan.variants[3].config.half_duration_s, 60);
  EXPECT_EQ(plan.variants[4].config.half_duration_s, 120);
  EXPECT_EQ(plan.variants[4].script, fs::canonical(dir.path() / "goal.gcs"));
  EXPECT_EQ(plan.variants[4].seeds.size(), 2u);
  EXPECT_EQ(plan.runs().size(), 10u);

  // A bad value names its own line.
  const std::string file = (dir.path() / "plan.yaml").string();
  const std::string error = error_of(dir, "matrix:\n  config.game.half_duration_s:\n    - 60\n    - 99999\n");
  EXPECT_NE(error.find(file + ":4: 'game.half_duration_s' is 99999"), std::string::npos) << error;
  const std::string unknown = error_of(dir, "matrix:\n  colour: [blue]\n");
  EXPECT_NE(unknown.find(file + ":2: 'matrix.colour' is not a matrix dimension"), std::string::npos) << unknown;
}

TEST(SweepPlan, SeedItems) {
  EXPECT_EQ(parse_seed_item("3"), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(parse_seed_item("2-4"), (std::vector<std::uint32_t>{2, 3, 4}));
  EXPECT_FALSE(parse_seed_item("-4"));
  EXPECT_FALSE(parse_seed_item("4-"));
  EXPECT_FALSE(parse_seed_item("a"));
  EXPECT_FALSE(parse_seed_item("1-999999"));  // a typo, not a plan of a million matches
  EXPECT_FALSE(parse_seed_item(""));
}

TEST(SweepPlan, TheShippedEvaluationPlanLoads) {
  const Plan plan = load_plan(fs::path(FOURLEGS_SOURCE_DIR) / "deploy/sweeps/evaluation.yaml");
  ASSERT_EQ(plan.variants.size(), 1u);
  EXPECT_EQ(plan.variants[0].seeds.size(), 20u);
  EXPECT_EQ(plan.variants[0].config.half_duration_s, 600);
  EXPECT_EQ(plan.variants[0].config.halves, 2);
  EXPECT_EQ(plan.variants[0].config.teams[0].behaviour, league::Behaviour::Thesis);
  EXPECT_EQ(plan.variants[0].config.teams[1].behaviour, league::Behaviour::Baseline);
  EXPECT_EQ(plan.slurm.cpus_per_task, 2);
  EXPECT_EQ(plan.slurm.time_limit, "00:30:00");
  EXPECT_EQ(plan.jobs, 1);
}

}  // namespace
}  // namespace fourlegs::sweep
