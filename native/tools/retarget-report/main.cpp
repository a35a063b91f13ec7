// sinc-retarget-report [--limit N] [--per-file] [--per-bone] <files or folders...>
// Retargets every .bvh / .amc (HDM05: HDM_<actor>.asf beside it) to SMPL-22 and prints the
// quality per dataset (joint map): mean angle between SMPL and source bone directions over
// all frames and bones, the worst bones, and foot heights in standing clips (pelvis moving
// less than 0.5 m horizontally and 0.15 m vertically over the clip).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/kinematics.h"
#include "sinc/load.h"
#include "sinc/retarget.h"
#include "sinc/skeleton.h"
#include "../tool_cli.h"

namespace fs = std::filesystem;
using namespace sinc;

namespace {

struct DatasetStats {
  int files = 0, failures = 0;
  long frames = 0;
  double angle_sum = 0;        // frame-weighted
  double angle_max = 0;
  double position_sum = 0;     // frame-weighted
  std::array<double, kNumBodyJoints> bone_sum{};
  int standing = 0;
  long standing_frames = 0;
  double standing_lowest_sum = 0;   // per-frame lowest foot, summed
  double standing_lowest_max = 0;   // worst per-frame lowest foot (most floating)
  int tpose_dropped = 0;
};

bool is_standing(const RetargetResult& r) {
  const Motion& m = r.motion;
  Vec3 lo = m.translation(0), hi = lo;
  for (int t = 0; t < m.frames(); ++t) {
    lo = lo.cwiseMin(m.translation(t));
    hi = hi.cwiseMax(m.translation(t));
  }
  const Vec3 range = hi - lo;
  return std::hypot(range.x(), range.y()) < 0.5 && range.z() < 0.15;
}

// The per-frame lowest ankle/foot joint, at its highest over the clip: how far feet float.
double highest_lowest_foot(const Motion& m) {
  const std::vector<Vec3> P = forward_kinematics(m, kNumBodyJoints);
  double worst = -1e9;
  for (int t = 0; t < m.frames(); ++t) {
    double lowest = 1e9;
    for (int j : {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT})
      lowest = std::min(lowest, P[static_cast<size_t>(t) * kNumBodyJoints + j].z());
    worst = std::max(worst, lowest);
  }
  return worst;
}

void collect(const fs::path& p, std::vector<std::string>* out) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".bvh" || ext == ".amc") found.push_back(e.path().string());
    }
    std::sort(found.begin(), found.end());
    out->insert(out->end(), found.begin(), found.end());
  } else {
    out->push_back(p.string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  long limit = -1;
  bool per_file = false, per_bone = false;
  std::vector<std::string> inputs, files;
  CLI::App app{"Retargets every .bvh / .amc to SMPL-22 and prints the quality per joint map: bone-direction "
               "angles, the worst bones, and foot heights in standing clips.", "sinc-retarget-report"};
  app.add_option("inputs", inputs, "files or folders")->required();
  app.add_option("--limit", limit, "N files per joint map (-1: all)")->capture_default_str();
  app.add_flag("--per-file", per_file, "one line per file");
  app.add_flag("--per-bone", per_bone, "every bone, not the worst five");
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  for (const std::string& a : inputs) collect(a, &files);
  if (files.empty()) {
    std::fprintf(stderr, "sinc-retarget-report: no .bvh or .amc file in the inputs\n");
    return 2;
  }
  std::map<std::string, DatasetStats> stats;
  std::map<std::string, long> used;
  for (const std::string& path : files) {
    try {
      SourceMotion sm;
      if (fs::path(path).extension() == ".amc") sm = read_asf_amc(find_asf_for_amc(path), path);
      else sm = read_bvh(path);
      const JointMap& map = detect_joint_map(sm.skeleton);
      if (limit >= 0 && used[map.name] >= limit) continue;
      ++used[map.name];
      const RetargetResult r = retarget_to_smpl(sm, map);
      const RetargetQuality q = retarget_quality(r);
      DatasetStats& s = stats[map.name];
      ++s.files;
      s.frames += q.frames;
      s.angle_sum += q.mean_angle_deg * q.frames;
      s.angle_max = std::max(s.angle_max, q.max_angle_deg);
      s.position_sum += q.mean_position_error * q.frames;
      for (int j = 1; j < kNumBodyJoints; ++j) s.bone_sum[j] += q.bone_mean_deg[j] * q.frames;
      s.tpose_dropped += r.first_frame;
      const bool standing = is_standing(r);
      if (standing) {
        ++s.standing;
        s.standing_frames += q.frames;
        s.standing_lowest_sum += q.mean_lowest_foot * q.frames;
        // Per-frame lowest foot: the worst frame = how far the feet ever float.
        s.standing_lowest_max = std::max(s.standing_lowest_max, highest_lowest_foot(r.motion));
      }
      if (per_file)
        std::printf("%s  %s  frames %d  angle mean %.2f max %.1f deg  pos err %.3f m  lowest foot mean %.3f m%s%s\n",
                    path.c_str(), map.name.c_str(), q.frames, q.mean_angle_deg, q.max_angle_deg,
                    q.mean_position_error, q.mean_lowest_foot, standing ? "  standing" : "",
                    r.first_frame ? "  (T-pose frame dropped)" : "");
    } catch (const Error& e) {
      std::fprintf(stderr, "FAILED %s\n", e.what());
      ++stats["(failed)"].failures;
    }
  }
  for (const auto& [name, s] : stats) {
    if (s.files == 0) {
      std::printf("%s: %d files failed\n", name.c_str(), s.failures);
      continue;
    }
    const double F = static_cast<double>(s.frames);
    std::printf("%s: %d files, %ld frames\n", name.c_str(), s.files, s.frames);
    std::printf("  bone direction error: mean %.3f deg, max %.1f deg\n", s.angle_sum / F, s.angle_max);
    std::printf("  joint position error (SMPL vs scaled source points): mean %.3f m\n", s.position_sum / F);
    if (s.standing)
      std::printf("  standing clips: %d (%ld frames): lowest foot joint per frame mean %.4f m, worst frame %.4f m\n",
                  s.standing, s.standing_frames, s.standing_lowest_sum / s.standing_frames, s.standing_lowest_max);
    else
      std::printf("  standing clips: none\n");
    if (s.tpose_dropped) std::printf("  leading T-pose frames dropped: %d\n", s.tpose_dropped);
    std::vector<std::pair<double, int>> bones;
    for (int j = 1; j < kNumBodyJoints; ++j) bones.push_back({s.bone_sum[j] / F, j});
    std::sort(bones.rbegin(), bones.rend());
    const size_t shown = per_bone ? bones.size() : 5;
    std::printf("  %s bones:", per_bone ? "all" : "worst");
    for (size_t k = 0; k < shown && k < bones.size(); ++k)
      std::printf(" %s->%s %.2f", smpl_joint_names()[smpl_parents()[bones[k].second]],
                  smpl_joint_names()[bones[k].second], bones[k].first);
    std::printf("\n");
  }
  return 0;
}
