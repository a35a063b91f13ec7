// Characters on disk (sinc/character.h). The project's own format, ".sincchar": the magic
// "SINCCHR1", a little-endian u32 byte count and a JSON header (name, source, licence, bones
// with parent, head, tail and rest frame, materials, counts), then the arrays as they are in
// memory, little-endian: vertices f32 V*3, triangles u32 F*3, triangle materials u8 F, skin
// bones u16 V*4, skin weights f32 V*4; last a u32 CRC-32 of every byte before it.
#pragma once
#include <string>

#include "sinc/character.h"

namespace sinc {

// Throws sinc::Error naming the file: missing, truncated, wrong magic, CRC mismatch, a header
// that is not the format's JSON, or a character validate_character rejects.
Character read_character(const std::string& path);
// Written whole or not at all (sinc/file_write.h); validates first.
void write_character(const Character& c, const std::string& path);

// The skinned mesh `mesh` (by name; empty: the first mesh node with a skin) of a glTF 2.0 file
// (.gltf or .glb) as a Character: glTF's Y-up metres turned Z up ((x, y, z) -> (x, -z, y)), the
// mesh in its bind pose, one bone per skin joint (head at the joint, rest frame the joint's
// axes, which Blender's exporter keeps Y along the bone; tail at the child the bone points to,
// else as far along Y as the vertices it mostly moves), weights renormalised over the 4
// strongest influences, primitives' materials kept (base colour). Throws naming the file and
// the part (no such mesh, no skin, no triangles, a joint outside the skin, ...).
Character character_from_gltf(const std::string& path, const std::string& mesh = "");

// The character performing `channels` (retarget_to_rig onto c.rig) as one glTF 2.0 file: .glb
// (binary) or .gltf (JSON, buffer embedded). Y up as glTF wants: a root node turns our Z-up
// world; below it one node per bone with its rest transform, the skinned mesh (positions,
// normals, 4 joints and weights per vertex, one primitive per material with its base colour),
// inverse bind matrices of the rest pose, and one animation `animation` (a LINEAR key per frame:
// every bone's rotation, the root bone's translation). Written whole or not at all.
void write_character_gltf(const Character& c, const RigMotion& channels, const std::string& path,
                          const std::string& animation = "SINC");

// models_dir()/characters/mannequin.sincchar (sinc/paths.h).
std::string default_character_path();

}  // namespace sinc
