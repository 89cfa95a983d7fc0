#include "segmentation.hpp"

#include <algorithm>

namespace fourlegs::perception {

void classify_and_segment(std::span<const std::uint8_t> yuyv, int width, int height, const ColourTable& table,
                          cv::Mat& classes, Segmentation& segmentation) {
  classes.create(height, width, CV_8UC1);
  std::vector<Run>& runs = segmentation.runs;
  runs.clear();
  const std::uint8_t* lut = table.lut();
  int previous_row_begin = 0;
  int previous_row_end = 0;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = yuyv.data() + static_cast<std::ptrdiff_t>(y) * width * 2;
    std::uint8_t* row = classes.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; x += 2, in += 4) {
      row[x] = lut[ColourTable::index(in[0], in[1], in[3])];
      row[x + 1] = lut[ColourTable::index(in[2], in[1], in[3])];
    }
    const int row_begin = static_cast<int>(runs.size());
    for (int x = 0; x < width;) {
      const auto colour = static_cast<ColourClass>(row[x]);
      int end = x + 1;
      while (end < width && row[end] == row[x]) ++end;
      if (is_blob_colour(colour)) {
        const int index = static_cast<int>(runs.size());
        runs.push_back(Run{y, x, end - 1, colour, index});
      }
      x = end;
    }
    const int row_end = static_cast<int>(runs.size());
    // Join runs of one colour that overlap the previous row's.
    int j = previous_row_begin;
    for (int i = row_begin; i < row_end; ++i) {
      const Run run = runs[static_cast<std::size_t>(i)];
      while (j < previous_row_end && runs[static_cast<std::size_t>(j)].x1 < run.x0) ++j;
      for (int k = j; k < previous_row_end && runs[static_cast<std::size_t>(k)].x0 <= run.x1; ++k) {
        if (runs[static_cast<std::size_t>(k)].colour != run.colour) continue;
        const int a = segmentation.find(i);
        const int b = segmentation.find(k);
        if (a != b) runs[static_cast<std::size_t>(std::max(a, b))].parent = std::min(a, b);
      }
    }
    previous_row_begin = row_begin;
    previous_row_end = row_end;
  }

  std::vector<Blob>& blobs = segmentation.blobs;
  blobs.clear();
  segmentation.blob_of_root.assign(runs.size(), -1);
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const int root = segmentation.find(i);
    int& blob_index = segmentation.blob_of_root[static_cast<std::size_t>(root)];
    const Run& run = runs[static_cast<std::size_t>(i)];
    if (blob_index < 0) {
      blob_index = static_cast<int>(blobs.size());
      blobs.push_back(Blob{run.colour, 0, run.x0, run.x1, run.y, run.y, 0.0, 0.0, root});
    }
    Blob& blob = blobs[static_cast<std::size_t>(blob_index)];
    const int length = run.x1 - run.x0 + 1;
    blob.area_px += length;
    blob.x_min = std::min(blob.x_min, run.x0);
    blob.x_max = std::max(blob.x_max, run.x1);
    blob.y_min = std::min(blob.y_min, run.y);
    blob.y_max = std::max(blob.y_max, run.y);
    blob.sum_x += length * (run.x0 + run.x1) / 2.0;
    blob.sum_y += static_cast<double>(length) * run.y;
  }
}

}  // namespace fourlegs::perception
