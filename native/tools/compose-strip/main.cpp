// sinc-compose-strip: composes two motion files by body part and writes PNG strips of the
// inputs and the composite, the composite's joints coloured by where they came from.
//
//   sinc-compose-strip A.bvh "walk" B.bvh "wave with the right hand" OUT_PREFIX
//       [--fps 20] [--frames 8] [--centered]
// Parts come from the labeler on the two texts. Writes OUT_PREFIX-a.png, -b.png, -composite.png
// (base joints blue, overlay joints orange).
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "sinc/compose.h"
#include "sinc/error.h"
#include "sinc/labeler.h"
#include "sinc/load.h"
#include "sinc/render.h"
#include "sinc/resample.h"
#include "../tool_cli.h"

namespace {

std::string names(sinc::PartSet s) {
  std::string out;
  for (const auto& n : sinc::part_set_names(s)) out += (out.empty() ? "" : "+") + n;
  return out.empty() ? "none" : out;
}

int run(const std::vector<std::string>& pos, double fps, int frames, sinc::TrimMode trim) {
  const sinc::Motion a = sinc::resample(sinc::load_motion_file(pos[0]), fps);
  const sinc::Motion b = sinc::resample(sinc::load_motion_file(pos[2]), fps);
  const sinc::Labeler& labeler = sinc::default_labeler();
  const sinc::PartSet pa = labeler.parts(pos[1]), pb = labeler.parts(pos[3]);
  const sinc::ComposeResult r = sinc::compose_motions(a, pa, b, pb, trim);

  sinc::StripParams params;
  params.frames = frames;
  params.title = pos[1] + " (" + names(pa) + ")";
  sinc::write_png_strip(a, pos[4] + "-a.png", params);
  params.title = pos[3] + " (" + names(pb) + ")";
  sinc::write_png_strip(b, pos[4] + "-b.png", params);
  params.title = "composite: base " + names(r.base_parts) + ", overlay " + names(r.overlay_parts);
  for (int j = 0; j < 22; ++j) params.joint_colours.push_back(r.joint_source[j] ? 0xf08020u : 0x3070d0u);
  sinc::write_png_strip(r.motion, pos[4] + "-composite.png", params);
  std::cout << "A: " << pos[1] << " -> " << names(pa) << " (" << a.frames() << " frames)\n"
            << "B: " << pos[3] << " -> " << names(pb) << " (" << b.frames() << " frames)\n"
            << "composite: " << r.motion.frames() << " frames at " << r.motion.fps << " fps, swapped "
            << (r.swapped ? "yes" : "no") << "; wrote " << pos[4] << "-{a,b,composite}.png\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> pos;
  double fps = 20.0;
  int frames = 8;
  bool centered = false;
  CLI::App app{"Composes two motion files by body part (parts from the labeler on the two texts) and writes "
               "OUT_PREFIX-a.png, -b.png and -composite.png (base joints blue, overlay joints orange).",
               "sinc-compose-strip"};
  app.add_option("files", pos, "A_FILE A_TEXT B_FILE B_TEXT OUT_PREFIX")->required()->expected(5);
  app.add_option("--fps", fps, "frame rate the motions are resampled to")->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--frames", frames, "frames per strip")->check(CLI::Range(1, 200))->capture_default_str();
  app.add_flag("--centered", centered, "trim the longer motion around its centre (default: from the start)");
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-compose-strip", [&]() {
    return run(pos, fps, frames, centered ? sinc::TRIM_CENTERED : sinc::TRIM_FROM_START);
  });
}
