#include "sinc/timeline.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "sinc/easing.h"
#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"

namespace sinc {

namespace {
constexpr int kBackground = -1;
// Slots that can come from different entries: the locomotion unit (global orientation, root
// translation and both legs, as SINC's compositing keeps them together), torso, left arm, right arm.
enum Slot { SLOT_UNIT = 0, SLOT_TORSO, SLOT_LEFT_ARM, SLOT_RIGHT_ARM, kNumSlots };

Slot slot_of_joint(int j) {
  switch (joint_part(j)) {
    case PART_TORSO: return SLOT_TORSO;
    case PART_LEFT_ARM: return SLOT_LEFT_ARM;
    case PART_RIGHT_ARM: return SLOT_RIGHT_ARM;
    default: return SLOT_UNIT;
  }
}

bool involves(PartSet p, Slot s) {
  switch (s) {
    case SLOT_UNIT: return p.has(PART_GLOBAL) || p.has(PART_LEFT_LEG) || p.has(PART_RIGHT_LEG);
    case SLOT_TORSO: return p.has(PART_TORSO);
    case SLOT_LEFT_ARM: return p.has(PART_LEFT_ARM);
    default: return p.has(PART_RIGHT_ARM);
  }
}

double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

// Heading of a global orientation: the body's forward (rest +Z) on the ground plane.
double heading_of(const Mat3& G) {
  Vec3 f = G * Vec3::UnitZ();
  if (std::hypot(f.x(), f.y()) < 1e-3) f = G * Vec3::UnitY();
  return std::atan2(f.y(), f.x());
}

// One generated window of one entry (or of the background), with what the root integration needs.
struct Source {
  int entry = kBackground;
  int first = 0, frames = 0;       // timeline frames [first, first + frames)
  int own_begin = 0, own_end = 0;  // the frames this window owns within its entry
  Motion motion;
  std::vector<float> contacts;
  std::vector<double> yaw, turn, height;
  std::vector<Vec3> ground_velocity;  // per frame, in the frame's own heading frame (z = 0)
  std::vector<Quat> tilt;             // heading-free global orientation
  bool covers(int t) const { return t >= first && t < first + frames; }
};

void prepare(Source& s) {
  const Motion& m = s.motion;
  const int n = m.frames();
  s.yaw.resize(n);
  s.turn.resize(n);
  s.height.resize(n);
  s.ground_velocity.resize(n);
  s.tilt.resize(n);
  for (int t = 0; t < n; ++t) {
    const Mat3 G = m.rotation(t, 0);
    s.yaw[t] = heading_of(G);
    s.tilt[t] = Quat(axis_rotation('Z', -s.yaw[t]) * G).normalized();
    s.height[t] = m.translation(t).z();
  }
  for (int t = 0; t < n; ++t) {
    const int a = t == 0 ? 0 : t - 1, b = t == 0 ? std::min(1, n - 1) : t;
    Vec3 d = m.translation(b) - m.translation(a);
    d.z() = 0;
    s.ground_velocity[t] = axis_rotation('Z', -s.yaw[b]) * d;
    s.turn[t] = wrap(s.yaw[b] - s.yaw[a]);
  }
}

// Window starts for a generated range [g0, g1): windows of at most W frames overlapping by O.
std::vector<std::pair<int, int>> windows_of(int g0, int g1, int W, int O) {
  std::vector<std::pair<int, int>> out;
  if (g1 - g0 <= W) return {{g0, g1}};
  for (int a = g0;; a += W - O) {
    if (a + W >= g1) {
      out.emplace_back(std::max(g0, g1 - W), g1);
      break;
    }
    out.emplace_back(a, a + W);
  }
  return out;
}

Quat blend_quats(const std::vector<std::pair<const Quat*, double>>& qs) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  const Quat& ref = *qs.front().first;
  for (auto [q, w] : qs) {
    Eigen::Vector4d v = q->coeffs();
    if (v.dot(ref.coeffs()) < 0) v = -v;
    sum += w * v;
  }
  Quat out;
  out.coeffs() = sum.normalized();
  return out;
}
}  // namespace

