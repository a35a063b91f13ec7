// The Blender SMPL armature convention (DESIGN §6) and the per-frame channels an armature needs.
// Every bone points along the world +Z axis with roll 0, its head at the SMPL rest joint
// converted to Z up ((x, y, z) -> (x, -z, y)), pelvis head at the origin. A bone's rest frame
// is then exactly y_up_to_z_up(), so the raw SMPL local rotation of every non-root joint is
// its pose-bone rotation_quaternion; the root takes y_up_to_z_up()^T * global orientation and
// location y_up_to_z_up()^T * trans. Evaluated bone heads then equal forward_kinematics().
// Blender-free: the add-on only copies these arrays into fcurves.
#pragma once
#include <vector>

#include "sinc/motion.h"

namespace sinc {

// Armature bone heads in the Z-up world, kNumSmplJoints x 3 (metres), pelvis at the origin.
std::vector<double> armature_rest_heads();
// Bone length used for the tail (head + (0, 0, length)): distance to the first child, or a
// short default for end joints.
std::vector<double> armature_bone_lengths();

struct ArmatureChannels {
  int frames = 0;
  int bones = 0;                   // 24: hands get the identity when the motion has 22 joints
  std::vector<float> quaternions;  // frames * bones * 4 (w, x, y, z), sign-continuous over time
  std::vector<float> root_location;  // frames * 3, pose-bone location of the pelvis (bone frame)
};

// Channels for every frame of m (validated first). Quaternions flip sign when
// dot(q_t, q_{t-1}) < 0 so that Blender's per-component interpolation stays on the short arc.
ArmatureChannels armature_channels(const Motion& m);
// Inverse: an armature's channels back to a motion (22 or 24 joints) at fps.
Motion motion_from_armature_channels(const ArmatureChannels& c, double fps, int joints = 24);

// A low-poly mannequin skinned rigidly to the armature: one tapered box per bone segment
// (from a joint to its child, or a short stub), plus a head block. Z-up rest pose.
struct MannequinMesh {
  std::vector<float> vertices;  // n * 3
  std::vector<int> faces;       // quads, m * 4 vertex indices
  std::vector<int> vertex_bone; // n: the bone (SMPL joint index) each vertex follows
  std::vector<int> face_part;   // m: BodyPart of the face (for colouring)
};
MannequinMesh mannequin_mesh();

}  // namespace sinc
