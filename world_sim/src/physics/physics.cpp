#include <fourlegs/ers7/body.hpp>
#include <fourlegs/league/angles.hpp>
#include <fourlegs/league/field.hpp>
#include <fourlegs/league/kickoff.hpp>
#include <fourlegs/league/penalties.hpp>
#include <fourlegs/world_sim/physics.hpp>

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace fourlegs::world_sim {

namespace {

constexpr double kMetresPerCm = 0.01;
constexpr double kCmPerMetre = 100.0;
constexpr double kGravityMS2 = 9.81;

// ODE solver settings: fixed steps and iterations, no wall clock (determinism).
constexpr int kQuickStepIterations = 20;
constexpr double kWorldErp = 0.2;
constexpr double kWorldCfm = 1e-5;
constexpr int kMaxContactsPerPair = 4;

// Walk drive (DESIGN.md "The simulator"): each robot's legs pull its body toward the walk
// engine's target velocity like a stiff viscous coupling, with a bounded force. A walking
// robot's legs give at most kDriveForceN; a standing robot's planted paws resist being pushed
// with at most kHoldForceN (carpet friction of 1.6 kg at mu ~ 0.25). With these a robot
// walking at 40.6 cm/s into a standing one pushes it at about 16 cm/s, and two robots walking
// into each other lock up.
constexpr double kDriveDampingNsPerM = 16.0;  // 1.6 kg: 0.1 s time constant
constexpr double kHoldDampingNsPerM = 40.0;
constexpr double kDriveForceN = 6.0;
constexpr double kHoldForceN = 4.0;
constexpr double kTurnDampingNmsPerRad = 0.2;  // about 0.08 s with the box's inertia
constexpr double kHoldTurnDampingNmsPerRad = 0.5;
constexpr double kDriveTorqueNm = 0.6;
constexpr double kHoldTorqueNm = 0.3;

// Rear leg effort: the shortfall of the forward speed against the commanded one, low-passed
// so it rises within a few frames of being blocked (it also rises briefly while accelerating).
constexpr double kEffortMinCommandCmS = 5.0;
constexpr double kEffortTimeConstantS = 0.15;
// Turn effort: the legs that walk also turn the body, so a turn the body does not make
// (another robot holds it, or turns it the other way) loads them as a blocked walk loads the
// rear legs: the turn rate's error over the commanded rate, or over this (ers7/body.hpp) for a
// slow or no turn, low-passed as the rear legs' effort. (Held against the rate an unloaded body would
// have, which lags each changed command, it flagged fewer frames and in full matches left
// robots lost for longer: evaluation_bench 5 600, the longest run over 1 m 91 s against 39 s.)
constexpr double kEffortMinTurnDegS = ers7::kTurnEffortReferenceDegS;

// Paw contact: a contact ahead of the chest, or within this distance behind it, presses a front paw;
// within kPawCentreHalfWidthCm of the centre line it presses both.
constexpr double kPawFrontZoneCm = 4.0;
constexpr double kPawCentreHalfWidthCm = 1.0;

// Odometry noise: the walk engine's dead reckoning, off by a normal error proportional to
// each component (standard deviation 10 % of the motion).
constexpr double kOdometryNoiseFraction = 0.10;

// A ball below this height above its resting height touches the carpet and rolls on it.
constexpr double kBallOnCarpetToleranceCm = 0.5;
// A ball in a goal is slowed hard (the goal's floor and net), so a ball that goes in stays in.
constexpr double kBallInGoalDragPerS = 6.0;
constexpr double kGoalWallThicknessCm = 4.0;
// The ball guard: no kick or push gives the ball more than about 3 m/s (the NUBot kick is 2.5),
// so a faster ball is a contact the solver resolved badly (a ball squeezed between a robot and a
// goal wall) and is slowed to this; a ball that still ends up this far beyond the carpet (where
// no referee would let it roll) is put back at rest at the nearest point inside the field lines. Both are counted: they
// mark physics going wrong, not play.
constexpr double kBallMaxSpeedCmS = 600.0;
constexpr double kBallEscapeMarginCm = league::kStatedAreaMarginCm;  // a ball left lying can be stated
// A robot never walks faster than about 50 cm/s; ODE separating two overlapping boxes (a robot
// placed onto another) can shoot one off at metres a second: such a speed is cut to this, and a
// robot that still ends up beyond where sim/world may state it is put back on the carpet's edge.
constexpr double kRobotMaxSpeedCmS = 150.0;
constexpr double kRobotEscapeMarginCm = league::kStatedAreaMarginCm;

constexpr double kRobotCentreHeightCm = (kRobotBottomCm + kRobotTopCm) / 2.0;

enum class GeomKind : uint8_t { Ground, Static, Ball, Robot };

struct GeomTag {
  GeomKind kind = GeomKind::Static;
  int slot = -1;
};

// dInitODE2 / dCloseODE exactly once per process.
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};

void ensure_ode_for_this_thread() {
  static OdeLibrary library;
  dAllocateODEDataForThread(dAllocateMaskAll);
}

void check_slot(int slot) {
  if (slot < 0 || slot >= kRobotSlots) {
    throw std::out_of_range("robot slot " + std::to_string(slot) + " is not a slot of 0.." +
                            std::to_string(kRobotSlots - 1) + " (slot = team * 4 + player - 1)");
  }
}

double yaw_of(dBodyID body) {
  const dReal* rotation = dBodyGetRotation(body);
  return std::atan2(rotation[4], rotation[0]);
}

Eigen::Vector2d forward_of(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
Eigen::Vector2d left_of(double yaw_rad) { return {-std::sin(yaw_rad), std::cos(yaw_rad)}; }

// Scales a 2-D force down to a magnitude limit.
Eigen::Vector2d limited(const Eigen::Vector2d& force, double limit) {
  const double magnitude = force.norm();
  return magnitude > limit ? Eigen::Vector2d(force * (limit / magnitude)) : force;
}

void check_finite(bool finite, const char* what) {
  if (!finite) throw std::invalid_argument(std::string(what) + " must be finite numbers");
}

uint32_t substep_seed(uint32_t seed, uint64_t substep) {
  uint64_t mixed = (static_cast<uint64_t>(seed) << 32) ^ substep;
  mixed ^= mixed >> 33;
  mixed *= 0xff51afd7ed558ccdULL;
  mixed ^= mixed >> 33;
  return static_cast<uint32_t>(mixed);
}

}  // namespace

league::Pose kickoff_pose(league::Team team, int player, bool kicking_off) {
  return league::team_to_world(league::kickoff_position(player, kicking_off), team);
}

struct Physics::Impl {
  struct Robot {
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    GeomTag tag;
    WalkModel walk;
    HeadModel head;
    bool on_field = true;
    league::Pose return_pose;
    double rear_leg_effort = 0;
    double turn_effort = 0;
    Odometry odometry_true;  // this frame, noise-free
    Odometry odometry_reported;
    bool paw_left = false;
    bool paw_right = false;
    double chest_ir_cm = kChestIrRangeCm;
  };

  uint32_t seed;
  std::mt19937 noise_rng;
  std::normal_distribution<double> unit_normal{0.0, 1.0};

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  dGeomID chest_ray = nullptr;
  std::vector<dGeomID> static_geoms;
  GeomTag ground_tag{GeomKind::Ground, -1};
  GeomTag static_tag{GeomKind::Static, -1};
  GeomTag ball_tag{GeomKind::Ball, -1};

  dBodyID ball_body = nullptr;
  dGeomID ball_geom = nullptr;
  std::array<Robot, kRobotSlots> robots;

  std::optional<int> holder;
  Eigen::Vector3d chin_offset_cm = Eigen::Vector3d::Zero();
  uint64_t holding_substeps = 0;
  uint64_t ball_speed_clamps = 0;  // guard_ball()
  uint64_t ball_escapes = 0;
  uint64_t robot_speed_clamps = 0;
  uint64_t robot_escapes = 0;
  std::optional<int> last_touch;
  std::array<std::array<bool, kRobotSlots>, kRobotSlots> touching{};
  std::vector<RobotContact> contacts;
  std::function<void(Physics&)> before_step_hook;

  uint64_t frame = 0;
  uint64_t substep = 0;

  // Chest IR query state.
  int ray_slot = -1;
  double ray_hit_cm = kChestIrRangeCm;

  Impl(uint32_t seed_value, const HeadServoGap& head_servo) : seed(seed_value), noise_rng(seed_value) {
    for (Robot& robot : robots) robot.head = HeadModel(head_servo);
    ensure_ode_for_this_thread();
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -kGravityMS2);
    dWorldSetERP(world, kWorldErp);
    dWorldSetCFM(world, kWorldCfm);
    dWorldSetQuickStepNumIterations(world, kQuickStepIterations);
    dWorldSetContactSurfaceLayer(world, 0.0005);
    dWorldSetContactMaxCorrectingVel(world, 1.0);
    // A simple space collides in the order geoms were added and moved: deterministic.
    space = dSimpleSpaceCreate(nullptr);
    contact_group = dJointGroupCreate(0);
    build_field();
    build_ball();
    build_robots();
    chest_ray = dCreateRay(nullptr, kChestIrRangeCm * kMetresPerCm);
    place_ball({league::kFieldCentre.x_cm, league::kFieldCentre.y_cm});
    reset_kickoff(league::Team::Blue);
  }

  ~Impl() {
    dGeomDestroy(chest_ray);
    dJointGroupDestroy(contact_group);
    dSpaceDestroy(space);  // destroys the geoms it holds
    dWorldDestroy(world);  // and the bodies
  }

  void add_static_box(double centre_x_cm, double centre_y_cm, double size_x_cm, double size_y_cm, double height_cm) {
    dGeomID box = dCreateBox(space, size_x_cm * kMetresPerCm, size_y_cm * kMetresPerCm, height_cm * kMetresPerCm);
    dGeomSetPosition(box, centre_x_cm * kMetresPerCm, centre_y_cm * kMetresPerCm, height_cm / 2.0 * kMetresPerCm);
    dGeomSetData(box, &static_tag);
    static_geoms.push_back(box);
  }

  // Back and side walls behind each goal line, outside the goal's interior (league field.hpp);
  // the top is open. No walls around the field (reference-facts, 2005).
  void add_goal(double goal_line_y_cm, double into_goal_sign) {
    const double t = kGoalWallThicknessCm;
    const double back_y = goal_line_y_cm + into_goal_sign * (league::kGoalDepthCm + t / 2.0);
    const double mid_y = goal_line_y_cm + into_goal_sign * (league::kGoalDepthCm / 2.0);
    add_static_box(league::OWN_GOAL_X, back_y, league::kGoalWidthCm + 2.0 * t, t, league::kGoalHeightCm);
    add_static_box(league::kLeftPostXCm - t / 2.0, mid_y, t, league::kGoalDepthCm, league::kGoalHeightCm);
    add_static_box(league::kRightPostXCm + t / 2.0, mid_y, t, league::kGoalDepthCm, league::kGoalHeightCm);
  }

  void build_field() {
    dGeomID ground = dCreatePlane(space, 0, 0, 1, 0);
    dGeomSetData(ground, &ground_tag);
    add_goal(0.0, -1.0);
    add_goal(league::kFieldLengthCm, 1.0);
    for (const league::Beacon& beacon : league::kBeaconsWorld) {
      dGeomID cylinder =
          dCreateCylinder(space, league::kBeaconRadiusCm * kMetresPerCm, league::kBeaconHeightCm * kMetresPerCm);
      dGeomSetPosition(cylinder, beacon.position.x_cm * kMetresPerCm, beacon.position.y_cm * kMetresPerCm,
                       league::kBeaconHeightCm / 2.0 * kMetresPerCm);
      dGeomSetData(cylinder, &static_tag);
      static_geoms.push_back(cylinder);
    }
  }

  void build_ball() {
    const double radius_m = league::kBallRadiusCm * kMetresPerCm;
    ball_body = dBodyCreate(world);
    dMass mass;
    // A hollow ball: I = 2/3 m r^2.
    const double inertia = 2.0 / 3.0 * kBallMassKg * radius_m * radius_m;
    dMassSetParameters(&mass, kBallMassKg, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
    dBodySetMass(ball_body, &mass);
    ball_geom = dCreateSphere(space, radius_m);
    dGeomSetBody(ball_geom, ball_body);
    dGeomSetData(ball_geom, &ball_tag);
  }

  void build_robots() {
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      Robot& robot = robots[static_cast<size_t>(slot)];
      robot.tag = {GeomKind::Robot, slot};
      robot.body = dBodyCreate(world);
      dMass mass;
      dMassSetBoxTotal(&mass, kRobotMassKg, kRobotLengthCm * kMetresPerCm, kRobotWidthCm * kMetresPerCm,
                       (kRobotTopCm - kRobotBottomCm) * kMetresPerCm);
      dBodySetMass(robot.body, &mass);
      // Legs carry the body: no gravity, no carpet contact; the walk drive stands for both.
      dBodySetGravityMode(robot.body, 0);
      // The box's long side along the body's x axis, which is the robot's forward.
      robot.geom = dCreateBox(space, kRobotLengthCm * kMetresPerCm, kRobotWidthCm * kMetresPerCm,
                              (kRobotTopCm - kRobotBottomCm) * kMetresPerCm);
      dGeomSetBody(robot.geom, robot.body);
      dGeomSetData(robot.geom, &robot.tag);
    }
  }

  Robot& robot_at(int slot) {
    check_slot(slot);
    return robots[static_cast<size_t>(slot)];
  }
  const Robot& robot_at(int slot) const {
    check_slot(slot);
    return robots[static_cast<size_t>(slot)];
  }

  league::Pose pose_of(const Robot& robot) const {
    const dReal* position = dBodyGetPosition(robot.body);
    return {position[0] * kCmPerMetre, position[1] * kCmPerMetre,
            league::normaliseAngle_0_360(league::rad_to_deg(yaw_of(robot.body)))};
  }

  void set_body_pose(Robot& robot, const league::Pose& pose) {
    dBodySetPosition(robot.body, pose.x_cm * kMetresPerCm, pose.y_cm * kMetresPerCm,
                     kRobotCentreHeightCm * kMetresPerCm);
    dMatrix3 rotation;
    dRFromAxisAndAngle(rotation, 0, 0, 1, league::deg_to_rad(pose.heading_deg));
    dBodySetRotation(robot.body, rotation);
    dBodySetLinearVel(robot.body, 0, 0, 0);
    dBodySetAngularVel(robot.body, 0, 0, 0);
    dBodySetForce(robot.body, 0, 0, 0);
    dBodySetTorque(robot.body, 0, 0, 0);
  }

  // Planar motion: height fixed, roll and pitch removed after every step. Collisions stay
  // physical in the plane; their vertical parts are dropped.
  void keep_upright(Robot& robot) {
    const dReal* position = dBodyGetPosition(robot.body);
    const dReal* velocity = dBodyGetLinearVel(robot.body);
    const dReal* angular = dBodyGetAngularVel(robot.body);
    const double yaw = yaw_of(robot.body);
    dBodySetPosition(robot.body, position[0], position[1], kRobotCentreHeightCm * kMetresPerCm);
    dBodySetLinearVel(robot.body, velocity[0], velocity[1], 0);
    dBodySetAngularVel(robot.body, 0, 0, angular[2]);
    dMatrix3 rotation;
    dRFromAxisAndAngle(rotation, 0, 0, 1, yaw);
    dBodySetRotation(robot.body, rotation);
  }

  void drive(Robot& robot, double dt_s) {
    const double yaw = yaw_of(robot.body);
    const Eigen::Vector2d forward = forward_of(yaw);
    const Eigen::Vector2d left = left_of(yaw);
    const dReal* v = dBodyGetLinearVel(robot.body);
    const Eigen::Vector2d velocity_m_s(v[0], v[1]);
    const double turn_rad_s = dBodyGetAngularVel(robot.body)[2];

    const WalkVelocity& target = robot.walk.active().velocity;
    const bool walking = target.forward_cm_s != 0 || target.left_cm_s != 0 || target.turn_ccw_deg_s != 0;
    const double forward_m_s = velocity_m_s.dot(forward);
    const double left_m_s = velocity_m_s.dot(left);
    const double damping = walking ? kDriveDampingNsPerM : kHoldDampingNsPerM;
    const Eigen::Vector2d force_robot_frame =
        limited(damping * Eigen::Vector2d(target.forward_cm_s * kMetresPerCm - forward_m_s,
                                          target.left_cm_s * kMetresPerCm - left_m_s),
                walking ? kDriveForceN : kHoldForceN);
    const Eigen::Vector2d force = force_robot_frame.x() * forward + force_robot_frame.y() * left;
    dBodyAddForce(robot.body, force.x(), force.y(), 0);

    const double turn_damping = walking ? kTurnDampingNmsPerRad : kHoldTurnDampingNmsPerRad;
    const double torque_limit = walking ? kDriveTorqueNm : kHoldTorqueNm;
    const double torque = std::clamp(turn_damping * (league::deg_to_rad(target.turn_ccw_deg_s) - turn_rad_s),
                                     -torque_limit, torque_limit);
    dBodyAddTorque(robot.body, 0, 0, torque);

    double shortfall = 0;
    if (target.forward_cm_s > kEffortMinCommandCmS) {
      shortfall = std::clamp(1.0 - forward_m_s * kCmPerMetre / target.forward_cm_s, 0.0, 1.0);
    }
    robot.rear_leg_effort += (shortfall - robot.rear_leg_effort) * std::min(1.0, dt_s / kEffortTimeConstantS);
    const double turn_error_deg_s = std::abs(league::rad_to_deg(turn_rad_s) - target.turn_ccw_deg_s);
    const double turn_shortfall =
        std::clamp(turn_error_deg_s / std::max(std::abs(target.turn_ccw_deg_s), kEffortMinTurnDegS), 0.0, 1.0);
    robot.turn_effort += (turn_shortfall - robot.turn_effort) * std::min(1.0, dt_s / kEffortTimeConstantS);

    robot.odometry_true.forward_cm += target.forward_cm_s * dt_s;
    robot.odometry_true.left_cm += target.left_cm_s * dt_s;
    robot.odometry_true.turn_ccw_deg += target.turn_ccw_deg_s * dt_s;
  }

  // The held ball sits at the chin offset and moves with the holder.
  void snap_held_ball() {
    if (!holder) return;
    const Robot& robot = robots[static_cast<size_t>(*holder)];
    const dReal* position = dBodyGetPosition(robot.body);
    const dReal* v = dBodyGetLinearVel(robot.body);
    const double turn_rad_s = dBodyGetAngularVel(robot.body)[2];
    const double yaw = yaw_of(robot.body);
    const Eigen::Vector2d forward = forward_of(yaw);
    const Eigen::Vector2d right = -left_of(yaw);
    const Eigen::Vector2d offset_m = (chin_offset_cm.x() * right + chin_offset_cm.y() * forward) * kMetresPerCm;
    dBodySetPosition(ball_body, position[0] + offset_m.x(), position[1] + offset_m.y(),
                     chin_offset_cm.z() * kMetresPerCm);
    // v + omega x r for the point at the chin.
    dBodySetLinearVel(ball_body, v[0] - turn_rad_s * offset_m.y(), v[1] + turn_rad_s * offset_m.x(), 0);
    dBodySetAngularVel(ball_body, 0, 0, turn_rad_s);
  }

  // Carpet rolling resistance: a constant deceleration plus a drag proportional to speed,
  // applied to the rolling ball's velocity and spin together so it keeps rolling.
  void roll_ball(double dt_s) {
    if (holder) return;
    const dReal* position = dBodyGetPosition(ball_body);
    if (position[2] * kCmPerMetre > league::kBallRadiusCm + kBallOnCarpetToleranceCm) return;
    const dReal* v = dBodyGetLinearVel(ball_body);
    const dReal* w = dBodyGetAngularVel(ball_body);
    const double speed_m_s = std::hypot(v[0], v[1]);
    double drag_per_s = kBallRollingDragPerS;
    if (league::ball_in_goal({position[0] * kCmPerMetre, position[1] * kCmPerMetre})) drag_per_s = kBallInGoalDragPerS;
    const double speed_loss_m_s = (kBallRollingDecelerationCmS2 * kMetresPerCm + drag_per_s * speed_m_s) * dt_s;
    if (speed_m_s <= speed_loss_m_s) {
      dBodySetLinearVel(ball_body, 0, 0, v[2]);
      dBodySetAngularVel(ball_body, 0, 0, 0);
      return;
    }
    const double scale = (speed_m_s - speed_loss_m_s) / speed_m_s;
    dBodySetLinearVel(ball_body, v[0] * scale, v[1] * scale, v[2]);
    dBodySetAngularVel(ball_body, w[0] * scale, w[1] * scale, w[2] * scale);
  }

  void press_paws(Robot& robot, const dReal* contact_position) {
    const dReal* position = dBodyGetPosition(robot.body);
    const double yaw = yaw_of(robot.body);
    const Eigen::Vector2d offset_cm =
        Eigen::Vector2d(contact_position[0] - position[0], contact_position[1] - position[1]) * kCmPerMetre;
    const double ahead_cm = offset_cm.dot(forward_of(yaw));
    const double right_cm = -offset_cm.dot(left_of(yaw));
    if (ahead_cm < kRobotChestFrontCm - kPawFrontZoneCm) return;
    if (right_cm <= kPawCentreHalfWidthCm) robot.paw_left = true;
    if (right_cm >= -kPawCentreHalfWidthCm) robot.paw_right = true;
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) { static_cast<Impl*>(data)->collide(a, b); }

  void collide(dGeomID a, dGeomID b) {
    const auto* tag_a = static_cast<const GeomTag*>(dGeomGetData(a));
    const auto* tag_b = static_cast<const GeomTag*>(dGeomGetData(b));
    if (tag_b->kind < tag_a->kind) {
      std::swap(a, b);
      std::swap(tag_a, tag_b);
    }
    // Now tag_a->kind <= tag_b->kind: Ground < Static < Ball < Robot.
    if (tag_b->kind <= GeomKind::Static) return;  // static with static
    // The legs stand on the carpet: the walk drive stands for them, the box floats above it.
    if (tag_a->kind == GeomKind::Ground && tag_b->kind == GeomKind::Robot) return;
    const bool ball_pair = tag_a->kind == GeomKind::Ball || tag_b->kind == GeomKind::Ball;
    if (ball_pair && holder) {
      if (tag_a->kind != GeomKind::Ball) return;  // a kinematic ball and the carpet or a wall
      if (tag_b->kind == GeomKind::Robot && tag_b->slot == *holder) return;  // the holder's chin holds it
    }

    std::array<dContact, kMaxContactsPerPair> contact{};
    const int count = dCollide(a, b, kMaxContactsPerPair, &contact[0].geom, sizeof(dContact));
    if (count == 0) return;

    dSurfaceParameters surface{};
    surface.mode = dContactApprox1 | dContactSoftCFM | dContactBounce;
    surface.soft_cfm = 1e-4;
    if (tag_a->kind == GeomKind::Ground && tag_b->kind == GeomKind::Ball) {
      surface.mu = 0.8;
      surface.bounce = 0.3;
      surface.bounce_vel = 0.2;
    } else if (tag_a->kind == GeomKind::Static && tag_b->kind == GeomKind::Ball) {
      surface.mu = 0.3;
      surface.bounce = 0.0;  // goal walls and beacons swallow the ball's speed: it stays in a goal
    } else if (tag_a->kind == GeomKind::Ball) {
      surface.mu = 0.3;
      surface.bounce = 0.4;
      surface.bounce_vel = 0.05;
    } else {
      surface.mu = 0.2;  // robot against robot, wall or beacon
      surface.bounce = 0.0;
    }

    if (tag_a->kind == GeomKind::Ball && tag_b->kind == GeomKind::Robot) last_touch = tag_b->slot;
    if (tag_a->kind == GeomKind::Robot && tag_b->kind == GeomKind::Robot) {
      const int first = std::min(tag_a->slot, tag_b->slot);
      const int second = std::max(tag_a->slot, tag_b->slot);
      touching[static_cast<size_t>(first)][static_cast<size_t>(second)] = true;
    }

    const dBodyID body_a = dGeomGetBody(a);
    const dBodyID body_b = dGeomGetBody(b);
    for (int i = 0; i < count; ++i) {
      dContact& c = contact[static_cast<size_t>(i)];
      if (tag_b->kind == GeomKind::Robot && tag_a->kind != GeomKind::Ball) {
        press_paws(robots[static_cast<size_t>(tag_b->slot)], c.geom.pos);
        if (tag_a->kind == GeomKind::Robot) press_paws(robots[static_cast<size_t>(tag_a->slot)], c.geom.pos);
      }
      c.surface = surface;
      dJointID joint = dJointCreateContact(world, contact_group, &c);
      dJointAttach(joint, body_a, body_b);
    }
  }

  static void ray_callback(void* data, dGeomID ray, dGeomID other) {
    auto* impl = static_cast<Impl*>(data);
    const auto* tag = static_cast<const GeomTag*>(dGeomGetData(other));
    if (tag->kind == GeomKind::Ground) return;
    if (tag->kind == GeomKind::Robot &&
        (tag->slot == impl->ray_slot || !impl->robots[static_cast<size_t>(tag->slot)].on_field)) {
      return;
    }
    dContactGeom hit;
    if (dCollide(ray, other, 1, &hit, sizeof(dContactGeom)) > 0) {
      impl->ray_hit_cm = std::min(impl->ray_hit_cm, hit.depth * kCmPerMetre);
    }
  }

  // The chest IR along the body's forward axis, measured from the chest (the front face).
  // The ray starts at the body centre, so an obstacle pressed against the chest is not
  // missed (ODE reports a ray starting inside a box at the box's far side).
  double chest_ir_cm(int slot) {
    const Robot& robot = robots[static_cast<size_t>(slot)];
    const dReal* position = dBodyGetPosition(robot.body);
    const Eigen::Vector2d forward = forward_of(yaw_of(robot.body));
    const double chest_cm = kRobotChestFrontCm;
    dGeomRaySetLength(chest_ray, (chest_cm + kChestIrRangeCm) * kMetresPerCm);
    dGeomRaySet(chest_ray, position[0], position[1], kChestIrHeightCm * kMetresPerCm, forward.x(), forward.y(), 0);
    ray_slot = slot;
    ray_hit_cm = chest_cm + kChestIrRangeCm;
    dSpaceCollide2(chest_ray, reinterpret_cast<dGeomID>(space), this, &Impl::ray_callback);
    return std::clamp(ray_hit_cm - chest_cm, 0.0, kChestIrRangeCm);
  }

  void substep_once(double dt_s) {
    for (Robot& robot : robots) {
      if (!robot.on_field) continue;
      robot.walk.advance(dt_s);
      robot.head.advance(dt_s);
      drive(robot, dt_s);
    }
    if (holder) {
      snap_held_ball();
      last_touch = holder;
      ++holding_substeps;
    }
    roll_ball(dt_s);
    dSpaceCollide(space, this, &Impl::near_callback);
    // QuickStep reorders constraints with ODE's global random generator: seeding it from our
    // seed and the step number keeps each world independent of any other in the process.
    dRandSetSeed(substep_seed(seed, substep));
    dWorldQuickStep(world, dt_s);
    dJointGroupEmpty(contact_group);
    for (Robot& robot : robots) {
      if (!robot.on_field) continue;
      keep_upright(robot);
      guard_robot(robot);
    }
    snap_held_ball();
    guard_ball();
    ++substep;
  }

  void guard_robot(Robot& robot) {
    const dReal* v = dBodyGetLinearVel(robot.body);
    const double speed_cm_s = std::hypot(v[0], v[1]) * kCmPerMetre;
    if (!std::isfinite(speed_cm_s)) {
      dBodySetLinearVel(robot.body, 0, 0, 0);
      dBodySetAngularVel(robot.body, 0, 0, 0);
      ++robot_speed_clamps;
    } else if (speed_cm_s > kRobotMaxSpeedCmS) {
      const double scale = kRobotMaxSpeedCmS / speed_cm_s;
      dBodySetLinearVel(robot.body, v[0] * scale, v[1] * scale, 0);
      ++robot_speed_clamps;
    }
    const dReal* p = dBodyGetPosition(robot.body);
    const league::Point at{p[0] * kCmPerMetre, p[1] * kCmPerMetre};
    const league::Rect& carpet = league::kCarpetRect;
    const bool escaped =
        !std::isfinite(at.x_cm) || !std::isfinite(at.y_cm) || at.x_cm < carpet.min_x_cm - kRobotEscapeMarginCm ||
        at.x_cm > carpet.max_x_cm + kRobotEscapeMarginCm || at.y_cm < carpet.min_y_cm - kRobotEscapeMarginCm ||
        at.y_cm > carpet.max_y_cm + kRobotEscapeMarginCm;
    if (!escaped) return;
    const double yaw = yaw_of(robot.body);
    const league::Point back{
        std::isfinite(at.x_cm) ? std::clamp(at.x_cm, carpet.min_x_cm, carpet.max_x_cm) : league::kFieldCentre.x_cm,
        std::isfinite(at.y_cm) ? std::clamp(at.y_cm, carpet.min_y_cm, carpet.max_y_cm) : league::kFieldCentre.y_cm};
    set_body_pose(robot, {back.x_cm, back.y_cm, std::isfinite(yaw) ? league::rad_to_deg(yaw) : 90.0});
    ++robot_escapes;
  }

  void guard_ball() {
    if (holder) return;
    const dReal* v = dBodyGetLinearVel(ball_body);
    const double speed_cm_s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) * kCmPerMetre;
    if (!std::isfinite(speed_cm_s)) {
      dBodySetLinearVel(ball_body, 0, 0, 0);
      dBodySetAngularVel(ball_body, 0, 0, 0);
      ++ball_speed_clamps;
    } else if (speed_cm_s > kBallMaxSpeedCmS) {
      const double scale = kBallMaxSpeedCmS / speed_cm_s;
      dBodySetLinearVel(ball_body, v[0] * scale, v[1] * scale, v[2] * scale);
      ++ball_speed_clamps;
    }
    const dReal* p = dBodyGetPosition(ball_body);
    const league::Point at{p[0] * kCmPerMetre, p[1] * kCmPerMetre};
    const league::Rect& carpet = league::kCarpetRect;
    const bool escaped = !std::isfinite(at.x_cm) || !std::isfinite(at.y_cm) || !std::isfinite(p[2]) ||
                         at.x_cm < carpet.min_x_cm - kBallEscapeMarginCm ||
                         at.x_cm > carpet.max_x_cm + kBallEscapeMarginCm ||
                         at.y_cm < carpet.min_y_cm - kBallEscapeMarginCm ||
                         at.y_cm > carpet.max_y_cm + kBallEscapeMarginCm || p[2] < 0.0;
    if (!escaped) return;
    // Inside the lines by a ball radius: clear of the goals' walls, and on the field where the
    // referee sees it.
    const double r = league::kBallRadiusCm;
    const league::Point back{
        std::isfinite(at.x_cm) ? std::clamp(at.x_cm, r, league::kFieldWidthCm - r) : league::kFieldCentre.x_cm,
        std::isfinite(at.y_cm) ? std::clamp(at.y_cm, r, league::kFieldLengthCm - r) : league::kFieldCentre.y_cm};
    place_ball(back);
    ++ball_escapes;
  }

  void step_frame(Physics& physics) {
    if (before_step_hook) before_step_hook(physics);
    for (Robot& robot : robots) {
      robot.paw_left = false;
      robot.paw_right = false;
      robot.odometry_true = {};
    }
    for (auto& row : touching) row.fill(false);

    for (int i = 0; i < kSubstepsPerFrame; ++i) substep_once(kSubstepSeconds);
    ++frame;

    contacts.clear();
    for (int first = 0; first < kRobotSlots; ++first) {
      for (int second = first + 1; second < kRobotSlots; ++second) {
        if (touching[static_cast<size_t>(first)][static_cast<size_t>(second)]) contacts.push_back({first, second});
      }
    }
    // Noise is drawn for every slot every frame, so the stream does not depend on who is on.
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      Robot& robot = robots[static_cast<size_t>(slot)];
      const Odometry& truth = robot.odometry_true;
      const auto noisy = [this](double value) {
        return value + kOdometryNoiseFraction * std::abs(value) * unit_normal(noise_rng);
      };
      robot.odometry_reported.forward_cm = noisy(truth.forward_cm);
      robot.odometry_reported.left_cm = noisy(truth.left_cm);
      robot.odometry_reported.turn_ccw_deg = noisy(truth.turn_ccw_deg);
      robot.chest_ir_cm = robot.on_field ? chest_ir_cm(slot) : kChestIrRangeCm;
    }
  }

  void release_ball() {
    if (!holder) return;
    holder.reset();
    holding_substeps = 0;
    dBodySetDynamic(ball_body);
    dBodyEnable(ball_body);
  }

  void place_ball(league::Point position) {
    release_ball();
    dBodySetPosition(ball_body, position.x_cm * kMetresPerCm, position.y_cm * kMetresPerCm,
                     league::kBallRadiusCm * kMetresPerCm);
    dBodySetLinearVel(ball_body, 0, 0, 0);
    dBodySetAngularVel(ball_body, 0, 0, 0);
    dBodyEnable(ball_body);
  }

  void place_on_field(Robot& robot, const league::Pose& pose) {
    set_body_pose(robot, pose);
    robot.walk.reset();
    robot.rear_leg_effort = 0;
    robot.turn_effort = 0;
    robot.odometry_true = {};
    robot.odometry_reported = {};
  }

  void reset_kickoff(league::Team kicking_off) {
    for (int slot = 0; slot < kRobotSlots; ++slot) {
      Robot& robot = robots[static_cast<size_t>(slot)];
      const auto team = static_cast<league::Team>(team_of_slot(slot));
      const league::Pose pose = kickoff_pose(team, player_of_slot(slot), team == kicking_off);
      robot.return_pose = pose;
      if (robot.on_field) place_on_field(robot, pose);
    }
    place_ball({league::kFieldCentre.x_cm, league::kFieldCentre.y_cm});
    last_touch.reset();
  }
};

