// PNG strips of a motion: N frames, front and side views, stick figure coloured by body part.
#pragma once
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/source_motion.h"

namespace sinc {

struct StripParams {
  int frames = 8;          // evenly spaced frames
  int cell = 160;          // pixel size of one view
  bool front = true;       // row of front views (looking along +Y, x right)
  bool side = true;        // row of side views (looking along -X)
  std::string title;       // drawn top-left when non-empty
  // Optional per-joint colour override (22 entries of 0xRRGGBB); empty = colour by part.
  std::vector<unsigned> joint_colours;
  // Explicit frame indices (overrides `frames`) and a label per cell (default: the frame number).
  std::vector<int> frame_indices;
  std::vector<std::string> cell_labels;
  // A timeline band under the views: bars [start, end) seconds per track, labelled, on a time
  // axis spanning the strip, with a tick where each cell's frame lies (timelines).
  struct Bar {
    int track = 0;
    double start = 0, end = 0;
    std::string label;
  };
  std::vector<Bar> bars;
};

void write_png_strip(const Motion& m, const std::string& path, const StripParams& params = {});
// The same strip for a raw source (mocap) skeleton, Y up as read (debugging readers):
// bones coloured by a guess from their names (ASF lfemur, BVH UpperArm_L, LeftArm, ...),
// cells centred on the first root joint; joint_colours, if given, needs one per joint.
void write_png_strip_source(const SourceMotion& m, const std::string& path, const StripParams& params = {});
// Minimal RGB PNG encoder (zlib) used by the strip writer and tools.
void write_png_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

// An RGB raster with the strip's drawing primitives, clipped to the image; colours 0xRRGGBB.
// Also what tools draw plots with (sinc-train's loss curve).
class RgbImage {
 public:
  RgbImage(int width, int height, unsigned background = 0xFFFFFF);
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<unsigned char>& rgb() const { return rgb_; }
  void put(int x, int y, unsigned colour);
  void rect(int x0, int y0, int x1, int y1, unsigned colour);  // [x0, x1) x [y0, y1)
  void disc(double cx, double cy, double r, unsigned colour);
  void ring(double cx, double cy, double r, double thickness, unsigned colour);
  void line(double x0, double y0, double x1, double y1, double thickness, unsigned colour);
  // 3x5 capitals, digits and punctuation at an integer scale, top-left at (x, y); returns the
  // width drawn (text_width).
  int text(int x, int y, const std::string& s, unsigned colour, int scale = 2);
  static int text_width(const std::string& s, int scale = 2) { return static_cast<int>(s.size()) * 4 * scale; }
  void write_png(const std::string& path) const { write_png_rgb(path, width_, height_, rgb_); }

 private:
  int width_, height_;
  std::vector<unsigned char> rgb_;
};

}  // namespace sinc
