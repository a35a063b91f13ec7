// Timelines: actions placed in space AND time, on tracks, composed into one continuous motion.
//
//   std::vector<sinc::TimelineEntry> shot = {{"walk forward", 0, 8}, {"wave with the right hand", 2, 4, 1}};
//   sinc::TimelineResult r = sinc::compose_timeline(shot, sinc::TimelineParams(), generator, parts_of);
//
// What it does (no LibTorch here: the caller's `generator` makes each action's motion):
//  - Every entry is generated alone over its span (plus a margin for blending), in windows of
//    at most `window_seconds` (the model's training crops) that overlap by `window_overlap`.
//    A background entry ("stand still", all parts) spans the whole timeline.
//  - Body parts are given to entries per frame: the legs, global orientation and root
//    translation move as one unit (as in SINC's compositing) and come from the most recently
//    started active entry that involves a leg or the global part; torso, left arm and right
//    arm each come from the most recently started active entry involving them, else from the
//    unit's entry. The background fills what no active entry covers.
//  - Sources change smoothly: per part, each source's weight is its 0/1 ownership averaged over
//    a `blend_seconds` box around the frame, eased by smoothstep (a C1 cross-fade of that
//    length); rotations are blended as normalised weighted quaternion sums.
//  - The root is integrated, not copied: per frame the weighted ground velocity (in the source's
//    own heading frame), turn rate, height and heading-free orientation of the sources, summed
//    from the first frame on. Trajectory and heading thus carry across every boundary: no jump.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/parts.h"

namespace sinc {

struct TimelineEntry {
  std::string text;
  double start = 0, end = 0;  // seconds, start < end
  int track = -1;             // entries on one track must not overlap in time; -1: assigned
                              // (timeline_with_tracks)
  PartSet parts;              // empty: the labeler's parts of `text`
};

struct TimelineParams {
  double seconds = 0;             // total length; 0 = the latest end
  double fps = 20.0;
  double blend_seconds = 0.5;     // cross-fade length at every change of source
  double window_seconds = 5.0;    // longest single generation (the default model's crops)
  double window_overlap = 1.0;    // overlap of consecutive windows of one entry (>= blend)
  std::string background = "stand still";
  uint64_t seed = 0;
};

constexpr double kMaxTimelineSeconds = 120.0;
constexpr int kMaxTimelineEntries = 64;

// Intervals where the set of active entries is constant (indices into entries), in time order,
// covering [0, seconds) without gaps (an interval may have no active entry).
struct TimelineInterval {
  double start = 0, end = 0;
  std::vector<int> active;
};
std::vector<TimelineInterval> timeline_intervals(const std::vector<TimelineEntry>& entries, double seconds);

// The entries with a track for each that has none (track < 0): in order, the lowest track no
// entry with a track uses during its span. compose_timeline starts with it.
std::vector<TimelineEntry> timeline_with_tracks(std::vector<TimelineEntry> entries);

// Throws sinc::Error naming the entry and the problem (empty text, start < 0, end <= start,
// beyond kMaxTimelineSeconds, two entries overlapping on one track, bad params).
void timeline_validate(const std::vector<TimelineEntry>& entries, const TimelineParams& params);

// One generated window: `frames` frames at the timeline's fps; contacts frames * 4 (may be empty).
struct GeneratedMotion {
  Motion motion;
  std::vector<float> contacts;
};
using TimelineGenerator = std::function<GeneratedMotion(const std::string& text, int frames, uint64_t seed)>;
using TimelinePartsOf = std::function<PartSet(const std::string& text)>;

struct TimelineResult {
  Motion motion;                          // T frames at params.fps
  std::vector<float> contacts;            // T * 4 blended contact probabilities (empty if none given)
  std::vector<TimelineInterval> intervals;
  std::vector<PartSet> parts;             // per entry: the parts it was given
  int generated_windows = 0;              // generator calls
};
TimelineResult compose_timeline(const std::vector<TimelineEntry>& entries, const TimelineParams& params,
                                const TimelineGenerator& generate, const TimelinePartsOf& parts_of);

}  // namespace sinc