Physics::Physics(uint32_t seed, const HeadServoGap& head_servo) : impl_(std::make_unique<Impl>(seed, head_servo)) {}
Physics::~Physics() = default;

void Physics::set_walk(int slot, const WalkRequest& request) { impl_->robot_at(slot).walk.command(request); }

void Physics::set_head(int slot, const HeadJoints& target) { impl_->robot_at(slot).head.command(target); }

void Physics::hold_ball(int slot, const Eigen::Vector3d& chin_offset_in_robot_frame_cm) {
  const Impl::Robot& robot = impl_->robot_at(slot);
  check_finite(chin_offset_in_robot_frame_cm.allFinite(), "the chin offset");
  if (!robot.on_field) throw std::invalid_argument("robot slot " + std::to_string(slot) + " is off the field");
  if (impl_->holder != slot) impl_->holding_substeps = 0;
  impl_->holder = slot;
  impl_->chin_offset_cm = chin_offset_in_robot_frame_cm;
  dBodySetKinematic(impl_->ball_body);
  impl_->snap_held_ball();
  impl_->last_touch = slot;
}

void Physics::release_ball() { impl_->release_ball(); }

void Physics::kicked_by(int slot) {
  static_cast<void>(impl_->robot_at(slot));  // throws for a slot that is not a robot
  impl_->last_touch = slot;
}

