#include "sinc/resample.h"

#include <cmath>

#include "sinc/error.h"

namespace sinc {

Motion resample(const Motion& m, double fps) {
  m.validate("resample");
  check(std::isfinite(fps) && fps > 0, "resample: target fps must be positive");
  const int T = m.frames();
  if (T == 0 || std::abs(fps - m.fps) < 1e-9) {
    Motion out = m;
    out.fps = fps;
    return out;
  }
  const double duration = (T - 1) / m.fps;
  const int n = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  Motion out(n, fps, m.num_joints);
  for (int i = 0; i < n; ++i) {
    const double src = std::min(i * m.fps / fps, static_cast<double>(T - 1));
    const int a = static_cast<int>(std::floor(src));
    const int b = std::min(a + 1, T - 1);
    const double w = src - a;
    out.set_translation(i, (1.0 - w) * m.translation(a) + w * m.translation(b));
    for (int j = 0; j < m.num_joints; ++j) {
      const Quat qa = axis_angle_to_quat(m.axis_angle(a, j));
      const Quat qb = axis_angle_to_quat(m.axis_angle(b, j));
      out.set_axis_angle(i, j, quat_to_axis_angle(quat_slerp(qa, qb, w)));
    }
  }
  return out;
}

Motion at_fps(const Motion& m, double fps) { return std::abs(m.fps - fps) < 1e-9 ? m : resample(m, fps); }

}  // namespace sinc
