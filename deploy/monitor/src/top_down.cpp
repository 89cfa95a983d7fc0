#include <fourlegs/monitor/top_down.hpp>

#include <fourlegs/league/field.hpp>
#include <fourlegs/league/game_phase.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fourlegs::monitor {

namespace {

namespace lg = league;

// Shapes are drawn with 4 fractional bits, so a pose lands on its pixel to 1/16 px.
constexpr int kShift = 4;
constexpr double kFixedScale = 1 << kShift;
// A pose off the network can be anything; clamp far outside the image before converting.
constexpr double kMaxPixel = 1e5;

constexpr double kCarpetWidthCm = lg::kCarpetRect.max_x_cm - lg::kCarpetRect.min_x_cm;
constexpr double kCarpetLengthCm = lg::kCarpetRect.max_y_cm - lg::kCarpetRect.min_y_cm;

const cv::Scalar kOutlineColour{0, 0, 0};
const cv::Scalar kTextColour{255, 255, 255};
// The team names in the overlay, lighter than the robots so they read on the dark band.
const cv::Scalar kBlueTextColour{255, 170, 80};
const cv::Scalar kRedTextColour{90, 90, 255};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kOverlayFontScale = 0.5;
constexpr double kNumberFontScale = 0.4;

int align_up(int value, int alignment) { return (value + alignment - 1) / alignment * alignment; }

cv::Point fixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(std::clamp(p.x, -kMaxPixel, kMaxPixel) * kFixedScale)),
          static_cast<int>(std::lround(std::clamp(p.y, -kMaxPixel, kMaxPixel) * kFixedScale))};
}

int fixed_length(double pixels) { return static_cast<int>(std::lround(pixels * kFixedScale)); }

cv::Scalar colour_of(lg::Colour colour) {
  switch (colour) {
    case lg::Colour::Pink: return kPinkColour;
    case lg::Colour::Blue: return kBlueGoalColour;
    case lg::Colour::Yellow: return kYellowGoalColour;
    case lg::Colour::White: return kLineColour;
    case lg::Colour::Green: return kCarpetColour;
    case lg::Colour::Orange: return kBallColour;
  }
  return kLineColour;
}

bool finite_pose(const Pose2D& pose) {
  return std::isfinite(pose.x_cm()) && std::isfinite(pose.y_cm()) && std::isfinite(pose.heading_deg());
}

void put_text(cv::Mat& image, const std::string& text, cv::Point origin, const cv::Scalar& colour, double scale) {
  cv::putText(image, text, origin, kFont, scale, colour, 1, cv::LINE_AA);
}

int text_width(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

}  // namespace

const char* game_phase_name(GamePhase phase) {
  const auto league_phase = league::game_phase_from_code(static_cast<int>(phase));
  return league_phase ? league::game_phase_name(*league_phase).data() : "?";
}

TopDownRenderer::TopDownRenderer(double pixels_per_cm) : pixels_per_cm_(pixels_per_cm) {
  if (!(pixels_per_cm > 0.0) || pixels_per_cm > 10.0) {
    throw std::invalid_argument("top-down scale must be in (0, 10] pixels per cm, got " +
                                std::to_string(pixels_per_cm));
  }
  // Multiples of 8 keep the JPEG blocks of the video whole.
  const int width = align_up(static_cast<int>(std::ceil(kCarpetWidthCm * pixels_per_cm)), 8);
  const int carpet_height = align_up(static_cast<int>(std::ceil(kCarpetLengthCm * pixels_per_cm)), 8);
  field_ = cv::Mat(kOverlayHeightPx + carpet_height, width, CV_8UC3, kCarpetColour);
  draw_field();
}

cv::Point2d TopDownRenderer::to_pixel_exact(double x_cm, double y_cm) const {
  const double centre_col = field_.cols / 2.0;
  const double centre_row = kOverlayHeightPx + (field_.rows - kOverlayHeightPx) / 2.0;
  // Pixel centres sit at integer coordinates, so the field centre maps half a pixel up-left.
  return {centre_col - 0.5 + (x_cm - lg::kFieldCentre.x_cm) * pixels_per_cm_,
          centre_row - 0.5 - (y_cm - lg::kFieldCentre.y_cm) * pixels_per_cm_};
}