void Physics::set_ball_velocity(const Eigen::Vector3d& v_cm_s) {
  check_finite(v_cm_s.allFinite(), "the ball velocity");
  impl_->release_ball();
  const Eigen::Vector3d v_m_s = v_cm_s * kMetresPerCm;
  dBodySetLinearVel(impl_->ball_body, v_m_s.x(), v_m_s.y(), v_m_s.z());
  // On the carpet with no vertical part the ball rolls at once: w = z x v / r.
  const double height_cm = dBodyGetPosition(impl_->ball_body)[2] * kCmPerMetre;
  if (v_cm_s.z() == 0 && height_cm <= league::kBallRadiusCm + kBallOnCarpetToleranceCm) {
    const double radius_m = league::kBallRadiusCm * kMetresPerCm;
    dBodySetAngularVel(impl_->ball_body, -v_m_s.y() / radius_m, v_m_s.x() / radius_m, 0);
  }
  dBodyEnable(impl_->ball_body);
}

std::optional<int> Physics::ball_holder() const { return impl_->holder; }

uint32_t Physics::holding_ms() const {
  if (!impl_->holder) return 0;
  return static_cast<uint32_t>(std::lround(static_cast<double>(impl_->holding_substeps) * kSubstepSeconds * 1000.0));
}

void Physics::set_before_step_hook(std::function<void(Physics&)> hook) { impl_->before_step_hook = std::move(hook); }

