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

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "sinc-strip: %s\n"
               "usage: sinc-strip <motion.npz|.bvh|.amc> out.png [options]\n"
               "       sinc-strip --asf skel.asf --amc take.amc out.png [options]\n"
               "options: --frames N (8)  --cell PIXELS (160)  --title TEXT (file name)\n"
               "         --raw (source skeleton, BVH/ASF only)  --no-front  --no-side\n",
               why);
  return 2;
}

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = s.find_last_of('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

bool parse_int(const std::string& s, int lo, int hi, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string asf, amc;
  bool raw = false, title_set = false;
  sinc::StripParams params;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)name;
      return argv[++i];
    };
    if (a == "-h" || a == "--help") { usage("PNG strip of a motion"); return 0; }
    if (a == "--frames" || a == "--cell" || a == "--title" || a == "--asf" || a == "--amc") {
      const char* v = value(a.c_str());
      if (!v) return usage((a + " needs a value").c_str());
      if (a == "--frames" && !parse_int(v, 1, 200, params.frames)) return usage("--frames must be 1..200");
      if (a == "--cell" && !parse_int(v, 48, 2048, params.cell)) return usage("--cell must be 48..2048");
      if (a == "--title") { params.title = v; title_set = true; }
      if (a == "--asf") asf = v;
      if (a == "--amc") amc = v;
    } else if (a == "--raw") {
      raw = true;
    } else if (a == "--no-front") {
      params.front = false;
    } else if (a == "--no-side") {
      params.side = false;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else {
      positional.push_back(a);
    }
  }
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
