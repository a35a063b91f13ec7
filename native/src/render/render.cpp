// PNG strips: a software rasteriser (discs and thick lines), a 3x5 bitmap font and a PNG
// encoder on zlib. Layout: a header band (title, rate, length), then one row per view with
// one cell per sampled frame. Every cell uses the same scale (fit to the whole motion) and
// is centred horizontally on the root of its frame; the floor (z = 0) has ticks every
// 0.5 m of world position and the root's whole path is drawn faintly, so travel shows as
// ticks and path sliding under the figure.
#include "sinc/render.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/parts.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

// --- 3x5 font ('#' = ink), drawn at an integer scale ---
struct Glyph {
  char c;
  const char* rows[5];
};
const Glyph kFont[] = {
    {'A', {".#.", "#.#", "###", "#.#", "#.#"}}, {'B', {"##.", "#.#", "##.", "#.#", "##."}},
    {'C', {".##", "#..", "#..", "#..", ".##"}}, {'D', {"##.", "#.#", "#.#", "#.#", "##."}},
    {'E', {"###", "#..", "##.", "#..", "###"}}, {'F', {"###", "#..", "##.", "#..", "#.."}},
    {'G', {".##", "#..", "#.#", "#.#", ".##"}}, {'H', {"#.#", "#.#", "###", "#.#", "#.#"}},
    {'I', {"###", ".#.", ".#.", ".#.", "###"}}, {'J', {"..#", "..#", "..#", "#.#", ".#."}},
    {'K', {"#.#", "#.#", "##.", "#.#", "#.#"}}, {'L', {"#..", "#..", "#..", "#..", "###"}},
    {'M', {"#.#", "###", "#.#", "#.#", "#.#"}}, {'N', {"##.", "#.#", "#.#", "#.#", "#.#"}},
    {'O', {".#.", "#.#", "#.#", "#.#", ".#."}}, {'P', {"##.", "#.#", "##.", "#..", "#.."}},
    {'Q', {".#.", "#.#", "#.#", "##.", ".##"}}, {'R', {"##.", "#.#", "##.", "#.#", "#.#"}},
    {'S', {".##", "#..", ".#.", "..#", "##."}}, {'T', {"###", ".#.", ".#.", ".#.", ".#."}},
    {'U', {"#.#", "#.#", "#.#", "#.#", "###"}}, {'V', {"#.#", "#.#", "#.#", "#.#", ".#."}},
    {'W', {"#.#", "#.#", "###", "###", "#.#"}}, {'X', {"#.#", "#.#", ".#.", "#.#", "#.#"}},
    {'Y', {"#.#", "#.#", ".#.", ".#.", ".#."}}, {'Z', {"###", "..#", ".#.", "#..", "###"}},
    {'0', {"###", "#.#", "#.#", "#.#", "###"}}, {'1', {".#.", "##.", ".#.", ".#.", "###"}},
    {'2', {"##.", "..#", ".#.", "#..", "###"}}, {'3', {"##.", "..#", ".#.", "..#", "##."}},
    {'4', {"#.#", "#.#", "###", "..#", "..#"}}, {'5', {"###", "#..", "##.", "..#", "##."}},
    {'6', {".##", "#..", "###", "#.#", "###"}}, {'7', {"###", "..#", ".#.", ".#.", ".#."}},
    {'8', {"###", "#.#", "###", "#.#", "###"}}, {'9', {"###", "#.#", "###", "..#", "##."}},
    {' ', {"...", "...", "...", "...", "..."}}, {'-', {"...", "...", "###", "...", "..."}},
    {'_', {"...", "...", "...", "...", "###"}}, {'.', {"...", "...", "...", "...", ".#."}},
    {':', {"...", ".#.", "...", ".#.", "..."}}, {'/', {"..#", "..#", ".#.", "#..", "#.."}},
    {'(', {".#.", "#..", "#..", "#..", ".#."}}, {')', {".#.", "..#", "..#", "..#", ".#."}},
    {'+', {"...", ".#.", "###", ".#.", "..."}}, {'=', {"...", "###", "...", "###", "..."}},
    {',', {"...", "...", "...", ".#.", "#.."}}, {'#', {"#.#", "###", "#.#", "###", "#.#"}},
    {'*', {"...", "#.#", ".#.", "#.#", "..."}}, {'%', {"#..", "..#", ".#.", "#..", "..#"}},
    {'>', {"#..", ".#.", "..#", ".#.", "#.."}}, {'<', {"..#", ".#.", "#..", ".#.", "..#"}},
    {'\'', {".#.", ".#.", "...", "...", "..."}}, {'?', {"##.", "..#", ".#.", "...", ".#."}},
};

