// One entry point for motion files: format by extension, skeleton by joint names.
//
//   Motion m = load_motion_file("take.bvh");     // any known mocap skeleton -> SMPL-22
//   Motion a = load_motion_file("clip.npz");     // AMASS-style npz
//   Motion h = load_motion_file("HDM_bd_squat1Reps_001_120.amc");  // finds HDM_bd.asf beside it
#pragma once
#include <string>

#include "sinc/motion.h"
#include "sinc/retarget.h"
#include "sinc/rig_retarget.h"

namespace sinc {

// BVH -> SMPL: our own SMPL-skeleton BVH converts directly; any other skeleton is detected
// (detect_joint_map) and retargeted. target_fps > 0 resamples; 0 keeps the file's rate.
Motion load_bvh_smpl(const std::string& path, double target_fps = 0.0);
// ASF/AMC -> SMPL (HDM05 skeleton), 120 fps source unless `source_fps` says otherwise.
Motion load_amc_smpl(const std::string& asf_path, const std::string& amc_path, double target_fps = 0.0,
                     double source_fps = 120.0);
// A DeepMimic clip on its character file (sinc/io_deepmimic.h) -> SMPL.
Motion load_deepmimic_smpl(const std::string& motion_path, const std::string& character_path, double target_fps = 0.0);
// One animation of a glTF file (sinc/io_gltf.h) -> SMPL.
Motion load_gltf_smpl(const std::string& path, const std::string& animation, double target_fps = 0.0);
// The Acclaim skeleton for an AMC file: <dir>/HDM_<actor>.asf for HDM05 names
// (HDM_<actor>_..._<fps>.amc), else the only .asf in the AMC's folder. Throws if none.
std::string find_asf_for_amc(const std::string& amc_path);
// The file's extension in lower case, with its dot (".bvh" for "Take.BVH"; "" without one).
std::string lower_extension(const std::string& path);
// Dispatch on the extension (case-insensitive): .bvh, .npz, .amc (rate from an HDM05-style
// name ending in _<fps>, else 120). Throws sinc::Error for anything else.
Motion load_motion_file(const std::string& path);
// A skeleton file as a rig (rig_from_source_skeleton), by extension (case-insensitive): .bvh,
// .asf (its rest pose; frame is ignored), .amc (with the .asf that find_asf_for_amc finds).
// Throws Error naming the file.
Rig rig_from_skeleton_file(const std::string& path, int frame = 0);

}  // namespace sinc
