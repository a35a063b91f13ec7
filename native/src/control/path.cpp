// Root warping onto a ground path or waypoints (sinc/control.h): the baseline of issue "Control".
#include "sinc/control.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "sinc/error.h"

namespace sinc {
namespace {

constexpr double kTangentReach = 0.25;      // m either side: a corner's direction turns over 0.5 m
constexpr double kTrackSmoothSeconds = 0.5; // s either side: the gait's sway is not the track
constexpr double kTurnSmoothSeconds = 0.25; // s either side of each frame's turn
constexpr double kStillTrack = 0.05;        // m: a motion that travels less is carried along

std::string point_text(size_t i) { return "point " + std::to_string(i); }

// A polyline with arc-length lookup.
struct Polyline {
  std::vector<Vec2> p;
  std::vector<double> s;  // cumulative length at each point
  explicit Polyline(const std::vector<Vec2>& points) : p(points), s(points.size(), 0.0) {
    for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  double length() const { return s.back(); }
  Vec2 at(double u) const {  // the segment a -> b holding arc length u (s[0] = 0 <= u)
    u = std::clamp(u, 0.0, length());
    const size_t b = std::min<size_t>(std::upper_bound(s.begin(), s.end(), u) - s.begin(), p.size() - 1), a = b - 1;
    const double seg = s[b] - s[a];
    return p[a] + (seg > 1e-12 ? (u - s[a]) / seg : 0.0) * (p[b] - p[a]);
  }
  double heading(double u) const {  // direction of travel at u, averaged over kTangentReach
    const double h = std::min(kTangentReach, 0.5 * length());
    const double lo = std::clamp(u - h, 0.0, length() - 2 * h), hi = lo + 2 * h;
    const Vec2 d = at(hi) - at(lo);
    return std::atan2(d.y(), d.x());
  }
  double distance(const Vec2& q) const {
    double best = 1e300;
    for (size_t i = 1; i < p.size(); ++i) {
      const Vec2 d = p[i] - p[i - 1];
      const double f = std::clamp((q - p[i - 1]).dot(d) / std::max(1e-12, d.squaredNorm()), 0.0, 1.0);
      best = std::min(best, (q - (p[i - 1] + f * d)).norm());
    }
    return best;
  }
};

// A centred moving average whose window shrinks at the ends (so the ends stay where they are:
// the clip starts on the path's first point and ends on its last).
template <typename T>
std::vector<T> moving_average(const std::vector<T>& x, int half) {
  std::vector<T> out(x.size());
  const int n = static_cast<int>(x.size());
  for (int t = 0; t < n; ++t) {
    const int h = std::min({half, t, n - 1 - t});
    T sum = x[t - h];
    for (int k = t - h + 1; k <= t + h; ++k) sum += x[k];
    out[t] = sum / static_cast<double>(2 * h + 1);
  }
  return out;
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

std::vector<Vec2> pelvis_track(const Motion& m) {
  std::vector<Vec2> p;
  for (int t = 0; t < m.frames(); ++t) p.emplace_back(m.translation(t).x(), m.translation(t).y());
  return p;
}

// The motion with frame t's pelvis moved to `place[t]` (ground) and the body turned by turn[t].
Motion relaid(const Motion& m, const std::vector<Vec2>& place, const std::vector<double>& turn) {
  Motion out = m;
  for (int t = 0; t < m.frames(); ++t) {
    const Mat3 R = Eigen::AngleAxisd(turn[t], Vec3::UnitZ()).toRotationMatrix();
    out.set_rotation(t, 0, R * m.rotation(t, 0));
    out.set_translation(t, Vec3(place[t].x(), place[t].y(), m.translation(t).z()));
  }
  return out;
}

// The motion's pelvis ground track: as it is (p), smoothed over the gait's sway (q), and the
// smoothed track's arc length per frame (s) and in all (length).
struct Track {
  std::vector<Vec2> p, q;
  std::vector<double> s;
  double length = 0;
  explicit Track(const Motion& m)
      : p(pelvis_track(m)), q(moving_average(p, std::max(1, static_cast<int>(std::lround(kTrackSmoothSeconds * m.fps))))),
        s(q.size(), 0.0) {
    for (size_t t = 1; t < q.size(); ++t) s[t] = s[t - 1] + (q[t] - q[t - 1]).norm();
    length = s.back();
  }
  bool travels() const { return length >= kStillTrack; }
};

// Lays the motion along `line`, frame t at arc length u[t].
Motion lay_along(const Motion& m, const Track& track, const Polyline& line, const std::vector<double>& u) {
  const int T = m.frames();
  const std::vector<Vec2>& p = track.p;
  const std::vector<Vec2>& q = track.q;
  // The track's own direction per frame (from its smoothed course), unwrapped; a motion that
  // does not travel keeps its facing relative to the path's start.
  std::vector<double> turn(T);
  const int k = std::max(1, static_cast<int>(std::lround(0.1 * m.fps)));
  double previous = 0;
  for (int t = 0; t < T; ++t) {
    double delta;
    if (track.travels()) {
      const Vec2 d = q[std::min(T - 1, t + k)] - q[std::max(0, t - k)];
      const double heading = d.norm() > 1e-4 ? std::atan2(d.y(), d.x()) : (t ? previous : 0.0);
      delta = line.heading(u[t]) - heading;
      previous = heading;
    } else {
      delta = line.heading(u[t]) - line.heading(0.0);
    }
    turn[t] = t == 0 ? wrap(delta) : turn[t - 1] + wrap(delta - turn[t - 1]);
  }
  turn = moving_average(turn, std::max(1, static_cast<int>(std::lround(kTurnSmoothSeconds * m.fps))));
  std::vector<Vec2> place(T);
  for (int t = 0; t < T; ++t) {
    const Eigen::Rotation2Dd R(turn[t]);
    place[t] = line.at(u[t]) + R * (p[t] - q[t]);  // the gait's sway about the track, turned
  }
  return relaid(m, place, turn);
}

}  // namespace

void validate_path(const std::vector<Vec2>& path) {
  check(path.size() >= 2, "path: needs at least 2 points, got " + std::to_string(path.size()));
  for (size_t i = 0; i < path.size(); ++i) {
    check(path[i].allFinite(), "path: " + point_text(i) + " is not a finite number");
    check(i == 0 || (path[i] - path[i - 1]).norm() > 1e-6,
          "path: " + point_text(i) + " repeats " + point_text(i - 1) + " (two points in one place)");
  }
  check(Polyline(path).length() >= 0.01, "path: shorter than 1 cm");
}

void validate_waypoints(const std::vector<Waypoint>& w, double seconds) {
  check(!w.empty(), "waypoints: give at least one");
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string name = "waypoints: waypoint " + std::to_string(i);
    check(std::isfinite(w[i].time) && w[i].position.allFinite(), name + " is not a finite number");
    check(w[i].time >= -1e-9 && w[i].time <= seconds + 1e-9,
          name + " at " + std::to_string(w[i].time) + " s is outside the clip (0 to " + std::to_string(seconds) + " s)");
    check(i == 0 || w[i].time > w[i - 1].time, name + "'s time is not after the one before");
  }
}

Motion follow_path(const Motion& m, const std::vector<Vec2>& path, PathFollowInfo* info) {
  m.validate("follow_path");
  check(m.frames() >= 2, "follow_path: the motion needs at least 2 frames");
  validate_path(path);
  const Polyline line(path);
  const Track track(m);
  const int T = m.frames();
  std::vector<double> u(T);
  for (int t = 0; t < T; ++t) u[t] = line.length() * (track.travels() ? track.s[t] / track.length : double(t) / (T - 1));
  if (info)
    *info = {line.length(), track.length,
             track.travels() ? line.length() / track.length : std::numeric_limits<double>::infinity()};
  return lay_along(m, track, line, u);
}

Motion follow_waypoints(const Motion& m, const std::vector<Waypoint>& w) {
  m.validate("follow_waypoints");
  check(m.frames() >= 2, "follow_waypoints: the motion needs at least 2 frames");
  validate_waypoints(w, m.frames() / m.fps);  // the clip's length; a time past the last frame lands on it
  const int T = m.frames();
  if (w.size() == 1) {  // one place at one time: the whole motion moved there, not turned
    const int f = std::clamp(static_cast<int>(std::lround(w[0].time * m.fps)), 0, T - 1);
    const Vec2 shift = w[0].position - Vec2(m.translation(f).x(), m.translation(f).y());
    std::vector<Vec2> place = pelvis_track(m);
    for (Vec2& p : place) p += shift;
    return relaid(m, place, std::vector<double>(T, 0.0));
  }
  std::vector<Vec2> points;
  for (const Waypoint& p : w) points.push_back(p.position);
  validate_path(points);
  const Polyline line(points);
  // Progress by time: waypoint i at its time; before the first and after the last, held.
  std::vector<double> u(T);
  for (int t = 0; t < T; ++t) {
    const double time = t / m.fps;
    size_t i = 0;
    while (i + 1 < w.size() && w[i + 1].time < time) ++i;
    if (time <= w.front().time) u[t] = 0;
    else if (i + 1 >= w.size()) u[t] = line.length();
    else u[t] = line.s[i] + (line.s[i + 1] - line.s[i]) * (time - w[i].time) / (w[i + 1].time - w[i].time);
  }
  return lay_along(m, Track(m), line, u);
}

PathFit path_fit(const Motion& m, const std::vector<Vec2>& path) {
  validate_path(path);
  check(m.frames() >= 1, "path_fit: the motion has no frames");
  const Polyline line(path);
  PathFit f;
  for (const Vec2& p : pelvis_track(m)) {
    const double d = line.distance(p);
    f.mean_m += d / m.frames();
    f.max_m = std::max(f.max_m, d);
  }
  const Vec3 last = m.translation(m.frames() - 1);
  f.end_m = (Vec2(last.x(), last.y()) - path.back()).norm();
  return f;
}

}  // namespace sinc
