#pragma once
// Colour classification of a YUYV frame and run-length blobs of the landmark colours, in the
// manner of CMVision (Bruce, Balch and Veloso 2000), which the 2005 league's vision modules
// built on: each row is cut into runs of one class, and runs that touch in adjacent rows join
// one blob (4-connected) by union-find.

#include <fourlegs/perception/colour_table.hpp>

#include <opencv2/core.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace fourlegs::perception {

struct Run {
  int y = 0;
  int x0 = 0;  // first pixel
  int x1 = 0;  // last pixel (inclusive)
  ColourClass colour = ColourClass::Unknown;
  int parent = 0;  // union-find; the root run's index names the blob
};

struct Blob {
  ColourClass colour = ColourClass::Unknown;
  int area_px = 0;
  int x_min = 0;
  int x_max = 0;
  int y_min = 0;
  int y_max = 0;
  double sum_x = 0.0;
  double sum_y = 0.0;
  int root_run = 0;
  int width_px() const { return x_max - x_min + 1; }
  int height_px() const { return y_max - y_min + 1; }
  double centroid_x() const { return sum_x / area_px; }
  double centroid_y() const { return sum_y / area_px; }
  bool touches_border(int width, int height) const {
    return x_min == 0 || y_min == 0 || x_max == width - 1 || y_max == height - 1;
  }
};

// Blob classes: the ball and the landmarks. Robots and the field are scanned by columns
// (field_features.cpp), which needs no blobs.
constexpr bool is_blob_colour(ColourClass c) {
  return c == ColourClass::Orange || c == ColourClass::Pink || c == ColourClass::SkyBlue || c == ColourClass::Yellow;
}

constexpr bool is_robot_colour(ColourClass c) {
  return c == ColourClass::RobotBody || c == ColourClass::RobotRed || c == ColourClass::RobotBlue;
}

struct Segmentation {
  std::vector<Run> runs;          // row by row, left to right
  std::vector<Blob> blobs;        // one per union-find root
  std::vector<int> blob_of_root;  // run index -> blob index (valid for roots)

  int find(int run) {
    while (runs[static_cast<std::size_t>(run)].parent != run) {
      Run& r = runs[static_cast<std::size_t>(run)];
      r.parent = runs[static_cast<std::size_t>(r.parent)].parent;
      run = r.parent;
    }
    return run;
  }
  int blob_of_run(int run) { return blob_of_root[static_cast<std::size_t>(find(run))]; }
};

// Classifies every pixel of a 208 x 160 YUYV frame into `classes` (CV_8UC1, ColourClass; each
// pixel with its own Y and its pair's U and V) and builds the blobs of the blob colours.
void classify_and_segment(std::span<const std::uint8_t> yuyv, int width, int height, const ColourTable& table,
                          cv::Mat& classes, Segmentation& segmentation);

}  // namespace fourlegs::perception