void Physics::step_frame() { impl_->step_frame(*this); }

RobotState Physics::robot(int slot) const {
  const Impl::Robot& robot = impl_->robot_at(slot);
  RobotState state;
  state.on_field = robot.on_field;
  state.head = robot.head.actual();
  if (!robot.on_field) {
    state.pose = robot.return_pose;
    return state;
  }
  state.pose = impl_->pose_of(robot);
  const dReal* v = dBodyGetLinearVel(robot.body);
  state.velocity_cm_s = Eigen::Vector2d(v[0], v[1]) * kCmPerMetre;
  state.turn_deg_s = league::rad_to_deg(dBodyGetAngularVel(robot.body)[2]);
  state.paw_left = robot.paw_left;
  state.paw_right = robot.paw_right;
  state.chest_ir_cm = robot.chest_ir_cm;
  state.rear_leg_effort = robot.rear_leg_effort;
  state.turn_effort = robot.turn_effort;
  state.odometry_since_last_frame = robot.odometry_reported;
  return state;
}

CameraPose Physics::camera_pose(int slot) const {
  const Impl::Robot& robot = impl_->robot_at(slot);
  const league::Pose pose = robot.on_field ? impl_->pose_of(robot) : robot.return_pose;
  return camera_pose_from_head(pose, robot.head.actual());
}

