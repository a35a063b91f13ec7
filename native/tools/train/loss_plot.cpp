#include "loss_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "sinc/error.h"
#include "sinc/render.h"

namespace sinc_tools {

namespace {
// Number after `"key":` in a JSON line (our own log format), NaN when absent.
double json_number(const std::string& line, const std::string& key, size_t from = 0) {
  auto k = line.find("\"" + key + "\":", from);
  if (k == std::string::npos) return NAN;
  return std::atof(line.c_str() + k + key.size() + 3);
}

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// A step spacing of 1, 2 or 5 x 10^k giving about `target` ticks over [0, span].
double nice_spacing(double span, int target) {
  const double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) return m * mag;
  return 10 * mag;
}
}  // namespace

void write_loss_curve(const std::string& jsonl_path, const std::string& png_path) {
  std::ifstream f(jsonl_path);
  if (!f) throw sinc::Error(jsonl_path + ": cannot open training log");
  std::vector<std::pair<double, double>> train, val;
  std::string line;
  while (std::getline(f, line)) {
    if (line.find("\"type\":\"step\"") != std::string::npos) {
      double s = json_number(line, "step"), l = json_number(line, "total", line.find("\"loss\""));
      if (std::isfinite(s) && std::isfinite(l) && l > 0) train.emplace_back(s, l);
    } else if (line.find("\"type\":\"epoch\"") != std::string::npos) {
      auto v = line.find("\"val\"");
      if (v == std::string::npos) continue;
      double s = json_number(line, "step"), l = json_number(line, "total", v);
      if (std::isfinite(s) && std::isfinite(l) && l > 0) val.emplace_back(s, l);
    }
  }
  const int W = 900, H = 500, L = 60, R = 20, T = 30, B = 40;
  const unsigned ink = 0x202020, grey = 0x707070, train_raw = 0xA8C4EC, train_avg = 0x1F4FA0, val_colour = 0xD03030;
  sinc::RgbImage img(W, H);
  img.text(L, 8, "TOTAL LOSS, LOG SCALE", ink);
  if (train.empty()) {
    img.text(L + 20, H / 2, "NO LOGGED STEPS YET", grey);
    img.write_png(png_path);
    return;
  }
  double xmax = 1, ymin = 1e30, ymax = -1e30;
  for (auto* series : {&train, &val})
    for (auto [x, y] : *series) { xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y); }
  double lo = std::floor(std::log10(ymin)), hi = std::ceil(std::log10(ymax));
  if (hi <= lo) hi = lo + 1;
  auto X = [&](double x) { return L + (W - L - R) * x / xmax; };
  auto Y = [&](double y) { return T + (H - T - B) * (hi - std::log10(y)) / (hi - lo); };
  // Horizontal grid at 1, 2, 5 x 10^k (darker at powers of ten), labelled on the left.
  for (double e = lo; e <= hi; e += 1)
    for (double m : {1.0, 2.0, 5.0}) {
      const double y = m * std::pow(10.0, e);
      if (std::log10(y) > hi + 1e-9) break;
      img.line(L, Y(y), W - R, Y(y), 1, m == 1.0 ? 0xB0B0B0 : 0xE4E4E4);
      const std::string label = short_number(y);
      img.text(L - 6 - sinc::RgbImage::text_width(label), static_cast<int>(Y(y)) - 5, label, grey);
    }
  // Step ticks along the bottom.
  const double spacing = nice_spacing(xmax, 8);
  for (double s = 0; s <= xmax + 1e-9; s += spacing) {
    img.line(X(s), H - B, X(s), H - B + 4, 1, ink);
    const std::string label = short_number(s);
    img.text(static_cast<int>(X(s)) - sinc::RgbImage::text_width(label) / 2, H - B + 8, label, grey);
  }
  img.text(W - R - sinc::RgbImage::text_width("STEP"), H - 12, "STEP", ink);
  img.line(L, T, L, H - B, 1, ink);
  img.line(L, H - B, W - R, H - B, 1, ink);
  for (size_t i = 1; i < train.size(); ++i)
    img.line(X(train[i - 1].first), Y(train[i - 1].second), X(train[i].first), Y(train[i].second), 1, train_raw);
  // Exponential moving average over logged steps (batches differ in crop length, so raw is noisy).
  double ema = train[0].second, prev_x = train[0].first, prev_y = ema;
  for (size_t i = 1; i < train.size(); ++i) {
    ema = 0.9 * ema + 0.1 * train[i].second;
    img.line(X(prev_x), Y(prev_y), X(train[i].first), Y(ema), 2.5, train_avg);
    prev_x = train[i].first;
    prev_y = ema;
  }
  for (size_t i = 0; i < val.size(); ++i) {
    img.disc(X(val[i].first), Y(val[i].second), 3.5, val_colour);
    if (i) img.line(X(val[i - 1].first), Y(val[i - 1].second), X(val[i].first), Y(val[i].second), 2.5, val_colour);
  }
  // Legend, top right.
  int x = W - R - 330;
  img.line(x, 14, x + 20, 14, 1, train_raw);
  x += 24 + img.text(x + 24, 10, "TRAIN", ink);
  img.line(x + 12, 14, x + 32, 14, 2.5, train_avg);
  x += 36 + img.text(x + 36, 10, "TRAIN AVG", ink);
  img.line(x + 12, 14, x + 32, 14, 2.5, val_colour);
  img.text(x + 36, 10, "VAL / EPOCH", ink);
  img.write_png(png_path);
}

}  // namespace sinc_tools
