// What the glTF readers share (io_gltf.cpp: animations, io_character_gltf.cpp: skinned meshes):
// loading a file through Debian's tinygltf, reading accessors, and the node tree at rest.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#ifdef SINC_TINYGLTF_HEADER_ONLY
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
#include <tiny_gltf.h>

namespace sinc::gltf {

// The file (.gltf with its buffers, or .glb), images not decoded. Throws sinc::Error naming it.
std::shared_ptr<const tinygltf::Model> load(const std::string& path);

// An accessor's values as doubles, `width` components per element. Float data always; integer
// data (unsigned byte / short / int: indices, joints, normalised weights) when `integers` is
// set, normalised ones scaled to [0, 1]. Throws naming `where` for a bad index, a view past
// its buffer or a non-finite value.
std::vector<double> accessor(const tinygltf::Model& m, int index, int* width, const std::string& where,
                             bool integers = false);

// Each node's parent (-1 for a root); throws for a node listed as the child of two or of itself.
std::vector<int> node_parents(const tinygltf::Model& m, const std::string& path);
// The nodes parents first (stable: file order within a depth); throws for a cycle.
std::vector<int> parent_first(const std::vector<int>& parents, const std::string& path);

// A node's own transform at rest: its matrix, or its translation * rotation * scale.
Eigen::Matrix4d rest_local(const tinygltf::Node& n);
// Every node's world matrix at rest (glTF axes: Y up, metres).
std::vector<Eigen::Matrix4d> rest_world(const tinygltf::Model& m, const std::string& path);

}  // namespace sinc::gltf