const Glyph& glyph_for(char c) {
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kFont)
    if (g.c == u) return g;
  for (const Glyph& g : kFont)
    if (g.c == '?') return g;
  return kFont[0];
}

// Bone colours by body part: left side cool, right side warm, torso dark.
unsigned part_colour(BodyPart p) {
  switch (p) {
    case PART_GLOBAL: return 0x7f7f7f;
    case PART_TORSO: return 0x3a3a3a;
    case PART_LEFT_ARM: return 0x1f5fd6;
    case PART_RIGHT_ARM: return 0xd62728;
    case PART_LEFT_LEG: return 0x12a3a8;
    case PART_RIGHT_LEG: return 0xf08a0c;
  }
  return 0x000000;
}


void put_u32_be(std::string& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

void png_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32_be(out, static_cast<uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  put_u32_be(out, static_cast<uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

// What the strip draws: world positions (Z up, metres), a tree and colours per bone.
struct Figure {
  int frames = 0;
  int joints = 0;
  const std::vector<Vec3>* positions = nullptr;  // frames * joints
  std::vector<int> parents;
  std::vector<unsigned> bone_colour;  // per child joint
  std::vector<bool> hidden;           // joints left out of drawing and fitting (empty: none)
  int root = 0;                       // cells are centred on this joint
  int head = -1;                      // drawn as a ring when >= 0
  double head_radius = 0.1;           // metres
  double fps = 0;
  const Vec3& at(int t, int j) const { return (*positions)[static_cast<size_t>(t) * joints + j]; }
  bool shown(int j) const { return hidden.empty() || !hidden[j]; }
};

struct View {
  const char* label;
  int horizontal;  // world axis shown left -> right
  int depth;       // world axis pointing away from the viewer
};

void draw_strip(const Figure& fig, const std::string& path, const StripParams& p) {
  check(fig.frames > 0, "write_png_strip: motion has no frames ('" + path + "')");
  check(p.frames >= 1 && p.frames <= 200, "write_png_strip: frames must be in 1..200, got " + std::to_string(p.frames));
  check(p.cell >= 48 && p.cell <= 2048, "write_png_strip: cell must be in 48..2048 pixels, got " + std::to_string(p.cell));
  check(p.front || p.side, "write_png_strip: at least one of front/side views is needed");
  for (const Vec3& v : *fig.positions)
    check(v.allFinite(), "write_png_strip: non-finite joint position ('" + path + "')");

  std::vector<View> views;
  if (p.front) views.push_back({"FRONT X>", 0, 1});  // looking along +Y: x right, z up
  if (p.side) views.push_back({"SIDE Y>", 1, 0});    // looking along -X: y right, z up (depth = -x)
  std::vector<int> picked = p.frame_indices;
  if (picked.empty()) {
    const int count = std::min(p.frames, fig.frames);
    for (int i = 0; i < count; ++i)
      picked.push_back(count == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(i) * (fig.frames - 1) / (count - 1))));
  }
  check(picked.size() <= 200, "write_png_strip: at most 200 frames");
  for (int t : picked)
    check(t >= 0 && t < fig.frames, "write_png_strip: frame index " + std::to_string(t) + " out of range");
  check(p.cell_labels.empty() || p.cell_labels.size() == picked.size(),
        "write_png_strip: cell_labels needs one label per cell");
  const int n = static_cast<int>(picked.size());
  int tracks = 0;
  for (const auto& b : p.bars) {
    check(b.track >= 0 && b.track < 32 && std::isfinite(b.start) && std::isfinite(b.end) && b.end > b.start,
          "write_png_strip: bad timeline bar '" + b.label + "'");
    tracks = std::max(tracks, b.track + 1);
  }
  const int bar_h = 18, timeline_h = tracks ? 20 + tracks * bar_h : 0;

  // One scale for every cell: body extent around the root (horizontal) and floor..top (vertical).
  double top = 0.0, bottom = 0.0, half_width = 0.3;
  for (int t = 0; t < fig.frames; ++t) {
    const Vec3& r = fig.at(t, fig.root);
    for (int j = 0; j < fig.joints; ++j) {
      if (!fig.shown(j)) continue;
      const Vec3& v = fig.at(t, j);
      top = std::max(top, v.z() + (j == fig.head ? fig.head_radius : 0.0));
      bottom = std::min(bottom, v.z());
      half_width = std::max({half_width, std::abs(v.x() - r.x()), std::abs(v.y() - r.y())});
    }
  }
  const int band = 18;                   // header band
  const int label_space = 14;            // frame number at the top of each cell
  const int margin = std::max(4, p.cell / 20);
  const double usable_h = p.cell - label_space - 2.0 * margin;
  const double scale = std::min(usable_h / std::max(top - bottom, 0.5), (p.cell / 2.0 - margin) / half_width);
  check(std::isfinite(scale) && scale > 1e-3,
        "write_png_strip: motion too large to draw (joints over a kilometre from the root) ('" + path + "')");
  const int width = n * p.cell;
  const int height = band + static_cast<int>(views.size()) * p.cell + timeline_h;
  check(static_cast<long long>(width) * height <= 64LL * 1024 * 1024, "write_png_strip: image too large");
  RgbImage cv(width, height);

  const unsigned ink = 0x202020, grey = 0x9a9a9a, faint = 0xcfcfcf, grid = 0xe6e6e6;
  cv.rect(0, 0, width, band, 0xf0f0f0);
  if (!p.title.empty()) cv.text(4, 4, p.title, ink);
  char info[96];
  std::snprintf(info, sizeof info, "%d FRAMES  %.4g FPS  %.2f S", fig.frames, fig.fps, fig.fps > 0 ? fig.frames / fig.fps : 0.0);
  cv.text(width - RgbImage::text_width(info) - 4, 4, info, grey);

  const double thickness = std::max(2.0, p.cell / 60.0);
  for (size_t vi = 0; vi < views.size(); ++vi) {
    const View& view = views[vi];
    const int y0 = band + static_cast<int>(vi) * p.cell;
    const double floor_y = y0 + p.cell - margin + bottom * scale;  // pixel row of z = 0
    for (int c = 0; c < n; ++c) {
      const int t = picked[c];
      const int x0 = c * p.cell;
      const double centre = fig.at(t, fig.root)[view.horizontal];
      auto px = [&](const Vec3& v) { return x0 + p.cell / 2.0 + (v[view.horizontal] - centre) * scale; };
      auto py = [&](const Vec3& v) { return floor_y - v.z() * scale; };
      // Cell frame, floor line, ticks at world multiples of 0.5 m.
      cv.rect(x0, y0, x0 + 1, y0 + p.cell, grid);
      cv.rect(x0, y0 + p.cell - 1, x0 + p.cell, y0 + p.cell, grid);
      cv.rect(x0 + 2, static_cast<int>(floor_y), x0 + p.cell - 2, static_cast<int>(floor_y) + 1, grey);
      const double world_left = centre - (p.cell / 2.0) / scale, world_right = centre + (p.cell / 2.0) / scale;
      double spacing = 0.5;  // coarser for huge motions, so ticks stay a few pixels apart
      while ((world_right - world_left) / spacing > p.cell / 4.0) spacing *= 10;
      const double first_tick = std::ceil(world_left / spacing);
      const int ticks = static_cast<int>(std::min(1000.0, std::floor((world_right - world_left) / spacing) + 1));
      for (int k = 0; k < ticks; ++k) {
        const double w = (first_tick + k) * spacing;
        const int x = static_cast<int>(std::lround(x0 + p.cell / 2.0 + (w - centre) * scale));
        if (x > x0 + 2 && x < x0 + p.cell - 2) cv.rect(x, static_cast<int>(floor_y), x + 1, static_cast<int>(floor_y) + 5, grey);
      }
      // The root's path over the whole motion, clipped to the cell.
      for (int s = 0; s < fig.frames; ++s) {
        const Vec3& r = fig.at(s, fig.root);
        const double x = px(r), y = py(r);
        if (x > x0 + 1 && x < x0 + p.cell - 1 && y > y0 + label_space && y < y0 + p.cell - 1) cv.put(static_cast<int>(x), static_cast<int>(y), faint);
      }
      // Bones, farthest first so near limbs are drawn on top.
      std::vector<int> bones;
      for (int j = 0; j < fig.joints; ++j)
        if (fig.parents[j] >= 0 && fig.shown(j) && fig.shown(fig.parents[j])) bones.push_back(j);
      const double depth_sign = view.depth == 1 ? 1.0 : -1.0;  // front: +y is away; side: -x is away
      auto depth = [&](int j) { return depth_sign * (fig.at(t, j)[view.depth] + fig.at(t, fig.parents[j])[view.depth]); };
      std::stable_sort(bones.begin(), bones.end(), [&](int a, int b) { return depth(a) > depth(b); });
      for (int j : bones) {
        const Vec3& a = fig.at(t, fig.parents[j]);
        const Vec3& b = fig.at(t, j);
        cv.line(px(a), py(a), px(b), py(b), thickness, fig.bone_colour[j]);
      }
      for (int j = 0; j < fig.joints; ++j)
        if (fig.shown(j)) cv.disc(px(fig.at(t, j)), py(fig.at(t, j)), thickness * 0.7, ink);
      if (fig.head >= 0) {
        const Vec3& h = fig.at(t, fig.head);
        cv.ring(px(h), py(h), fig.head_radius * scale, thickness, part_colour(PART_TORSO));
      }
      // Labels last so the figure never hides them.
      const std::string number = p.cell_labels.empty() ? std::to_string(t) : p.cell_labels[c];
      cv.text(x0 + p.cell - RgbImage::text_width(number) - 3, y0 + 3, number, ink);
      if (c == 0) cv.text(x0 + 4, y0 + 3, view.label, grey);
    }
  }
  if (tracks) {  // time axis over the strip's width: bars per track, a tick per cell's frame
    const int y0 = band + static_cast<int>(views.size()) * p.cell;
    const double seconds = fig.frames / fig.fps;
    auto tx = [&](double s) { return 2 + (width - 4) * s / seconds; };
    cv.rect(0, y0, width, y0 + timeline_h, 0xf7f7f7);
    const unsigned colours[] = {0x4e79a7, 0xf28e2b, 0x59a14f, 0xe15759, 0x76b7b2, 0xb07aa1};
    for (size_t i = 0; i < p.bars.size(); ++i) {
      const auto& b = p.bars[i];
      const int by = y0 + 4 + b.track * bar_h;
      const int x0 = static_cast<int>(tx(std::max(0.0, b.start))), x1 = static_cast<int>(tx(std::min(seconds, b.end)));
      cv.rect(x0, by, std::max(x0 + 1, x1), by + bar_h - 4, colours[i % 6]);
      std::string label = b.label;  // the raster font has capitals only
      for (char& ch : label) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      if (RgbImage::text_width(label) > x1 - x0 - 4) label.resize(std::max(0, (x1 - x0 - 4) / 8));
      cv.text(x0 + 3, by + 2, label, 0xffffff);
    }
    const int axis = y0 + timeline_h - 12;
    cv.rect(0, axis, width, axis + 1, grey);
    for (int s = 0; s <= static_cast<int>(seconds); ++s) {
      cv.rect(static_cast<int>(tx(s)), axis, static_cast<int>(tx(s)) + 1, axis + 4, ink);
      const std::string label = std::to_string(s);
      if (s < seconds) cv.text(static_cast<int>(tx(s)) + 2, axis + 2, label, grey, 1);
    }
    for (int c = 0; c < n; ++c) {  // where each cell's frame lies
      const int x = static_cast<int>(tx(picked[c] / fig.fps));
      cv.rect(x, y0, x + 1, axis, 0x202020);
    }
  }
  cv.write_png(path);
}

// Source skeletons have arbitrary names: guess the side and limb from common conventions
// (ASF lfemur/rhumerus, BVH UpperArm_L, CC_Base_L_Thigh, LeftArm, mixamorig:RightLeg).
BodyPart guess_part(const std::string& raw) {
  std::string n;
  for (char c : raw) n.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  const bool leg = has("femur") || has("tibia") || has("foot") || has("toe") || has("hip") || has("leg") ||
                   has("thigh") || has("calf") || has("knee") || has("ankle") || has("shin");
  const bool arm = has("humerus") || has("radius") || has("wrist") || has("hand") || has("finger") || has("thumb") ||
                   has("clavicle") || has("arm") || has("shoulder") || has("elbow") || has("collar");
  if (!leg && !arm) return PART_TORSO;
  auto starts = [&](const std::string& pre) { return n.compare(0, pre.size(), pre) == 0; };
  auto ends = [&](const std::string& suf) { return n.size() >= suf.size() && n.compare(n.size() - suf.size(), suf.size(), suf) == 0; };
  // ASF names put a bare side letter before the limb word: lfemur, rhumerus.
  auto asf_side = [&](char side) {
    if (n.empty() || n[0] != side) return false;
    for (const char* w : {"femur", "tibia", "foot", "toes", "hipjoint", "humerus", "radius", "wrist", "hand", "fingers",
                          "thumb", "clavicle"})
      if (n.compare(1, std::string(w).size(), w) == 0) return true;
    return false;
  };
  auto side = [&](char c, const char* word) {
    const std::string x(1, c);
    return has(word) || has(("_" + x + "_").c_str()) || ends("_" + x) || ends("." + x) || starts(x + "_") ||
           starts(x + ".") || asf_side(c);
  };
  const bool left = side('l', "left"), right = side('r', "right");
  if (left == right) return PART_TORSO;  // a hip or "lowerback"-like central bone
  if (leg) return left ? PART_LEFT_LEG : PART_RIGHT_LEG;
  return left ? PART_LEFT_ARM : PART_RIGHT_ARM;
}

}  // namespace

