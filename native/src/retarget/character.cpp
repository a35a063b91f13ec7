// Skinned characters (sinc/character.h): checks and linear blend skinning.
#include "sinc/character.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sinc/error.h"

namespace sinc {

void validate_character(const Character& c, const std::string& where) {
  const size_t V = c.vertices.size() / 3, F = c.triangles.size() / 3, B = c.rig.bones.size();
  check(V > 0 && c.vertices.size() == V * 3, where + ": no vertices, or a vertex array that is not V x 3");
  check(F > 0 && c.triangles.size() == F * 3, where + ": no triangles, or a triangle array that is not F x 3");
  check(B > 0 && B <= 65535, where + ": a character needs 1 to 65535 bones, has " + std::to_string(B));
  check(c.triangle_material.size() == F, where + ": " + std::to_string(c.triangle_material.size()) +
                                             " triangle materials for " + std::to_string(F) + " triangles");
  check(c.skin_bones.size() == V * kSkinInfluences && c.skin_weights.size() == V * kSkinInfluences,
        where + ": skin arrays must hold 4 bones and 4 weights per vertex");
  for (float x : c.vertices) check(std::isfinite(x), where + ": non-finite vertex position");
  for (uint32_t i : c.triangles)
    check(i < V, where + ": triangle vertex " + std::to_string(i) + " out of range (" + std::to_string(V) + " vertices)");
  for (uint8_t m : c.triangle_material)
    check(m < c.materials.size(), where + ": triangle material " + std::to_string(m) + " out of range");
  for (size_t v = 0; v < V; ++v) {
    double sum = 0;
    for (int k = 0; k < kSkinInfluences; ++k) {
      const float w = c.skin_weights[v * kSkinInfluences + k];
      check(std::isfinite(w) && w >= 0 && w <= 1, where + ": vertex " + std::to_string(v) + " has a weight outside [0, 1]");
      check(c.skin_bones[v * kSkinInfluences + k] < B,
            where + ": vertex " + std::to_string(v) + " is bound to bone " +
                std::to_string(c.skin_bones[v * kSkinInfluences + k]) + " of " + std::to_string(B));
      sum += w;
    }
    check(std::abs(sum - 1.0) <= 1e-3, where + ": vertex " + std::to_string(v) + "'s weights sum to " + std::to_string(sum));
  }
  for (size_t b = 0; b < B; ++b) {
    const RigBone& bone = c.rig.bones[b];
    check(!bone.name.empty(), where + ": bone " + std::to_string(b) + " has no name");
    check(bone.parent >= -1 && bone.parent < static_cast<int>(b),
          where + ": bone '" + bone.name + "' comes before its parent (bones must be parent-first)");
    check(bone.head.allFinite() && bone.tail.allFinite() && bone.rest.allFinite(),
          where + ": bone '" + bone.name + "' has a non-finite rest pose");
    check((bone.tail - bone.head).norm() > 1e-6, where + ": bone '" + bone.name + "' has zero length");
  }
}

std::vector<Vec3> skin_vertices(const Character& c, const RigPose& pose, int frame) {
  const size_t B = c.rig.bones.size(), V = c.vertices.size() / 3;
  check(frame >= 0 && pose.heads.size() == pose.frames.size() && pose.heads.size() >= (frame + 1) * B &&
            pose.heads.size() % B == 0,
        "skin_vertices: the pose does not match the character's rig or has no frame " + std::to_string(frame));
  const RigPose rest = rig_rest_pose(c.rig);
  // Each bone's rest-to-pose transform, world positions in and out.
  std::vector<Mat3> rotation(B);
  std::vector<Vec3> offset(B);
  for (size_t b = 0; b < B; ++b) {
    const size_t i = static_cast<size_t>(frame) * B + b;
    rotation[b] = pose.frames[i] * rest.frames[b].transpose();
    offset[b] = pose.heads[i] - rotation[b] * rest.heads[b];
  }
  std::vector<Vec3> out(V);
  for (size_t v = 0; v < V; ++v) {
    const Vec3 x = c.rig.to_world * Vec3(c.vertices[v * 3], c.vertices[v * 3 + 1], c.vertices[v * 3 + 2]);
    Vec3 moved = Vec3::Zero();
    for (int k = 0; k < kSkinInfluences; ++k) {
      const float w = c.skin_weights[v * kSkinInfluences + k];
      if (w <= 0) continue;
      const int b = c.skin_bones[v * kSkinInfluences + k];
      moved += w * (rotation[b] * x + offset[b]);
    }
    out[v] = moved;
  }
  return out;
}

double character_height(const Character& c) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t v = 2; v < c.vertices.size(); v += 3) lo = std::min<double>(lo, c.vertices[v]), hi = std::max<double>(hi, c.vertices[v]);
  return c.vertices.empty() ? 0.0 : hi - lo;
}

}  // namespace sinc
