// glTF 2.0 skeletal animations (.gltf with its .bin, or .glb) as SourceMotions: the world
// position of every node, sampled on a uniform grid. Node transforms are translation / rotation /
// scale (or a matrix); animation channels LINEAR (rotations slerped), STEP, or CUBICSPLINE (its
// values, interpolated linearly). Units and axes as in glTF: metres, Y up.
#pragma once
#include <string>
#include <vector>

#include "sinc/source_motion.h"

namespace sinc {

// The file's animations, by name, in file order. Throws sinc::Error naming the file.
std::vector<std::string> gltf_animation_names(const std::string& path);
// One animation sampled at fps from its first to its last key. Throws sinc::Error naming the
// file and the animation (unknown name, non-float keys, a channel with no keys, ...).
SourceMotion read_gltf_animation(const std::string& path, const std::string& animation, double fps = 30.0);

}  // namespace sinc