void write_png_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  check(width > 0 && height > 0 && width <= 65535 && height <= 65535,
        "write_png_rgb: bad size " + std::to_string(width) + "x" + std::to_string(height));
  check(rgb.size() == static_cast<size_t>(width) * height * 3,
        "write_png_rgb: expected " + std::to_string(static_cast<size_t>(width) * height * 3) + " bytes, got " +
            std::to_string(rgb.size()));
  std::string raw;
  raw.reserve(static_cast<size_t>(height) * (width * 3 + 1));
  for (int y = 0; y < height; ++y) {
    raw.push_back('\0');  // filter: none
    raw.append(reinterpret_cast<const char*>(&rgb[static_cast<size_t>(y) * width * 3]), static_cast<size_t>(width) * 3);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&packed[0]), &packed_size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw Error("write_png_rgb: zlib compression failed for '" + path + "'");
  packed.resize(packed_size);

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32_be(ihdr, static_cast<uint32_t>(width));
  put_u32_be(ihdr, static_cast<uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, adaptive filters, no interlace
  png_chunk(png, "IHDR", ihdr);
  png_chunk(png, "IDAT", packed);
  png_chunk(png, "IEND", "");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("write_png_rgb: cannot write '" + path + "'");
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!out) throw Error("write_png_rgb: write failed for '" + path + "'");
}

