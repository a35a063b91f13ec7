// DeepMimic motion clips (data/motions/humanoid3d_<name>.txt, JSON) on their humanoid3d
// character (data/characters/humanoid3d.txt): forward kinematics into a SourceMotion.
//
// A frame is [duration, root position (3), root rotation (w, x, y, z), then each joint's degrees
// of freedom in joint order: spherical joints a quaternion (w, x, y, z), revolute joints one
// angle in radians about their local Z, fixed joints none]. Metres, Y up. Frames last their own
// duration (1/120 to 1/16 s): the reader samples positions on a uniform grid at `fps`.
// The character has no toes and no head top: the reader adds "<ankle>/toe" (12 cm forward, 5 cm
// down in the ankle's frame, the front of its foot box) and "neck/head" (10 cm up the neck)
// points so the retarget has a foot and a head direction.
#pragma once
#include <string>
#include <vector>

#include "sinc/source_motion.h"

namespace sinc {

struct DeepMimicCharacter {
  enum JointType { ROOT, SPHERICAL, REVOLUTE, FIXED };
  std::vector<std::string> names;
  std::vector<int> parents;       // -1 for the root; parents precede children
  std::vector<Vec3> offsets;      // from the parent, metres
  std::vector<JointType> types;
  int dofs_per_frame() const;     // root (7) + every joint's, without the duration
};

// Throws sinc::Error naming the file and the field on malformed or unsupported input.
DeepMimicCharacter read_deepmimic_character(const std::string& path);
SourceMotion read_deepmimic(const std::string& motion_path, const DeepMimicCharacter& character, double fps = 60.0);

}  // namespace sinc
