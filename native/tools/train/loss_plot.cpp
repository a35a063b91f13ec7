#include "loss_plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/render.h"

namespace sinc_tools {

namespace {
// A number at a path of keys in a parsed log line, NaN when absent or not a number.
double number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return NAN;
    at = &(*at)[key];
  }
  return at->is_number() ? at->get<double>() : NAN;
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

namespace {
struct Series {
  std::vector<std::pair<double, double>> points;
  unsigned colour;
  double width;
  bool dots;
  const char* label;
};

// One chart of `series` over steps [0, xmax] in the image band [top, top + height): a log
// scale with grid lines at 1, 2, 5 x 10^k, or a linear one from 0 with "nice" ticks.
void draw_panel(sinc::RgbImage& img, int top, int height, double xmax, const std::vector<Series>& series,
                bool log_scale, const std::string& title, const std::string& x_label = "STEP") {
  const int W = img.width(), L = 60, R = 20, T = top + 30, B = top + height - 40;
  const unsigned ink = 0x202020, grey = 0x707070;
  img.text(L, top + 8, title, ink);
  double ymin = 1e30, ymax = -1e30;
  for (const auto& s : series)
    for (auto [x, y] : s.points) { ymin = std::min(ymin, y); ymax = std::max(ymax, y); }
  if (ymin > ymax) { img.text(L + 20, (T + B) / 2, "NOTHING LOGGED YET", grey); return; }
  double lo, hi;
  if (log_scale) {
    lo = std::floor(std::log10(ymin));
    hi = std::ceil(std::log10(ymax));
    if (hi <= lo) hi = lo + 1;
  } else {
    lo = 0;
    hi = std::max(1e-9, ymax) * 1.1;
  }
  auto X = [&](double x) { return L + (W - L - R) * x / xmax; };
  auto Y = [&](double y) {
    const double v = log_scale ? std::log10(std::max(y, 1e-30)) : y;
    return T + (B - T) * (hi - v) / (hi - lo);
  };
  auto hline = [&](double y, unsigned colour) {
    img.line(L, Y(y), W - R, Y(y), 1, colour);
    const std::string label = short_number(y);
    img.text(L - 6 - sinc::RgbImage::text_width(label), static_cast<int>(Y(y)) - 5, label, grey);
  };
  if (log_scale) {
    for (double e = lo; e <= hi; e += 1)
      for (double m : {1.0, 2.0, 5.0}) {
        const double y = m * std::pow(10.0, e);
        if (std::log10(y) > hi + 1e-9) break;
        hline(y, m == 1.0 ? 0xB0B0B0 : 0xE4E4E4);
      }
  } else {
    const double step = nice_spacing(hi, 5);
    for (double y = 0; y <= hi + 1e-9; y += step) hline(y, 0xD8D8D8);
  }
  const double spacing = nice_spacing(xmax, 8);
  for (double st = 0; st <= xmax + 1e-9; st += spacing) {
    img.line(X(st), B, X(st), B + 4, 1, ink);
    const std::string label = short_number(st);
    img.text(static_cast<int>(X(st)) - sinc::RgbImage::text_width(label) / 2, B + 8, label, grey);
  }
  img.text(W - R - sinc::RgbImage::text_width(x_label), B + 28, x_label, ink);
  img.line(L, T, L, B, 1, ink);
  img.line(L, B, W - R, B, 1, ink);
  for (const auto& s : series) {
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (s.dots) img.disc(X(s.points[i].first), Y(s.points[i].second), 3.5, s.colour);
      if (i) img.line(X(s.points[i - 1].first), Y(s.points[i - 1].second), X(s.points[i].first),
                      Y(s.points[i].second), s.width, s.colour);
    }
  }
  int x = W - R - 60;  // legend, right to left along the title line
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    x -= sinc::RgbImage::text_width(it->label) + 36;
    img.line(x, top + 14, x + 20, top + 14, 2.5, it->colour);
    img.text(x + 24, top + 10, it->label, ink);
  }
}

// Exponential moving average (batches differ in crop length, so the raw loss is noisy).
std::vector<std::pair<double, double>> smoothed(const std::vector<std::pair<double, double>>& v) {
  std::vector<std::pair<double, double>> out;
  double ema = v.empty() ? 0 : v[0].second;
  for (const auto& [x, y] : v) {
    ema = 0.9 * ema + 0.1 * y;
    out.emplace_back(x, ema);
  }
  return out;
}
}  // namespace