RgbImage::RgbImage(int width, int height, unsigned background) : width_(width), height_(height) {
  check(width > 0 && height > 0 && static_cast<long long>(width) * height <= 64LL * 1024 * 1024,
        "RgbImage: bad size " + std::to_string(width) + "x" + std::to_string(height));
  rgb_.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = static_cast<unsigned char>(background >> 16);
    rgb_[i + 1] = static_cast<unsigned char>(background >> 8);
    rgb_[i + 2] = static_cast<unsigned char>(background);
  }
}

void RgbImage::put(int x, int y, unsigned colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  unsigned char* p = &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
  p[0] = static_cast<unsigned char>(colour >> 16);
  p[1] = static_cast<unsigned char>(colour >> 8);
  p[2] = static_cast<unsigned char>(colour);
}

void RgbImage::rect(int x0, int y0, int x1, int y1, unsigned colour) {
  for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) put(x, y, colour);
}

void RgbImage::disc(double cx, double cy, double r, unsigned colour) {
  const int x0 = static_cast<int>(std::floor(cx - r)), x1 = static_cast<int>(std::ceil(cx + r));
  const int y0 = static_cast<int>(std::floor(cy - r)), y1 = static_cast<int>(std::ceil(cy + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) put(x, y, colour);
}

void RgbImage::ring(double cx, double cy, double r, double thickness, unsigned colour) {
  const double ro = r + thickness / 2, ri = std::max(0.0, r - thickness / 2);
  const int x0 = static_cast<int>(std::floor(cx - ro)), x1 = static_cast<int>(std::ceil(cx + ro));
  const int y0 = static_cast<int>(std::floor(cy - ro)), y1 = static_cast<int>(std::ceil(cy + ro));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (d2 <= ro * ro && d2 >= ri * ri) put(x, y, colour);
    }
}

