// A motion on a source (mocap) skeleton, as world joint positions: what the BVH and
// ASF/AMC readers produce and what retargeting consumes.
#pragma once
#include <string>
#include <vector>

#include "sinc/rotations.h"

namespace sinc {

struct SourceSkeleton {
  std::vector<std::string> names;   // joint names as in the file
  std::vector<int> parents;         // -1 for roots
  int index(const std::string& name) const;  // -1 if absent
};

struct SourceMotion {
  std::string path;                 // file it came from (for error messages)
  SourceSkeleton skeleton;
  double fps = 30.0;
  int frames = 0;
  std::vector<Vec3> positions;      // frames * joints, world, METRES, Y up (as BVH/ASF files)
  const Vec3& at(int t, int j) const { return positions[static_cast<size_t>(t) * skeleton.names.size() + j]; }
};

}  // namespace sinc
