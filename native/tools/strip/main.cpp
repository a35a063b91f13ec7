// sinc-strip: PNG strip (front + side stick figures) of a motion file.
//   sinc-strip <motion.npz|.bvh|.amc> out.png [--frames 8] [--cell 160] [--title T] [--raw]
//   sinc-strip --asf skel.asf --amc take.amc out.png [...]
// Motions are converted to SMPL-22 (load_motion_file / load_amc_smpl) and drawn with the
// SMPL skeleton; --raw draws the source skeleton as read instead (BVH and ASF/AMC only),
// which is how the readers are checked before retargeting.
// Exit codes: 0 written, 1 bad input file or write failure, 2 bad command line.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/load.h"
#include "sinc/render.h"
#include "../tool_cli.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr, "sinc-strip: %s (see --help)\n", why);
  return 2;
}

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = s.find_last_of('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string asf, amc;
  bool raw = false, no_front = false, no_side = false;
  sinc::StripParams params;
  CLI::App app{"PNG strip (front + side stick figures) of a motion file, converted to SMPL-22; --raw draws the "
               "source skeleton as read (BVH and ASF/AMC only).", "sinc-strip"};
  app.add_option("files", positional, "<motion.npz|.bvh|.amc> out.png (with --asf/--amc: out.png only)")
      ->required();
  app.add_option("--frames", params.frames, "frames shown")->check(CLI::Range(1, 200))->capture_default_str();
  app.add_option("--cell", params.cell, "PIXELS per frame")->check(CLI::Range(48, 2048))->capture_default_str();
  CLI::Option* title = app.add_option("--title", params.title, "TEXT (default: the file name)");
  app.add_option("--asf", asf, "skel.asf (with --amc)");
  app.add_option("--amc", amc, "take.amc (with --asf)");
  app.add_flag("--raw", raw, "the source skeleton (BVH / ASF only)");
  app.add_flag("--no-front", no_front, "no front view");
  app.add_flag("--no-side", no_side, "no side view");
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  params.front = !no_front;
  params.side = !no_side;
  const bool title_set = title->count() > 0;
  if (!params.front && !params.side) return usage("--no-front and --no-side leave nothing to draw");
  const bool acclaim = !asf.empty() || !amc.empty();
  if (acclaim && (asf.empty() || amc.empty())) return usage("--asf and --amc go together");
  if (positional.size() != (acclaim ? 1u : 2u)) return usage("expected an input motion and an output .png");
  const std::string input = acclaim ? amc : positional[0];
  const std::string output = positional.back();
  if (!title_set) params.title = stem(input) + (raw ? " (source skeleton)" : "");

  try {
    const std::string ext = sinc::lower_extension(input);
    if (raw) {
      if (acclaim) {
        sinc::write_png_strip_source(sinc::read_asf_amc(asf, amc), output, params);
      } else if (ext == ".amc") {
        sinc::write_png_strip_source(sinc::read_asf_amc(sinc::find_asf_for_amc(input), input), output, params);
      } else if (ext == ".bvh") {
        sinc::write_png_strip_source(sinc::read_bvh(input), output, params);
      } else {
        return usage("--raw needs a .bvh or ASF/AMC input");
      }
    } else {
      const sinc::Motion m = acclaim ? sinc::load_amc_smpl(asf, amc) : sinc::load_motion_file(input);
      sinc::write_png_strip(m, output, params);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinc-strip: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", output.c_str());
  return 0;
}