std::vector<TimelineInterval> timeline_intervals(const std::vector<TimelineEntry>& entries, double seconds) {
  std::set<double> cuts = {0.0, seconds};
  for (const auto& e : entries) {
    if (e.start > 0 && e.start < seconds) cuts.insert(e.start);
    if (e.end > 0 && e.end < seconds) cuts.insert(e.end);
  }
  std::vector<TimelineInterval> out;
  for (auto it = cuts.begin(); std::next(it) != cuts.end(); ++it) {
    TimelineInterval iv{*it, *std::next(it), {}};
    const double mid = 0.5 * (iv.start + iv.end);
    for (size_t i = 0; i < entries.size(); ++i)
      if (entries[i].start <= mid && mid < entries[i].end) iv.active.push_back(static_cast<int>(i));
    out.push_back(std::move(iv));
  }
  return out;
}

std::vector<TimelineEntry> timeline_with_tracks(std::vector<TimelineEntry> entries) {
  for (size_t i = 0; i < entries.size(); ++i) {
    TimelineEntry& e = entries[i];
    if (e.track >= 0) continue;
    std::vector<int> taken;
    for (size_t j = 0; j < entries.size(); ++j)
      if (j != i && entries[j].track >= 0 && entries[j].start < e.end && e.start < entries[j].end)
        taken.push_back(entries[j].track);
    e.track = 0;
    while (std::find(taken.begin(), taken.end(), e.track) != taken.end()) ++e.track;
  }
  return entries;
}

void timeline_validate(const std::vector<TimelineEntry>& entries, const TimelineParams& p) {
  check(!entries.empty(), "timeline: no entries");
  check(entries.size() <= static_cast<size_t>(kMaxTimelineEntries),
        "timeline: " + std::to_string(entries.size()) + " entries, at most " + std::to_string(kMaxTimelineEntries));
  check(std::isfinite(p.fps) && p.fps > 0 && p.fps <= 240, "timeline: fps must be in (0, 240]");
  check(std::isfinite(p.seconds) && p.seconds >= 0 && p.seconds <= kMaxTimelineSeconds,
        "timeline: seconds must be in [0, " + std::to_string(static_cast<int>(kMaxTimelineSeconds)) + "]");
  check(std::isfinite(p.blend_seconds) && p.blend_seconds >= 0 && p.blend_seconds <= 2,
        "timeline: blend_seconds must be in [0, 2]");
  check(std::isfinite(p.window_seconds) && p.window_seconds >= 1 && p.window_seconds <= 20,
        "timeline: window_seconds must be in [1, 20]");
  check(std::isfinite(p.window_overlap) && p.window_overlap >= p.blend_seconds &&
            p.window_overlap < p.window_seconds / 2,
        "timeline: window_overlap must be >= blend_seconds and < window_seconds / 2");
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const std::string name = "timeline entry " + std::to_string(i) + " ('" + e.text + "')";
    check(e.text.find_first_not_of(" \t\r\n") != std::string::npos, "timeline entry " + std::to_string(i) + ": empty text");
    check(std::isfinite(e.start) && std::isfinite(e.end), name + ": start and end must be finite");
    check(e.start >= 0, name + ": start " + std::to_string(e.start) + " is before 0");
    check(e.end > e.start, name + ": end must be after start");
    check(e.end <= kMaxTimelineSeconds, name + ": ends after " + std::to_string(static_cast<int>(kMaxTimelineSeconds)) + " s");
    check(e.track >= 0 && e.track < 1000, name + ": track must be in [0, 999]");
    for (size_t j = 0; j < i; ++j) {
      const auto& o = entries[j];
      if (o.track == e.track && o.start < e.end && e.start < o.end)
        throw Error(name + " overlaps entry " + std::to_string(j) + " ('" + o.text + "') on track " +
                    std::to_string(e.track) + ": put one of them on another track");
    }
  }
}

