#include <fourlegs/perception/colour_table.hpp>

#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fourlegs::perception {
namespace {

constexpr std::string_view kRecalibrateFix =
    "regenerate it with colour_calibrate (docs/perception.md, \"Recalibrating\") or correct the value";

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& problem,
                       std::string_view fix = kRecalibrateFix) {
  std::ostringstream message;
  message << "colour table '" << source << "': key '" << key << "': " << problem << "; fix: " << fix;
  throw ColourTableError(message.str());
}

template <std::size_t N>
std::array<double, N> read_numbers(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node || !node.IsSequence() || node.size() != N) {
    fail(source, key, "expected a list of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) {
    try {
      values[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(source, key, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(values[i])) fail(source, key, "element " + std::to_string(i) + " is not finite");
  }
  return values;
}

}  // namespace

std::filesystem::path default_colour_table_path() { return FOURLEGS_COLOUR_TABLE_PATH; }

ColourTable ColourTable::load(const std::filesystem::path& path) {
  const std::string source = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    fail(source, "(file)", "the file does not exist or is not a regular file",
         "pass the path of a colour table; the committed one is " + default_colour_table_path().string());
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(source);
  } catch (const YAML::Exception& e) {
    fail(source, "(document)", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) fail(source, "(document)", "expected a mapping with keys max_mahalanobis and classes");

  ColourCalibration calibration;
  const YAML::Node threshold = root["max_mahalanobis"];
  if (!threshold) fail(source, "max_mahalanobis", "missing");
  try {
    calibration.max_mahalanobis = threshold.as<double>();
  } catch (const YAML::Exception&) {
    fail(source, "max_mahalanobis", "not a number");
  }

  const YAML::Node classes = root["classes"];
  if (!classes || !classes.IsMap()) fail(source, "classes", "missing or not a mapping of class name to statistics");
  for (const auto& entry : classes) {
    const std::string name = entry.first.as<std::string>();
    const std::string key = "classes." + name;
    std::size_t index = kCalibratedClassCount;
    for (std::size_t c = 0; c < kCalibratedClassCount; ++c) {
      if (kColourClassNames[c] == name) index = c;
    }
    if (index == kCalibratedClassCount) {
      std::string known;
      for (std::size_t c = 0; c < kCalibratedClassCount; ++c)
        known += (c ? ", " : "") + std::string(kColourClassNames[c]);
      fail(source, key, "unknown colour class", "use one of: " + known);
    }
    const YAML::Node stats = entry.second;
    if (!stats.IsMap()) fail(source, key, "expected a mapping with mean_yuv and covariance_yuv");
    ColourGaussian& gaussian = calibration.classes[index];
    gaussian.mean_yuv = read_numbers<3>(stats["mean_yuv"], source, key + ".mean_yuv");
    gaussian.covariance_yuv = read_numbers<9>(stats["covariance_yuv"], source, key + ".covariance_yuv");
    if (stats["samples"]) {
      try {
        gaussian.samples = stats["samples"].as<std::uint64_t>();
      } catch (const YAML::Exception&) {
        fail(source, key + ".samples", "not a non-negative integer");
      }
    }
    calibration.present[index] = true;
  }
  return from_calibration(calibration, source);
}

ColourTable ColourTable::from_calibration(const ColourCalibration& calibration, const std::string& source) {
  if (!std::isfinite(calibration.max_mahalanobis) || calibration.max_mahalanobis <= 0.0) {
    fail(source, "max_mahalanobis", "must be a positive number (about 5 keeps 5-sigma noise in its class)");
  }
  bool any = false;
  std::array<Eigen::Matrix3d, kCalibratedClassCount> inverse{};
  std::array<Eigen::Vector3d, kCalibratedClassCount> mean{};
  for (std::size_t c = 0; c < kCalibratedClassCount; ++c) {
    if (!calibration.present[c]) continue;
    any = true;
    const std::string key = "classes." + std::string(kColourClassNames[c]);
    const ColourGaussian& g = calibration.classes[c];
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(g.mean_yuv[i] >= 0.0 && g.mean_yuv[i] <= 255.0)) {
        fail(source, key + ".mean_yuv", "each value must lie in [0, 255]");
      }
    }
    Eigen::Matrix3d covariance;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t k = 0; k < 3; ++k) {
        covariance(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = g.covariance_yuv[3 * r + k];
      }
    }
    if (!covariance.allFinite() || (covariance - covariance.transpose()).cwiseAbs().maxCoeff() > 1e-6) {
      fail(source, key + ".covariance_yuv", "must be a symmetric 3x3 matrix, row major");
    }
    const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
    if (llt.info() != Eigen::Success || covariance.diagonal().minCoeff() <= 0.0) {
      fail(source, key + ".covariance_yuv", "must be positive definite");
    }
    inverse[c] = llt.solve(Eigen::Matrix3d::Identity());
    mean[c] = Eigen::Vector3d(g.mean_yuv[0], g.mean_yuv[1], g.mean_yuv[2]);
  }
  if (!any) fail(source, "classes", "no colour class given");

  ColourTable table;
  table.calibration_ = calibration;
  table.lut_.assign(static_cast<std::size_t>(kLutCellsPerChannel) * kLutCellsPerChannel * kLutCellsPerChannel,
                    static_cast<std::uint8_t>(ColourClass::Unknown));
  const double max_sq = calibration.max_mahalanobis * calibration.max_mahalanobis;
  // Each cell is classified at its centre.
  const double half_cell = (1 << kLutShift) / 2.0 - 0.5;
  for (int y = 0; y < kLutCellsPerChannel; ++y) {
    for (int u = 0; u < kLutCellsPerChannel; ++u) {
      for (int v = 0; v < kLutCellsPerChannel; ++v) {
        const Eigen::Vector3d yuv((y << kLutShift) + half_cell, (u << kLutShift) + half_cell,
                                  (v << kLutShift) + half_cell);
        double best_sq = std::numeric_limits<double>::infinity();
        std::size_t best = kCalibratedClassCount;
        for (std::size_t c = 0; c < kCalibratedClassCount; ++c) {
          if (!calibration.present[c]) continue;
          const Eigen::Vector3d d = yuv - mean[c];
          const double sq = d.dot(inverse[c] * d);
          if (sq < best_sq) {
            best_sq = sq;
            best = c;
          }
        }
        if (best_sq <= max_sq) {
          table.lut_[index(static_cast<std::uint8_t>(y << kLutShift), static_cast<std::uint8_t>(u << kLutShift),
                           static_cast<std::uint8_t>(v << kLutShift))] = static_cast<std::uint8_t>(best);
        }
      }
    }
  }
  return table;
}