Eigen::Vector3d Physics::ball_position_cm() const {
  const dReal* p = dBodyGetPosition(impl_->ball_body);
  return Eigen::Vector3d(p[0], p[1], p[2]) * kCmPerMetre;
}

Eigen::Vector3d Physics::ball_velocity_cm_s() const {
  const dReal* v = dBodyGetLinearVel(impl_->ball_body);
  return Eigen::Vector3d(v[0], v[1], v[2]) * kCmPerMetre;
}

Scene Physics::scene() const {
  Scene scene;
  scene.ball_cm = ball_position_cm();
  scene.ball_on_field = true;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const Impl::Robot& robot = impl_->robots[static_cast<size_t>(slot)];
    RobotAppearance& appearance = scene.robots[static_cast<size_t>(slot)];
    appearance.pose = robot.on_field ? impl_->pose_of(robot) : robot.return_pose;
    appearance.team = team_of_slot(slot);
    appearance.on_field = robot.on_field;
  }
  return scene;
}

std::optional<int> Physics::last_touch() const { return impl_->last_touch; }
const std::vector<RobotContact>& Physics::contacts() const { return impl_->contacts; }
uint64_t Physics::sim_time_ms() const { return impl_->frame * 1000 / 30; }
uint64_t Physics::frame() const { return impl_->frame; }
uint64_t Physics::ball_speed_clamps() const { return impl_->ball_speed_clamps; }
uint64_t Physics::ball_escapes() const { return impl_->ball_escapes; }
uint64_t Physics::robot_speed_clamps() const { return impl_->robot_speed_clamps; }
uint64_t Physics::robot_escapes() const { return impl_->robot_escapes; }

