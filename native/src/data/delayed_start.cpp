// Delayed-start and held-end clips (see delayed_start.h).
#include "sinc/delayed_start.h"

#include <algorithm>

#include "sinc/error.h"

namespace sinc {

namespace {
// `m` with its first frame repeated `before` times ahead of it and its last `after` times behind.
Motion padded_with_held_frames(const Motion& m, int before, int after) {
  Motion out(m.frames() + before + after, m.fps, m.num_joints);
  const size_t pose = static_cast<size_t>(m.num_joints) * 3;
  for (int t = 0; t < out.frames(); ++t) {
    const size_t src = static_cast<size_t>(std::clamp(t - before, 0, m.frames() - 1));
    std::copy(m.poses.begin() + src * pose, m.poses.begin() + (src + 1) * pose, out.poses.begin() + t * pose);
    std::copy(m.trans.begin() + src * 3, m.trans.begin() + (src + 1) * 3, out.trans.begin() + t * 3);
  }
  return out;
}
}  // namespace

Motion delayed_start(const Motion& m, int frames) {
  if (frames < 0) throw Error("delayed_start: the delay must be >= 0 frames, got " + std::to_string(frames));
  if (m.frames() < 1) throw Error("delayed_start: the motion has no frames");
  return padded_with_held_frames(m, frames, 0);
}

Motion held_end(const Motion& m, int frames) {
  if (frames < 0) throw Error("held_end: the hold must be >= 0 frames, got " + std::to_string(frames));
  if (m.frames() < 1) throw Error("held_end: the motion has no frames");
  return padded_with_held_frames(m, 0, frames);
}

}  // namespace sinc
