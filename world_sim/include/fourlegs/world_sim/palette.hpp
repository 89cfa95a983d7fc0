#pragma once
// The colours the simulator's camera paints, as YUV triples (BT.601, full range). The
// renderer draws only these (before pixel noise), and the vision module builds its colour
// table (thesis 2.1, colour classification) from them, so every pair of entries is kept
// well apart in YUV space (camera_test checks a minimum distance). The values are
// realistic-ish conversions of the objects' RGB colours, nudged apart where two classes met.

#include <fourlegs/league/field.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

namespace fourlegs::world_sim {

struct YuvColour {
  std::uint8_t y = 0;
  std::uint8_t u = 0;
  std::uint8_t v = 0;
  friend bool operator==(const YuvColour&, const YuvColour&) = default;
};

// The renderer's colour classes; the value indexes kPaletteYuv.
enum class PaletteColour : std::uint8_t {
  FieldGreen = 0,  // carpet, including its margins and the goals' floors
  White,           // field lines and the beacons' bases
  Orange,          // ball
  Pink,            // beacon band
  SkyBlue,         // blue goal and beacon band
  Yellow,          // yellow goal and beacon band
  RobotBody,       // ERS-7 white/silver shell
  RobotRed,        // red team's uniform patch
  RobotBlue,       // blue team's uniform patch (dark blue, unlike the goal's sky blue)
  Floor,           // the hall floor beyond the carpet
  Background,      // everything above the horizon
};

inline constexpr std::size_t kPaletteColourCount = 11;

inline constexpr std::array<YuvColour, kPaletteColourCount> kPaletteYuv{{
    {100, 105, 85},   // FieldGreen: RGB about (40, 140, 60)
    {230, 128, 128},  // White
    {145, 50, 205},   // Orange: RGB about (255, 120, 0)
    {160, 145, 195},  // Pink: RGB about (255, 105, 180)
    {130, 185, 75},   // SkyBlue: RGB about (60, 150, 230)
    {205, 35, 150},   // Yellow: RGB about (240, 220, 40)
    {170, 140, 115},  // RobotBody: silver with a slight blue cast, darker than the lines
    {80, 104, 212},   // RobotRed: RGB about (200, 30, 40)
    {45, 180, 110},   // RobotBlue: RGB about (20, 40, 140)
    {50, 128, 128},   // Floor: dark grey
    {125, 128, 128},  // Background: mid grey, the hall beyond the field
}};

constexpr YuvColour yuv_of(PaletteColour colour) { return kPaletteYuv[static_cast<std::size_t>(colour)]; }

// The palette entry a league colour is painted with (goals, beacons, ball, lines, carpet).
constexpr PaletteColour palette_colour_of(league::Colour colour) {
  switch (colour) {
    case league::Colour::Pink: return PaletteColour::Pink;
    case league::Colour::Blue: return PaletteColour::SkyBlue;
    case league::Colour::Yellow: return PaletteColour::Yellow;
    case league::Colour::White: return PaletteColour::White;
    case league::Colour::Green: return PaletteColour::FieldGreen;
    case league::Colour::Orange: return PaletteColour::Orange;
  }
  return PaletteColour::Background;
}

// The uniform colour of a team (0 blue, 1 red, as RobotAppearance::team).
constexpr PaletteColour uniform_colour_of_team(int team) {
  return team == 0 ? PaletteColour::RobotBlue : PaletteColour::RobotRed;
}

}  // namespace fourlegs::world_sim