// Thick segment: discs stamped every half pixel (radius = thickness / 2).
void RgbImage::line(double x0, double y0, double x1, double y1, double thickness, unsigned colour) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  if (!(len <= 50000)) return;  // off-canvas garbage (or NaN): nothing sensible to draw
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    disc(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, thickness / 2, colour);
  }
}

int RgbImage::text(int x, int y, const std::string& s, unsigned colour, int scale) {
  int cx = x;
  for (char ch : s) {
    const Glyph& g = glyph_for(ch);
    for (int r = 0; r < 5; ++r)
      for (int k = 0; k < 3; ++k)
        if (g.rows[r][k] == '#') rect(cx + k * scale, y + r * scale, cx + (k + 1) * scale, y + (r + 1) * scale, colour);
    cx += 4 * scale;
  }
  return cx - x;
}

void write_png_strip(const Motion& m, const std::string& path, const StripParams& params) {
  m.validate("write_png_strip('" + path + "')");
  const std::vector<Vec3> positions = forward_kinematics(m, kNumBodyJoints);
  Figure fig;
  fig.frames = m.frames();
  fig.joints = kNumBodyJoints;
  fig.positions = &positions;
  fig.fps = m.fps;
  const auto& parents = smpl_parents();
  fig.parents.assign(parents.begin(), parents.begin() + kNumBodyJoints);
  if (!params.joint_colours.empty()) {
    check(params.joint_colours.size() == static_cast<size_t>(kNumBodyJoints),
          "write_png_strip: joint_colours needs 22 entries, got " + std::to_string(params.joint_colours.size()));
    fig.bone_colour = params.joint_colours;
  } else {
    for (int j = 0; j < kNumBodyJoints; ++j) fig.bone_colour.push_back(part_colour(joint_part(j)));
  }
  fig.root = SMPL_PELVIS;
  fig.head = SMPL_HEAD;
  fig.head_radius = 0.1;
  draw_strip(fig, path, params);
}