void Physics::place_ball(league::Point position) {
  check_finite(std::isfinite(position.x_cm) && std::isfinite(position.y_cm), "the ball position");
  impl_->place_ball(position);
}

void Physics::place_robot(int slot, const league::Pose& pose) {
  Impl::Robot& robot = impl_->robot_at(slot);
  check_finite(std::isfinite(pose.x_cm) && std::isfinite(pose.y_cm) && std::isfinite(pose.heading_deg), "a robot pose");
  robot.return_pose = pose;
  if (!robot.on_field) return;
  if (impl_->holder == slot) impl_->release_ball();
  impl_->place_on_field(robot, pose);
}

void Physics::remove_robot(int slot) {
  Impl::Robot& robot = impl_->robot_at(slot);
  if (!robot.on_field) return;
  if (impl_->holder == slot) impl_->release_ball();
  robot.return_pose = impl_->pose_of(robot);
  robot.on_field = false;
  // Parked far outside the carpet, one spot per slot, and out of every collision.
  impl_->set_body_pose(robot, {-500.0 - 50.0 * slot, -500.0, 0.0});
  dBodyDisable(robot.body);
  dGeomDisable(robot.geom);
  robot.walk.reset();
  robot.rear_leg_effort = 0;
  robot.turn_effort = 0;
  robot.odometry_true = {};
  robot.odometry_reported = {};
  robot.paw_left = robot.paw_right = false;
  robot.chest_ir_cm = kChestIrRangeCm;
}

