#include "loss_plot.h"

#include <algorithm>
#include <cmath>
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

struct Canvas {
  int w, h;
  std::vector<unsigned char> rgb;
  Canvas(int w_, int h_) : w(w_), h(h_), rgb(static_cast<size_t>(w_) * h_ * 3, 255) {}
  void dot(int x, int y, unsigned c, int r = 1) {
    for (int dy = -r + 1; dy < r; ++dy)
      for (int dx = -r + 1; dx < r; ++dx) {
        int px = x + dx, py = y + dy;
        if (px < 0 || py < 0 || px >= w || py >= h) continue;
        unsigned char* p = &rgb[(static_cast<size_t>(py) * w + px) * 3];
        p[0] = (c >> 16) & 255; p[1] = (c >> 8) & 255; p[2] = c & 255;
      }
  }
  void line(double x0, double y0, double x1, double y1, unsigned c, int r = 1) {
    int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      double t = static_cast<double>(i) / n;
      dot(static_cast<int>(std::lround(x0 + t * (x1 - x0))), static_cast<int>(std::lround(y0 + t * (y1 - y0))), c, r);
    }
  }
};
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
  const int W = 900, H = 500, L = 60, R = 20, T = 20, B = 40;
  Canvas c(W, H);
  if (train.empty()) { sinc::write_png_rgb(png_path, W, H, c.rgb); return; }
  double xmax = 1, ymin = 1e30, ymax = -1e30;
  for (auto* series : {&train, &val})
    for (auto [x, y] : *series) { xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y); }
  double lo = std::floor(std::log10(ymin)), hi = std::ceil(std::log10(ymax));
  if (hi <= lo) hi = lo + 1;
  auto X = [&](double x) { return L + (W - L - R) * x / xmax; };
  auto Y = [&](double y) { return T + (H - T - B) * (hi - std::log10(y)) / (hi - lo); };
  for (double e = lo; e <= hi; e += 1)
    for (double m : {1.0, 2.0, 5.0}) {
      double y = m * std::pow(10.0, e);
      if (std::log10(y) > hi) break;
      c.line(L, Y(y), W - R, Y(y), m == 1.0 ? 0xB0B0B0 : 0xE4E4E4);
    }
  c.line(L, T, L, H - B, 0x000000);
  c.line(L, H - B, W - R, H - B, 0x000000);
  for (size_t i = 1; i < train.size(); ++i)
    c.line(X(train[i - 1].first), Y(train[i - 1].second), X(train[i].first), Y(train[i].second), 0xA8C4EC);
  // Exponential moving average over logged steps (batches differ in crop length, so raw is noisy).
  double ema = train[0].second, prev_x = train[0].first, prev_y = ema;
  for (size_t i = 1; i < train.size(); ++i) {
    ema = 0.9 * ema + 0.1 * train[i].second;
    c.line(X(prev_x), Y(prev_y), X(train[i].first), Y(ema), 0x1F4FA0, 2);
    prev_x = train[i].first;
    prev_y = ema;
  }
  for (size_t i = 0; i < val.size(); ++i) {
    c.dot(static_cast<int>(X(val[i].first)), static_cast<int>(Y(val[i].second)), 0xD03030, 4);
    if (i) c.line(X(val[i - 1].first), Y(val[i - 1].second), X(val[i].first), Y(val[i].second), 0xD03030, 2);
  }
  sinc::write_png_rgb(png_path, W, H, c.rgb);
}

}  // namespace sinc_tools
