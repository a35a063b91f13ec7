#include "sinc/load.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/io_deepmimic.h"
#include "sinc/io_gltf.h"
#include "sinc/io_npz.h"
#include "sinc/resample.h"

namespace sinc {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace {

Motion at_rate(Motion m, double target_fps) {
  if (target_fps > 0) return resample(m, target_fps);
  check(target_fps == 0, "target fps must be >= 0 (0 keeps the source rate)");
  return m;
}

// AMC files carry no rate; HDM05 names end in it (HDM_bd_squat1Reps_001_120.amc).
double amc_fps_from_name(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  const size_t underscore = stem.rfind('_');
  if (underscore != std::string::npos) {
    const std::string tail = stem.substr(underscore + 1);
    if (!tail.empty() && tail.size() <= 4 && std::all_of(tail.begin(), tail.end(), ::isdigit)) {
      const int fps = std::stoi(tail);
      if (fps >= 10 && fps <= 1000) return fps;
    }
  }
  return 120.0;  // the Acclaim/CMU/HDM05 capture rate
}

}  // namespace

namespace {
// A source motion through the joint map its skeleton matches, to SMPL at target_fps (0: its own).
Motion retargeted(const SourceMotion& sm, const std::string& where, double target_fps) {
  const JointMap* map = nullptr;
  try {
    map = &detect_joint_map(sm.skeleton);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  return at_rate(retarget_to_smpl(sm, *map).motion, target_fps);
}
}  // namespace

Motion load_bvh_smpl(const std::string& path, double target_fps) {
  const BvhFile bvh = bvh_parse(path);
  if (bvh_is_smpl(bvh)) return at_rate(bvh_to_smpl_motion(bvh).with_joints(kNumBodyJoints), target_fps);
  return retargeted(bvh_to_source_motion(bvh, /*with_end_sites=*/true), path, target_fps);
}

Motion load_amc_smpl(const std::string& asf_path, const std::string& amc_path, double target_fps,
                     double source_fps) {
  return retargeted(read_asf_amc(asf_path, amc_path, source_fps), amc_path, target_fps);
}

Motion load_deepmimic_smpl(const std::string& motion_path, const std::string& character_path, double target_fps) {
  return retargeted(read_deepmimic(motion_path, read_deepmimic_character(character_path)), motion_path, target_fps);
}

Motion load_gltf_smpl(const std::string& path, const std::string& animation, double target_fps) {
  const SourceMotion sm = read_gltf_animation(path, animation);
  return retargeted(sm, sm.path, target_fps);
}

std::string find_asf_for_amc(const std::string& amc_path) {
  namespace fs = std::filesystem;
  const fs::path amc(amc_path);
  const fs::path dir = amc.has_parent_path() ? amc.parent_path() : fs::path(".");
  const std::string stem = amc.stem().string();
  // HDM05: HDM_<actor>_<class>_<take>_<fps>.amc next to HDM_<actor>.asf.
  if (stem.rfind("HDM_", 0) == 0) {
    const size_t end = stem.find('_', 4);
    if (end != std::string::npos) {
      const fs::path asf = dir / (stem.substr(0, end) + ".asf");
      if (fs::exists(asf)) return asf.string();
    }
  }
  std::string only;
  int count = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (lower_extension(entry.path().string()) == ".asf") {
      only = entry.path().string();
      ++count;
    }
  }
  check(count == 1, amc_path + ": cannot tell which .asf skeleton belongs to this AMC (" + std::to_string(count) +
                        " .asf files beside it and no HDM_<actor>.asf match)");
  return only;
}

Motion load_motion_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") return load_bvh_smpl(path);
  if (ext == ".npz") return load_npz(path);
  if (ext == ".amc") return load_amc_smpl(find_asf_for_amc(path), path, 0.0, amc_fps_from_name(path));
  throw Error(path + ": unknown motion file type '" + ext + "' (expected .bvh, .npz or .amc)");
}

Rig rig_from_skeleton_file(const std::string& path, int frame) {
  const std::string ext = lower_extension(path);
  if (ext == ".bvh") return rig_from_source_skeleton(read_bvh(path), frame);
  if (ext == ".asf") return rig_from_source_skeleton(asf_rest_pose(read_asf(path)), 0);
  if (ext == ".amc") return rig_from_source_skeleton(read_asf_amc(find_asf_for_amc(path), path), frame);
  throw Error(path + ": not a skeleton file (expected .bvh, .asf or .amc)");
}

}  // namespace sinc