namespace {
// The series of one train.jsonl: training loss per logged step (with the run's elapsed seconds),
// validation loss per epoch, the health lines' thigh swings.
struct RunLog {
  std::vector<std::pair<double, double>> train, train_by_time, val, swing_real, swing_recon, swing_text;
};

RunLog read_run_log(const std::string& jsonl_path) {
  std::ifstream f(jsonl_path);
  if (!f) throw sinc::Error(jsonl_path + ": cannot open training log");
  RunLog run;
  std::string line;
  while (std::getline(f, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) continue;  // a torn last line
    const double s = number_at(j, {"step"});
    if (!std::isfinite(s)) continue;
    const std::string type = j["type"].get<std::string>();
    if (type == "step") {
      const double l = number_at(j, {"loss", "total"}), t = number_at(j, {"elapsed_s"});
      if (std::isfinite(l) && l > 0) {
        run.train.emplace_back(s, l);
        if (std::isfinite(t)) run.train_by_time.emplace_back(t, l);
      }
    } else if (type == "epoch") {
      const double l = number_at(j, {"val", "total"});
      if (std::isfinite(l) && l > 0) run.val.emplace_back(s, l);
    } else if (type == "health") {
      auto add = [&](std::vector<std::pair<double, double>>& to, double v) {
        if (std::isfinite(v)) to.emplace_back(s, v);
      };
      add(run.swing_real, number_at(j, {"real", "thigh_swing_deg"}));
      add(run.swing_recon, number_at(j, {"reconstructed", "thigh_swing_deg"}));
      add(run.swing_text, number_at(j, {"text", "walk forward", "thigh_swing_deg"}));
    }
  }
  return run;
}

double largest_x(std::initializer_list<const std::vector<std::pair<double, double>>*> series) {
  double xmax = 1;
  for (auto* v : series)
    for (auto [x, y] : *v) xmax = std::max(xmax, x);
  return xmax;
}
}  // namespace

void write_loss_comparison(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& png_path) {
  static const unsigned colours[] = {0x1F4FA0, 0xD03030, 0x2E8B3A, 0x9A4FB0};
  std::vector<RunLog> logs;
  std::vector<std::string> labels;  // the chart's font has capitals only
  for (const auto& [label, path] : runs) {
    logs.push_back(read_run_log(path));
    labels.push_back(label);
    for (char& ch : labels.back()) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  }
  std::vector<Series> by_step, by_time;
  double steps = 1, seconds = 1;
  for (size_t i = 0; i < runs.size(); ++i) {
    const unsigned c = colours[i % 4];
    by_step.push_back({smoothed(logs[i].train), c, 2.5 - i * 0.8, false, labels[i].c_str()});
    by_time.push_back({smoothed(logs[i].train_by_time), c, 2.5, false, labels[i].c_str()});
    steps = std::max(steps, largest_x({&logs[i].train}));
    seconds = std::max(seconds, largest_x({&logs[i].train_by_time}));
  }
  sinc::RgbImage img(900, 900);
  draw_panel(img, 0, 450, steps, by_step, true, "TRAINING LOSS (MOVING AVERAGE) BY STEP");
  draw_panel(img, 450, 450, seconds, by_time, true, "... BY WALL-CLOCK TIME", "SECONDS");
  img.write_png(png_path);
}

void write_loss_curve(const std::string& jsonl_path, const std::string& png_path) {
  const RunLog run = read_run_log(jsonl_path);
  const auto& [train, train_by_time, val, swing_real, swing_recon, swing_text] = run;
  (void)train_by_time;
  const int W = 900, H = 860;
  sinc::RgbImage img(W, H);
  const double xmax = largest_x({&train, &val, &swing_text});
  draw_panel(img, 0, 500, xmax,
             {{train, 0xA8C4EC, 1, false, "TRAIN"}, {smoothed(train), 0x1F4FA0, 2.5, false, "TRAIN AVG"},
              {val, 0xD03030, 2.5, true, "VAL / EPOCH"}},
             true, "TOTAL LOSS, LOG SCALE");
  draw_panel(img, 500, 360, xmax,
             {{swing_real, 0x909090, 1.5, false, "REAL PROBE CROPS"},
              {swing_recon, 0x1F4FA0, 2.5, true, "RECONSTRUCTED"},
              {swing_text, 0xD03030, 2.5, true, "TEXT WALK FORWARD"}},
             false, "GAIT HEALTH: THIGH SWING, DEGREES");
  img.write_png(png_path);
}

}  // namespace sinc_tools
