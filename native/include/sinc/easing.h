// Easing for blend weights (foot lock's pins, timeline cross-fades, control's targets and keys).
#pragma once
#include <algorithm>

namespace sinc {

// 0 below 0, 1 above 1, 3x^2 - 2x^3 between: a weight whose ramp starts and ends without a kink.
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

}  // namespace sinc