void Physics::return_robot(int slot, std::optional<league::Pose> pose) {
  Impl::Robot& robot = impl_->robot_at(slot);
  if (pose) {
    check_finite(std::isfinite(pose->x_cm) && std::isfinite(pose->y_cm) && std::isfinite(pose->heading_deg),
                 "a robot pose");
  }
  if (pose) robot.return_pose = *pose;
  if (robot.on_field) {
    if (pose) place_robot(slot, *pose);
    return;
  }
  robot.on_field = true;
  dBodyEnable(robot.body);
  dGeomEnable(robot.geom);
  impl_->place_on_field(robot, robot.return_pose);
}

void Physics::reset_kickoff(league::Team kicking_off) { impl_->reset_kickoff(kicking_off); }

CommandCounters Physics::command_counters(int slot) const {
  const Impl::Robot& robot = impl_->robot_at(slot);
  return {robot.walk.rejected_commands(), robot.walk.clamped_commands(), robot.head.rejected_commands(),
          robot.head.clamped_commands()};
}

CommandCounters Physics::command_counters() const {
  CommandCounters total;
  for (int slot = 0; slot < kRobotSlots; ++slot) {
    const CommandCounters one = command_counters(slot);
    total.walk_rejected += one.walk_rejected;
    total.walk_clamped += one.walk_clamped;
    total.head_rejected += one.head_rejected;
    total.head_clamped += one.head_clamped;
  }
  return total;
}

}  // namespace fourlegs::world_sim