TimelineResult compose_timeline(const std::vector<TimelineEntry>& given, const TimelineParams& p,
                                const TimelineGenerator& generate, const TimelinePartsOf& parts_of) {
  const std::vector<TimelineEntry> entries = timeline_with_tracks(given);
  timeline_validate(entries, p);
  check(static_cast<bool>(generate), "timeline: no generator");
  double seconds = p.seconds;
  if (seconds <= 0)
    for (const auto& e : entries) seconds = std::max(seconds, e.end);
  const int T = std::max(2, static_cast<int>(std::lround(seconds * p.fps)));
  const int half = static_cast<int>(std::lround(p.blend_seconds * p.fps / 2));
  const int margin = half + 1;
  const int W = static_cast<int>(std::lround(p.window_seconds * p.fps));
  const int O = static_cast<int>(std::lround(p.window_overlap * p.fps));
  auto frame = [&](double s) { return std::clamp(static_cast<int>(std::lround(s * p.fps)), 0, T); };

  TimelineResult result;
  result.intervals = timeline_intervals(entries, seconds);
  const int n = static_cast<int>(entries.size());
  std::vector<int> begin(n), end(n);
  for (int i = 0; i < n; ++i) {
    PartSet parts = entries[i].parts;
    if (parts.empty() && parts_of) parts = parts_of(entries[i].text);
    if (parts.empty()) parts.bits = 0x3F;  // nothing recognised: the whole body
    result.parts.push_back(parts);
    begin[i] = frame(entries[i].start);
    end[i] = std::max(begin[i] + 1, frame(entries[i].end));
  }

  // Windows of every entry (and the background), generated with a margin for blending.
  std::vector<Source> sources;
  std::vector<std::vector<int>> windows_of_entry(n + 1);  // [n] = background
  auto add_windows = [&](int entry, const std::string& text, int own0, int own1) {
    const int g0 = std::max(0, own0 - margin), g1 = std::min(T, own1 + margin);
    const auto wins = windows_of(g0, g1, W, O);
    for (size_t k = 0; k < wins.size(); ++k) {
      Source s;
      s.entry = entry;
      s.first = wins[k].first;
      s.frames = wins[k].second - wins[k].first;
      s.own_begin = k == 0 ? own0 : (wins[k - 1].second + wins[k].first) / 2;
      s.own_end = k + 1 == wins.size() ? own1 : (wins[k].second + wins[k + 1].first) / 2;
      const uint64_t seed = p.seed * 1000003ull + static_cast<uint64_t>(entry + 1) * 7919ull + k;
      GeneratedMotion g = generate(text, s.frames, seed);
      ++result.generated_windows;
      check(g.motion.frames() == s.frames && std::abs(g.motion.fps - p.fps) < 1e-6 && g.motion.num_joints >= 22,
            "timeline: the generator returned " + std::to_string(g.motion.frames()) + " frames at " +
                std::to_string(g.motion.fps) + " fps for '" + text + "', expected " + std::to_string(s.frames) +
                " at " + std::to_string(p.fps));
      g.motion.validate("timeline: generated '" + text + "'");
      s.motion = std::move(g.motion);
      s.contacts = std::move(g.contacts);
      prepare(s);
      windows_of_entry[entry < 0 ? n : entry].push_back(static_cast<int>(sources.size()));
      sources.push_back(std::move(s));
    }
  };
  for (int i = 0; i < n; ++i) add_windows(i, entries[i].text, begin[i], end[i]);
  add_windows(kBackground, p.background, 0, T);

  // Owner (a source index) of every slot at every frame.
  auto window_at = [&](int entry, int t) {
    for (int s : windows_of_entry[entry < 0 ? n : entry])
      if (t >= sources[s].own_begin && t < sources[s].own_end) return s;
    return windows_of_entry[entry < 0 ? n : entry].back();
  };
  std::vector<std::vector<int>> owner(kNumSlots, std::vector<int>(T));
  for (int t = 0; t < T; ++t) {
    auto latest = [&](Slot slot) {
      int best = kBackground;
      for (int i = 0; i < n; ++i) {
        if (t < begin[i] || t >= end[i] || !involves(result.parts[i], slot)) continue;
        if (best == kBackground || entries[i].start > entries[best].start ||
            (entries[i].start == entries[best].start && entries[i].track >= entries[best].track))
          best = i;
      }
      return best;
    };
    const int unit = latest(SLOT_UNIT);
    owner[SLOT_UNIT][t] = window_at(unit, t);
    for (Slot slot : {SLOT_TORSO, SLOT_LEFT_ARM, SLOT_RIGHT_ARM}) {
      const int e = latest(slot);
      owner[slot][t] = e == kBackground ? owner[SLOT_UNIT][t] : window_at(e, t);
    }
  }

  // Weights: each source's ownership averaged over the blend box (a cross-fade of blend_seconds).
  auto weights = [&](int slot, int t) {
    std::vector<std::pair<int, double>> w;
    int count = 0;
    for (int u = t - half; u <= t + half; ++u) {
      const int s = owner[slot][std::clamp(u, 0, T - 1)];
      if (!sources[s].covers(t)) continue;  // cannot happen with margin > half; kept safe
      ++count;
      auto it = std::find_if(w.begin(), w.end(), [&](auto& x) { return x.first == s; });
      if (it == w.end()) w.emplace_back(s, 1.0);
      else it->second += 1.0;
    }
    if (count == 0) w = {{owner[slot][t], 1.0}}, count = 1;
    // Box-averaged ownership is a linear ramp, whose ends are velocity kinks (acceleration spikes
    // of ~30 m/s^2 at the wrists, measured); smoothstep makes the cross-fade C1. For two sources
    // the eased weights still sum to 1; more are renormalised.
    double total = 0;
    for (auto& x : w) {
      x.second = smoothstep(x.second / count);
      total += x.second;
    }
    for (auto& x : w) x.second /= total;
    std::sort(w.begin(), w.end(), [](auto& a, auto& b) { return a.second > b.second; });
    return w;
  };

  Motion out(T, p.fps, 22);
  const bool with_contacts = std::all_of(sources.begin(), sources.end(), [](const Source& s) {
    return s.contacts.size() == static_cast<size_t>(s.frames) * kNumContacts;
  });
  if (with_contacts) result.contacts.assign(static_cast<size_t>(T) * kNumContacts, 0.f);
  double yaw = 0;
  Vec3 position = Vec3::Zero();
  for (int t = 0; t < T; ++t) {
    std::vector<std::pair<int, double>> w[kNumSlots];
    for (int slot = 0; slot < kNumSlots; ++slot) w[slot] = weights(slot, t);
    // Root: integrate the sources' weighted ground velocity and turn rate.
    double turn = 0, height = 0;
    Vec3 velocity = Vec3::Zero();
    std::vector<std::pair<const Quat*, double>> tilts;
    for (auto [s, wt] : w[SLOT_UNIT]) {
      const Source& src = sources[s];
      const int k = t - src.first;
      turn += wt * src.turn[k];
      height += wt * src.height[k];
      velocity += wt * src.ground_velocity[k];
      tilts.emplace_back(&src.tilt[k], wt);
      if (with_contacts)
        for (int c = 0; c < kNumContacts; ++c)
          result.contacts[static_cast<size_t>(t) * kNumContacts + c] +=
              static_cast<float>(wt * src.contacts[static_cast<size_t>(k) * kNumContacts + c]);
    }
    if (t == 0) {
      const Source& first = sources[w[SLOT_UNIT].front().first];
      yaw = first.yaw[t - first.first];
      const Vec3 p0 = first.motion.translation(t - first.first);
      position = Vec3(p0.x(), p0.y(), 0);
    } else {
      yaw = wrap(yaw + turn);
      position += axis_rotation('Z', yaw) * velocity;
    }
    out.set_translation(t, Vec3(position.x(), position.y(), height));
    out.set_rotation(t, 0, axis_rotation('Z', yaw) * blend_quats(tilts).toRotationMatrix());
    // Joints: each from its slot's sources.
    for (int j = 1; j < 22; ++j) {
      std::vector<Quat> qs;
      std::vector<std::pair<const Quat*, double>> parts;
      const auto& ws = w[slot_of_joint(j)];
      qs.reserve(ws.size());
      for (auto [s, wt] : ws) qs.push_back(Quat(sources[s].motion.rotation(t - sources[s].first, j)));
      for (size_t i = 0; i < ws.size(); ++i) parts.emplace_back(&qs[i], ws[i].second);
      out.set_rotation(t, j, blend_quats(parts).toRotationMatrix());
    }
  }
  result.motion = std::move(out);
  return result;
}

}  // namespace sinc
