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
};

void write_png_strip(const Motion& m, const std::string& path, const StripParams& params = {});
// The same strip for a raw source (mocap) skeleton, Y up as read (debugging readers):
// bones coloured by a guess from their names (ASF lfemur, BVH UpperArm_L, LeftArm, ...),
// cells centred on the first root joint; joint_colours, if given, needs one per joint.
void write_png_strip_source(const SourceMotion& m, const std::string& path, const StripParams& params = {});
// Minimal RGB PNG encoder (zlib) used by the strip writer and tools.
void write_png_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace sinc
