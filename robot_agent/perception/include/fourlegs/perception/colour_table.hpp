#pragma once
// Colour classification (thesis 2.1; DESIGN.md, "perception"): the robot's colour classes and
// the lookup table from YUV to class. The table is data, as a colour calibration is: a YAML
// file holds one Gaussian (mean and covariance in YUV) per class, written by the
// colour_calibrate tool from labelled samples, and load() turns it into a dense lookup table
// on the top kLutBitsPerChannel bits of Y, U and V.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fourlegs::perception {

enum class ColourClass : std::uint8_t {
  FieldGreen = 0,
  White,
  Orange,     // ball
  Pink,       // beacon band
  SkyBlue,    // blue goal, beacon band
  Yellow,     // yellow goal, beacon band
  RobotRed,   // red team's uniform
  RobotBlue,  // blue team's uniform (dark blue, not the goal's sky blue)
  RobotBody,  // the ERS-7's white/silver shell
  Unknown,    // everything else: background, floor, mixed and noisy pixels
};

inline constexpr std::size_t kColourClassCount = 10;
// The classes a calibration gives a Gaussian (all but Unknown).
inline constexpr std::size_t kCalibratedClassCount = kColourClassCount - 1;

// The names the YAML file uses, indexed by ColourClass.
inline constexpr std::array<std::string_view, kColourClassCount> kColourClassNames{
    "field_green", "white", "orange", "pink", "sky_blue", "yellow", "robot_red", "robot_blue", "robot_body", "unknown"};

constexpr std::string_view colour_class_name(ColourClass c) { return kColourClassNames[static_cast<std::size_t>(c)]; }

// The default table: the committed calibration in the source tree, so that agents and tests
// find it from a clean checkout (FOURLEGS_COLOUR_TABLE_PATH, set by perception.cmake).
std::filesystem::path default_colour_table_path();

// A load error: the message names the file, the key and the fix.
class ColourTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One class of a calibration: the statistics of its YUV samples.
struct ColourGaussian {
  std::array<double, 3> mean_yuv{};
  std::array<double, 9> covariance_yuv{};  // row major, symmetric positive definite
  std::uint64_t samples = 0;
};

struct ColourCalibration {
  // A cell joins the class of smallest Mahalanobis distance if that distance is at most this;
  // otherwise it is Unknown.
  double max_mahalanobis = 5.0;
  std::array<ColourGaussian, kCalibratedClassCount> classes{};
  std::array<bool, kCalibratedClassCount> present{};  // classes the calibration gives
};

class ColourTable {
 public:
  // 6 bits per channel: a 64^3 table of 256 KiB. The palette's classes lie many cells apart
  // (palette.hpp keeps them apart), so a finer table would not classify better.
  static constexpr int kLutBitsPerChannel = 6;
  static constexpr int kLutCellsPerChannel = 1 << kLutBitsPerChannel;
  static constexpr int kLutShift = 8 - kLutBitsPerChannel;

  // Throws ColourTableError (file, key, fix) on a missing file, bad YAML or bad values.
  static ColourTable load(const std::filesystem::path& path);
  // Throws ColourTableError on bad values; `source` names where they came from.
  static ColourTable from_calibration(const ColourCalibration& calibration, const std::string& source);

  ColourClass classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) const {
    return static_cast<ColourClass>(lut_[index(y, u, v)]);
  }
  const std::uint8_t* lut() const { return lut_.data(); }
  static std::size_t index(std::uint8_t y, std::uint8_t u, std::uint8_t v) {
    return (static_cast<std::size_t>(y >> kLutShift) << (2 * kLutBitsPerChannel)) |
           (static_cast<std::size_t>(u >> kLutShift) << kLutBitsPerChannel) | static_cast<std::size_t>(v >> kLutShift);
  }
  const ColourCalibration& calibration() const { return calibration_; }

 private:
  ColourTable() = default;
  ColourCalibration calibration_;
  std::vector<std::uint8_t> lut_;
};

// Writes a calibration as the YAML load() reads; `header` goes into a leading comment.
void write_colour_table(const std::filesystem::path& path, const ColourCalibration& calibration,
                        const std::string& header);

}  // namespace fourlegs::perception
