// A skinned character: a rig (sinc/rig_retarget.h) and a triangle mesh bound to its bones by
// linear-blend skin weights, at rest, Z up, metres. The shipped one is Quaternius' CC0
// "Mannequin" (models/characters/); any glTF skinned mesh converts (sinc/io_character.h).
//
//   Character c = read_character(default_character_path());
//   RigMotion r = retarget_to_rig(motion, c.rig, detect_rig_map(c.rig));
//   std::vector<Vec3> v = skin_vertices(c, rig_pose(c.rig, r), frame);
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sinc/rig_retarget.h"

namespace sinc {

constexpr int kSkinInfluences = 4;  // bones per vertex, as glTF's JOINTS_0 / WEIGHTS_0

struct CharacterMaterial {
  std::string name;
  std::array<float, 4> colour{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA
};

struct Character {
  std::string name;                              // e.g. "Mannequin"
  std::string source;                            // where it came from (file, author)
  std::string licence;                           // e.g. "CC0 1.0"
  Rig rig;                                       // bones at rest; to_world identity
  std::vector<float> vertices;                   // V * 3, rest positions
  std::vector<uint32_t> triangles;               // F * 3 vertex indices, counter-clockwise
  std::vector<uint8_t> triangle_material;        // F, index into materials
  std::vector<CharacterMaterial> materials;
  std::vector<uint16_t> skin_bones;              // V * 4 bone indices (into rig.bones)
  std::vector<float> skin_weights;               // V * 4, each vertex's sum 1
  int vertex_count() const { return static_cast<int>(vertices.size() / 3); }
  int triangle_count() const { return static_cast<int>(triangles.size() / 3); }
};

// Throws sinc::Error naming `where` and the first inconsistency: array sizes, a triangle or
// skin index out of range, parents not before children, a vertex whose weights do not sum to 1
// (within 1e-3), non-finite values, no vertices or no bones.
void validate_character(const Character& c, const std::string& where);

// The mesh posed by forward-kinematics output of its rig (rig_pose of channels for c.rig) at
// `frame`: each vertex moved by its bones' pose-times-inverse-rest transforms (linear blend
// skinning, as Blender's armature modifier and glTF viewers do). Throws for a frame or pose
// that does not match.
std::vector<Vec3> skin_vertices(const Character& c, const RigPose& pose, int frame);

// The rest mesh's height: its highest vertex z minus its lowest.
double character_height(const Character& c);

}  // namespace sinc