cv::Point TopDownRenderer::to_pixel(double x_cm, double y_cm) const {
  const auto p = to_pixel_exact(x_cm, y_cm);
  return {static_cast<int>(std::lround(std::clamp(p.x, -kMaxPixel, kMaxPixel))),
          static_cast<int>(std::lround(std::clamp(p.y, -kMaxPixel, kMaxPixel)))};
}

void TopDownRenderer::draw_field() {
  const double s = pixels_per_cm_;
  cv::rectangle(field_, cv::Rect(0, 0, field_.cols, kOverlayHeightPx), kOverlayColour, cv::FILLED);

  for (const auto& [goal, colour] :
       {std::pair{lg::kOwnGoalInterior, kBlueGoalColour}, std::pair{lg::kTargetGoalInterior, kYellowGoalColour}}) {
    cv::rectangle(field_, fixed(to_pixel_exact(goal.min_x_cm, goal.min_y_cm)),
                  fixed(to_pixel_exact(goal.max_x_cm, goal.max_y_cm)), colour, cv::FILLED, cv::LINE_AA, kShift);
  }

  const int line_px = std::max(1, static_cast<int>(std::lround(lg::kLineWidthCm * s)));
  for (const auto& line : lg::kFieldLines) {
    cv::line(field_, fixed(to_pixel_exact(line.from.x_cm, line.from.y_cm)),
             fixed(to_pixel_exact(line.to.x_cm, line.to.y_cm)), kLineColour, line_px, cv::LINE_AA, kShift);
  }
  const auto& circle = lg::kCentreCircle;
  cv::circle(field_, fixed(to_pixel_exact(circle.centre.x_cm, circle.centre.y_cm)), fixed_length(circle.radius_cm * s),
             kLineColour, line_px, cv::LINE_AA, kShift);

  // Seen from above a beacon is a disc; the ring shows its lower band, the centre its top.
  const double beacon_px = std::max(5.0, lg::kBeaconRadiusCm * s + 1.0);
  for (const auto& beacon : lg::kBeaconsWorld) {
    const auto centre = fixed(to_pixel_exact(beacon.position.x_cm, beacon.position.y_cm));
    cv::circle(field_, centre, fixed_length(beacon_px), colour_of(beacon.bottom), cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(field_, centre, fixed_length(beacon_px * 0.55), colour_of(beacon.top), cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(field_, centre, fixed_length(beacon_px), kLineColour, 1, cv::LINE_AA, kShift);
  }
}

cv::Mat TopDownRenderer::render(const WorldState& world, const GameState* game) const {
  cv::Mat image;
  render_into(world, game, image);
  return image;
}

void TopDownRenderer::render_into(const WorldState& world, const GameState* game, cv::Mat& out) const {
  field_.copyTo(out);
  draw_robots(world, out);
  draw_ball(world, out);
  draw_overlay(world, game, out);
}

void TopDownRenderer::draw_robots(const WorldState& world, cv::Mat& image) const {
  const double s = pixels_per_cm_;
  const RobotTruth* holder = nullptr;
  for (const auto& robot : world.robots()) {
    if (!robot.active() || !finite_pose(robot.pose())) continue;
    const auto& pose = robot.pose();
    if (robot.team() == world.holder_team() && robot.player() == world.holder_player()) holder = &robot;

    const double heading_rad = pose.heading_deg() * std::numbers::pi / 180.0;
    const cv::Point2d forward{std::cos(heading_rad), std::sin(heading_rad)};
    const cv::Point2d left{-forward.y, forward.x};
    const cv::Point2d centre{pose.x_cm(), pose.y_cm()};
    const auto corner = [&](double along, double across) {
      const cv::Point2d p = centre + forward * along + left * across;
      return fixed(to_pixel_exact(p.x, p.y));
    };
    const double half_length = kRobotLengthCm / 2.0;
    const double half_width = kRobotWidthCm / 2.0;
    const cv::Point body[] = {corner(half_length, half_width), corner(half_length, -half_width),
                              corner(-half_length, -half_width), corner(-half_length, half_width)};
    const cv::Scalar& colour = robot.team() == TEAM_BLUE ? kBlueTeamColour : kRedTeamColour;
    cv::fillConvexPoly(image, body, 4, colour, cv::LINE_AA, kShift);
    cv::polylines(image, std::vector<std::vector<cv::Point>>{{std::begin(body), std::end(body)}}, true, kOutlineColour,
                  1, cv::LINE_AA, kShift);

    const auto nose = centre + forward * kHeadingMarkerCm;
    cv::line(image, fixed(to_pixel_exact(centre.x, centre.y)), fixed(to_pixel_exact(nose.x, nose.y)), kHeadingColour, 2,
             cv::LINE_AA, kShift);

    // The number sits on the rear half of the body, clear of the heading marker.
    const std::string number = std::to_string(robot.player());
    int baseline = 0;
    const auto text_size = cv::getTextSize(number, kFont, kNumberFontScale, 1, &baseline);
    const auto rear = centre - forward * (half_length * 0.5);
    const auto rear_px = to_pixel(rear.x, rear.y);
    put_text(image, number, {rear_px.x - text_size.width / 2, rear_px.y + text_size.height / 2}, kTextColour,
             kNumberFontScale);
  }
  if (holder) {
    cv::circle(image, fixed(to_pixel_exact(holder->pose().x_cm(), holder->pose().y_cm())),
               fixed_length(kHolderRingRadiusCm * s), kHolderRingColour, 2, cv::LINE_AA, kShift);
  }
}

void TopDownRenderer::draw_ball(const WorldState& world, cv::Mat& image) const {
  const auto& ball = world.ball();
  if (!std::isfinite(ball.x_cm()) || !std::isfinite(ball.y_cm())) return;
  const auto centre = fixed(to_pixel_exact(ball.x_cm(), ball.y_cm()));
  const int radius = fixed_length(std::max(3.0, lg::kBallRadiusCm * pixels_per_cm_));
  cv::circle(image, centre, radius, kBallColour, cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(image, centre, radius, kOutlineColour, 1, cv::LINE_AA, kShift);
}

void TopDownRenderer::draw_overlay(const WorldState& world, const GameState* game, cv::Mat& image) const {
  constexpr int kMargin = 8;
  constexpr int kFirstRowY = 16;
  constexpr int kSecondRowY = 33;
  const double scale = kOverlayFontScale;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t %.1f s", static_cast<double>(world.sim_time_ms()) / 1000.0);
  const std::string sim_time = buffer;
  put_text(image, sim_time, {image.cols - kMargin - text_width(sim_time, scale), kSecondRowY}, kTextColour, scale);
  if (!game) {
    put_text(image, "no game state yet", {kMargin, kFirstRowY}, kTextColour, scale);
    return;
  }

  const std::string blue = "BLUE " + std::to_string(game->teams()[0].score());
  const std::string dash = " - ";
  const std::string red = std::to_string(game->teams()[1].score()) + " RED";
  int x = kMargin;
  put_text(image, blue, {x, kFirstRowY}, kBlueTextColour, scale);
  x += text_width(blue, scale);
  put_text(image, dash, {x, kFirstRowY}, kTextColour, scale);
  x += text_width(dash, scale);
  put_text(image, red, {x, kFirstRowY}, kRedTextColour, scale);

  const std::string phase = game_phase_name(game->state());
  put_text(image, phase, {image.cols - kMargin - text_width(phase, scale), kFirstRowY}, kTextColour, scale);

  const unsigned secs = game->secs_remaining();
  std::snprintf(buffer, sizeof buffer, "%s half, %u:%02u left", game->first_half() ? "first" : "second", secs / 60,
                secs % 60);
  put_text(image, buffer, {kMargin, kSecondRowY}, kTextColour, scale);
}

cv::Mat render_top_down(const WorldState& world, const GameState* game, double pixels_per_cm) {
  return TopDownRenderer(pixels_per_cm).render(world, game);
}

}  // namespace fourlegs::monitor
