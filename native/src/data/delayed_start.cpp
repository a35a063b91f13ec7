// Delayed-start and held-end clips (see delayed_start.h).
#include "sinc/delayed_start.h"

#include <algorithm>

#include "sinc/error.h"

namespace sinc {

Motion delayed_start(const Motion& m, int frames) {
  if (frames < 0) throw Error("delayed_start: the delay must be >= 0 frames, got " + std::to_string(frames));
  if (m.frames() < 1) throw Error("delayed_start: the motion has no frames");
  Motion out(m.frames() + frames, m.fps, m.num_joints);
  const size_t pose = static_cast<size_t>(m.num_joints) * 3;
  for (int t = 0; t < frames; ++t) {
    std::copy(m.poses.begin(), m.poses.begin() + pose, out.poses.begin() + t * pose);
    std::copy(m.trans.begin(), m.trans.begin() + 3, out.trans.begin() + t * 3);
  }
  std::copy(m.poses.begin(), m.poses.end(), out.poses.begin() + frames * pose);
  std::copy(m.trans.begin(), m.trans.end(), out.trans.begin() + frames * 3);
  return out;
}

Motion held_end(const Motion& m, int frames) {
  if (frames < 0) throw Error("held_end: the hold must be >= 0 frames, got " + std::to_string(frames));
  if (m.frames() < 1) throw Error("held_end: the motion has no frames");
  Motion out(m.frames() + frames, m.fps, m.num_joints);
  const size_t pose = static_cast<size_t>(m.num_joints) * 3;
  std::copy(m.poses.begin(), m.poses.end(), out.poses.begin());
  std::copy(m.trans.begin(), m.trans.end(), out.trans.begin());
  const auto last_pose = m.poses.end() - static_cast<std::ptrdiff_t>(pose);
  const auto last_root = m.trans.end() - 3;
  for (int t = m.frames(); t < out.frames(); ++t) {
    std::copy(last_pose, m.poses.end(), out.poses.begin() + t * pose);
    std::copy(last_root, m.trans.end(), out.trans.begin() + t * 3);
  }
  return out;
}

}  // namespace sinc
