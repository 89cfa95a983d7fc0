#include "fourlegs/formation/ball_finding.hpp"

#include <algorithm>
#include <array>

#include "fourlegs/role/role.hpp"

namespace fourlegs::formation {

bool has_lost_ball(int lost_ball_frames) { return lost_ball_frames > kLostBallFrames; }

bool should_start_distributed_ball_finding(bool self_has_lost_ball, std::span<const TeammateReport> teammates) {
  if (!self_has_lost_ball) return false;
  int valid_teammates = 0;
  for (const TeammateReport& mate : teammates) {
    if (!mate.valid || mate.penalised) continue;
    ++valid_teammates;
    if (!mate.has_lost_ball) return false;
  }
  return valid_teammates > 0;
}

std::vector<BallFindingAssignment> assign_ball_finding_positions(std::span<const BallFindingPlayer> field_players) {
  std::vector<BallFindingPlayer> left(field_players.begin(), field_players.end());
  std::vector<BallFindingAssignment> result;
  auto take = [&](auto before, int number, league::Point target) {
    if (left.empty()) return;
    const auto it = std::min_element(left.begin(), left.end(), before);
    result.push_back({it->player, number, target});
    left.erase(it);
  };
  take(
      [](const BallFindingPlayer& a, const BallFindingPlayer& b) {
        return a.position.y_cm != b.position.y_cm ? a.position.y_cm < b.position.y_cm : a.player < b.player;
      },
      1, kBallFindingPosition1);
  take(
      [](const BallFindingPlayer& a, const BallFindingPlayer& b) {
        return a.position.x_cm != b.position.x_cm ? a.position.x_cm < b.position.x_cm : a.player < b.player;
      },
      2, kBallFindingPosition2);
  take([](const BallFindingPlayer& a, const BallFindingPlayer& b) { return a.player < b.player; }, 3,
       kBallFindingPosition3);
  return result;
}

namespace {

bool field_teammate(const TeammateReport& mate, int self_player) {
  return mate.valid && !mate.penalised && mate.player != role::kGoaliePlayer && mate.player != self_player &&
         mate.player >= kMinPlayer && mate.player <= kMaxPlayer;
}

constexpr std::array<league::Point, 3> kBallFindingPositions{kBallFindingPosition1, kBallFindingPosition2,
                                                             kBallFindingPosition3};

}  // namespace

int ball_finders(int self_player, std::span<const TeammateReport> teammates) {
  return 1 + static_cast<int>(std::count_if(teammates.begin(), teammates.end(), [&](const TeammateReport& mate) {
           return field_teammate(mate, self_player);
         }));
}

std::optional<league::Point> ball_finding_position(int self_player, league::Point self_position,
                                                   std::span<const TeammateReport> teammates, int rotation) {
  if (self_player == role::kGoaliePlayer) return std::nullopt;
  std::vector<BallFindingPlayer> players{{self_player, self_position}};
  for (const TeammateReport& mate : teammates) {
    if (field_teammate(mate, self_player)) players.push_back({mate.player, {mate.pose.x_cm, mate.pose.y_cm}});
  }
  for (const BallFindingAssignment& assignment : assign_ball_finding_positions(players)) {
    if (assignment.player != self_player) continue;
    if (players.size() >= kBallFindingPositions.size() || rotation <= 0) return assignment.target;
    const auto index =
        static_cast<std::size_t>(assignment.position_number - 1 + rotation) % kBallFindingPositions.size();
    return kBallFindingPositions[index];
  }
  return std::nullopt;
}

}  // namespace fourlegs::formation
