// BVH (Biovision hierarchy) reading and writing.
//
// Reading: any hierarchy (several roots allowed), any channel order, 3- or 6-channel joints
// (or any subset of the six channels), End Sites. Position channels:
//  - on a root they are ADDED to its OFFSET (the usual reading; CMU files carry the hip
//    height in the OFFSET and a small delta in the channels);
//  - on any other joint they REPLACE the OFFSET (Bandai-Namco files put the offset itself
//    in the channels; adding would double the skeleton).
// Units are detected (metres, centimetres or millimetres) from the size of the frame-0 pose;
// the output is always metres, Y up, as in the file.
//
// Writing: SMPL motions only, on the SMPL skeleton (joint names from skeleton.h, rest
// offsets, metres, Y up), position channels on the root only with a zero root OFFSET,
// rotation channels "Yrotation Zrotation Xrotation" on every joint, End Sites on leaves.
// Our reader recognises that skeleton by its joint names and converts the rotations back
// directly (no retargeting).
#pragma once
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/source_motion.h"

namespace sinc {

enum BvhChannel {
  BVH_X_POSITION = 0, BVH_Y_POSITION, BVH_Z_POSITION,
  BVH_X_ROTATION, BVH_Y_ROTATION, BVH_Z_ROTATION
};

struct BvhJoint {
  std::string name;
  int parent = -1;                    // index into BvhFile::joints, -1 for a root
  Vec3 offset = Vec3::Zero();         // file units
  std::vector<BvhChannel> channels;   // in file order
  int first_channel = 0;              // column of channels[0] within a frame line
  bool has_end_site = false;
  Vec3 end_site = Vec3::Zero();       // file units
};

struct BvhFile {
  std::string path;                   // for error messages
  std::vector<BvhJoint> joints;       // file (depth-first) order; parents precede children
  int channels_per_frame = 0;
  int frames = 0;
  double frame_time = 0.0;            // seconds
  std::vector<double> values;         // frames * channels_per_frame, as in the file (degrees)

  double value(int t, int column) const {
    return values[static_cast<size_t>(t) * channels_per_frame + column];
  }
  int index(const std::string& name) const;  // -1 if absent
};

// Parses a BVH file / BVH text. Throws sinc::Error naming the file and line on any syntax
// error, missing or non-numeric value, non-finite number, or a Frames: count the data
// does not fill. `path` in bvh_parse_text is only used in messages.
BvhFile bvh_parse(const std::string& path);
BvhFile bvh_parse_text(const std::string& text, const std::string& path);

// Metres per file unit (1, 0.01 or 0.001), from the extent of the frame-0 pose.
double bvh_unit_scale(const BvhFile& bvh);
// Frames per second: 1 / Frame Time, snapped to a whole number when within 0.01%.
double bvh_fps(const BvhFile& bvh);
// Local rotation of joint j at frame t: the product of its rotation channels in file order.
Mat3 bvh_local_rotation(const BvhFile& bvh, int t, int j);
// Local translation of joint j at frame t in file units (offset and position channels,
// combined as described at the top of this file).
Vec3 bvh_local_translation(const BvhFile& bvh, int t, int j);
// Forward kinematics of every joint: world positions in metres, Y up.
// with_end_sites: each End Site also becomes a point "<joint>/end" (child of its joint), for
// rigs whose wrists, toes or head tops exist only as End Sites (ReActIdle's forearm.L/end).
SourceMotion bvh_to_source_motion(const BvhFile& bvh, bool with_end_sites = false);
// read = parse + forward kinematics.
SourceMotion read_bvh(const std::string& path);

// True when the file carries the SMPL skeleton our writer produces (all 22 body joint
// names, SMPL parent structure).
bool bvh_is_smpl(const BvhFile& bvh);
// Direct conversion of an SMPL-skeleton BVH to a Motion (22 joints, or 24 when both hands
// are present). Throws sinc::Error when bvh_is_smpl is false.
Motion bvh_to_smpl_motion(const BvhFile& bvh);

// Writes an SMPL motion (22 or 24 joints) as BVH. Throws sinc::Error on an invalid motion
// or an unwritable path.
void save_bvh(const Motion& m, const std::string& path);
std::string bvh_write_text(const Motion& m);

}  // namespace sinc
