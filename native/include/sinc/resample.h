// Frame-rate conversion: slerp for rotations, lerp for translation.
#pragma once
#include "sinc/motion.h"

namespace sinc {

// Resamples to `fps`; the output covers the same duration (frames = floor((T-1)*fps/src)+1).
Motion resample(const Motion& m, double fps);
// The motion at `fps`: a copy when it already is (within 1e-9), else resample().
Motion at_fps(const Motion& m, double fps);

}  // namespace sinc