void write_png_strip_source(const SourceMotion& m, const std::string& path, const StripParams& params) {
  const size_t J = m.skeleton.names.size();
  check(J > 0 && m.skeleton.parents.size() == J, "write_png_strip_source: bad skeleton ('" + m.path + "')");
  check(m.frames > 0 && m.positions.size() == J * static_cast<size_t>(m.frames),
        "write_png_strip_source: positions do not match frames x joints ('" + m.path + "')");
  // Source motions are Y up; the strip's world is Z up: (x, y, z) -> (x, -z, y).
  std::vector<Vec3> positions(m.positions.size());
  for (size_t k = 0; k < positions.size(); ++k) positions[k] = Vec3(m.positions[k].x(), -m.positions[k].z(), m.positions[k].y());
  Figure fig;
  fig.frames = m.frames;
  fig.joints = static_cast<int>(J);
  fig.positions = &positions;
  fig.fps = m.fps;
  fig.parents = m.skeleton.parents;
  for (int p : fig.parents) check(p < static_cast<int>(J), "write_png_strip_source: parent index out of range");
  if (!params.joint_colours.empty()) {
    check(params.joint_colours.size() == J, "write_png_strip_source: joint_colours needs " + std::to_string(J) + " entries");
    fig.bone_colour = params.joint_colours;
  } else {
    for (size_t j = 0; j < J; ++j) fig.bone_colour.push_back(part_colour(guess_part(m.skeleton.names[j])));
  }
  // Centre on the first root; a root that never moves while its child carries the motion
  // (Bandai-Namco's joint_Root above Hips) is hidden and its first child used instead.
  fig.root = 0;
  for (size_t j = 0; j < J; ++j)
    if (m.skeleton.parents[j] < 0) { fig.root = static_cast<int>(j); break; }
  fig.hidden.assign(J, false);
  bool still = m.frames > 1;
  for (int t = 1; t < m.frames && still; ++t) still = (m.at(t, fig.root) - m.at(0, fig.root)).norm() < 1e-9;
  for (size_t j = 0; j < J && still; ++j)
    if (m.skeleton.parents[j] == fig.root) {
      fig.hidden[fig.root] = true;
      fig.root = static_cast<int>(j);
      break;
    }
  draw_strip(fig, path, params);
}

}  // namespace sinc