void write_colour_table(const std::filesystem::path& path, const ColourCalibration& calibration,
                        const std::string& header) {
  std::ofstream out(path);
  if (!out)
    throw ColourTableError("colour table '" + path.string() + "': cannot open for writing; fix: check the path");
  std::istringstream header_lines(header);
  for (std::string line; std::getline(header_lines, line);) out << "# " << line << '\n';
  out << std::fixed << std::setprecision(3);
  out << "max_mahalanobis: " << calibration.max_mahalanobis << '\n';
  out << "classes:\n";
  for (std::size_t c = 0; c < kCalibratedClassCount; ++c) {
    if (!calibration.present[c]) continue;
    const ColourGaussian& g = calibration.classes[c];
    out << "  " << kColourClassNames[c] << ":\n";
    out << "    mean_yuv: [" << g.mean_yuv[0] << ", " << g.mean_yuv[1] << ", " << g.mean_yuv[2] << "]\n";
    out << "    covariance_yuv: [";
    for (std::size_t i = 0; i < 9; ++i) out << (i ? ", " : "") << g.covariance_yuv[i];
    out << "]\n";
    out << "    samples: " << g.samples << '\n';
  }
  if (!out) throw ColourTableError("colour table '" + path.string() + "': write failed; fix: check disk space");
}

}  // namespace fourlegs::perception
