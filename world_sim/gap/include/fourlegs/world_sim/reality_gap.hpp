#pragma once
// The reality gap: where the thesis says its robots failed, the simulator models the cause, so
// that a behaviour the thesis found worse also plays worse here (docs/simulator.md, "The
// reality gap"). Each model's parameters have a source; where neither the thesis nor the ERS-7
// facts give a number, the value was calibrated once against the thesis's experiments and is
// marked so. RealityGap{} is still the idealised simulator: every model is off by default until
// play is robust against the calibrated models (docs/experiments.md, "Not yet the default").
// calibrated_gap() holds the calibrated values; a match config selects them with
// `reality_gap: {calibrated: true}`, an experiment with `fourlegs experiment --calibrated`.

#include <optional>
#include <string>

namespace fourlegs::world_sim {

// Motion blur (thesis 2.4.1: "the robot could not detect the ball at all while it was spinning"
// at 280 cm). The camera integrates light over its exposure, so a turning camera smears the
// scene across the image by (angular speed x exposure x focal length) pixels; a small far ball
// mixes with the green around it until the colour table no longer calls it orange. The ERS-7's
// exposure is not documented (OPEN-R offers slow, mid and fast shutter settings without
// figures): 7 ms was calibrated against Table 2.3's fall from 130 to 250 cm and the 280 cm limit
// (a spin at 180 deg/s then smears the image by 4 pixels, most of a ball's width at 280 cm).
struct CameraGap {
  double exposure_ms = 0.0;  // 0: no motion blur; calibrated 7
};

// The head servos (thesis 2.2.6: a tilt command that drops to -80 and comes straight back
// "cannot be handled well by the mechanical motor of the head, and hence, delays the head
// motion"). Beyond the joint speed limits of head_model.hpp, a real servo
// - acts on a command late: OPEN-R buffers joint commands in vectors of four 8 ms frames, so a
//   command the robot sends takes effect about 32 ms later;
// - cannot reverse at once: its acceleration is bounded, so a reversal costs time and angle;
// - overshoots a large step: its position loop (a gain per second) brakes late against that
//   bounded acceleration.
// The acceleration and the gain are not published for the ERS-7 head: 4000 deg/s^2 (the tilt's
// full speed in 75 ms) and 25 per second (a step under 13 degrees settles without overshoot, a
// 70-degree drop overshoots by a few degrees) are calibrated against Tables 2.2 and 2.3.
struct HeadServoGap {
  double command_latency_ms = 0.0;   // 0: a command acts at once; calibrated 32
  double max_accel_deg_s2 = 0.0;     // 0: no acceleration limit (the speed limit only); calibrated 4000
  double position_gain_per_s = 0.0;  // 0: no position loop (straight to the target); calibrated 25
};

// Kick variability (thesis 4.4.1: the robots "missed shooting" in 25 of the 39 shots of Table
// 4.1 and 16 of the 45 of Table 4.2, to the left, into the robot in the centre and to the right).
// The kick catalogue's own spread (ball_handling.cpp: a head tap 0 +- 5 degrees) is that of a
// motion that always meets the ball the same way; a real kick meets it a little off its centre,
// with the ball not quite at the chin and the body still moving, so the ball leaves up to twice
// as far off. That spread is not published for the ERS-7: a normal spread of 8 degrees and 15 %
// of the speed on every kick was calibrated against Tables 4.1 and 4.2 (docs/experiments.md).
struct KickGap {
  double direction_sd_deg = 0.0;   // 0: the catalogue's spread only; calibrated 8
  double speed_sd_fraction = 0.0;  // 0: the catalogue's spread only; calibrated 0.15
};

struct RealityGap {
  CameraGap camera;
  HeadServoGap head;
  KickGap kick;
};

// Every model off: the idealised simulator (joint speed limits and pixel noise only), the same
// as RealityGap{} today.
RealityGap ideal_world();
// Every model on with its calibrated value: exposure 7 ms, head latency 32 ms, 4000 deg/s^2,
// gain 25 per second, kicks spread by 8 degrees and 15 % of their speed.
RealityGap calibrated_gap();

// Why the parameters are unusable (a negative or non-finite value, a latency beyond a second),
// naming the config key; nullopt when they are fine.
std::optional<std::string> check_reality_gap(const RealityGap& gap);

}  // namespace fourlegs::world_sim
