#include <fourlegs/game_controller/net_plan.hpp>
#include <fourlegs/game_controller/script.hpp>

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace fourlegs::game_controller {
namespace {

script::Command command(const std::string& line) {
  auto parsed = script::parse_command(line);
  if (auto* error = std::get_if<script::ParseError>(&parsed)) ADD_FAILURE() << line << ": " << error->message;
  return std::get<script::Command>(parsed);
}

std::optional<std::string> apply_line(NetPlan& plan, const std::string& line) {
  return std::visit(
      [&](const auto& c) -> std::optional<std::string> {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, script::NetLoss> || std::is_same_v<T, script::NetDuplicate> ||
                      std::is_same_v<T, script::NetDelay> || std::is_same_v<T, script::NetPartition> ||
                      std::is_same_v<T, script::NetHeal>) {
          return plan.apply(c);
        } else {
          return std::string("not a net command");
        }
      },
      command(line));
}

TEST(NetPlan, LossOnEveryLinkIsOneWildcardRule) {
  NetPlan plan(100, 7);
  EXPECT_FALSE(apply_line(plan, "net loss 0.3"));
  EXPECT_EQ(plan.revision(), 101u);
  ASSERT_EQ(plan.links().size(), 1u);
  const LinkFault& link = plan.links()[0];
  EXPECT_EQ(link.from_team(), ANY_TEAM);
  EXPECT_EQ(link.to_team(), ANY_TEAM);
  EXPECT_FLOAT_EQ(link.loss(), 0.3f);
  EXPECT_FALSE(link.partitioned());
  const NetFaults message = plan.message();
  EXPECT_EQ(message.revision(), 101u);
  EXPECT_EQ(message.seed(), 7u);
}

TEST(NetPlan, TeamMessageLossNamesTheTeamOnBothSides) {
  NetPlan plan(1, 1);
  EXPECT_FALSE(apply_line(plan, "net loss 0.5 team blue"));
  ASSERT_EQ(plan.links().size(), 1u);
  EXPECT_EQ(plan.links()[0].from_team(), 0);
  EXPECT_EQ(plan.links()[0].from_player(), ANY_PLAYER);
  EXPECT_EQ(plan.links()[0].to_team(), 0);
}

TEST(NetPlan, ANewFaultOfTheSameKindOnTheSameLinkReplacesTheOld) {
  NetPlan plan(1, 1);
  EXPECT_FALSE(apply_line(plan, "net loss 0.3 from blue 2"));
  EXPECT_FALSE(apply_line(plan, "net loss 0.6 from blue 2"));
  EXPECT_FALSE(apply_line(plan, "net delay 50ms jitter 10ms from blue 2"));
  ASSERT_EQ(plan.links().size(), 2u);
  EXPECT_FLOAT_EQ(plan.links()[0].loss(), 0.6f);
  EXPECT_EQ(plan.links()[1].delay_ms(), 50u);
  EXPECT_EQ(plan.links()[1].jitter_ms(), 10u);
}

TEST(NetPlan, PartitionCutsBothDirectionsInOneRevision) {
  NetPlan plan(10, 1);
  EXPECT_FALSE(apply_line(plan, "net partition blue 2 from blue"));
  EXPECT_EQ(plan.revision(), 11u);
  ASSERT_EQ(plan.links().size(), 2u);
  for (const auto& link : plan.links()) EXPECT_TRUE(link.partitioned());
  EXPECT_EQ(plan.links()[0].from_player(), 2);
  EXPECT_EQ(plan.links()[0].to_player(), ANY_PLAYER);
  EXPECT_EQ(plan.links()[1].from_player(), ANY_PLAYER);
  EXPECT_EQ(plan.links()[1].to_player(), 2);
}

// Thesis 7.5's wireless down needs the controller's data gone too: `controller` names it.
TEST(NetPlan, TheControllerIsALinkEndpoint) {
  NetPlan plan(1, 1);
  EXPECT_FALSE(apply_line(plan, "net loss 1 from controller to blue 2"));
  ASSERT_EQ(plan.links().size(), 1u);
  EXPECT_EQ(plan.links()[0].from_team(), CONTROLLER_TEAM);
  EXPECT_EQ(plan.links()[0].from_player(), ANY_PLAYER);
  EXPECT_EQ(plan.links()[0].to_team(), 0);
  EXPECT_EQ(plan.links()[0].to_player(), 2);
  EXPECT_FALSE(apply_line(plan, "net partition blue 3 from blue, controller"));
  EXPECT_EQ(plan.links().size(), 5u) << "blue 3 <-> blue and blue 3 <-> controller, both ways";
}

TEST(NetPlan, HealClearsEverythingAndStillAdvancesTheRevision) {
  NetPlan plan(10, 1);
  EXPECT_FALSE(apply_line(plan, "net partition blue from red"));
  EXPECT_FALSE(apply_line(plan, "net heal"));
  EXPECT_TRUE(plan.links().empty());
  EXPECT_EQ(plan.revision(), 12u);
}

TEST(NetPlan, MoreLinksThanTheMessageCarriesIsRefusedAndChangesNothing) {
  NetPlan plan(1, 1);
  // 8 x 8 players both ways = 128 directed links.
  const std::string all = "blue 1 2 3 4, red 1 2 3 4";
  const auto error = apply_line(plan, "net partition " + all + " from " + all);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("64"), std::string::npos) << *error;
  EXPECT_TRUE(plan.links().empty());
  EXPECT_EQ(plan.revision(), 1u);
}

TEST(NetPlan, RevisionsFromTheClockGrowAcrossRestarts) {
  const auto first = first_revision_from_clock();
  EXPECT_GT(first, 1u);
  EXPECT_GE(first_revision_from_clock(), first);
}

}  // namespace
}  // namespace fourlegs::game_controller
