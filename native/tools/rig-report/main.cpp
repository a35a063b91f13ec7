// sinc-rig-report [--motion FILE.npz|.bvh ...]: retargets SMPL motions onto the real skeletons of
// ../shared/data (CMU CC_Base, HDM05 ASF, Bandai-Namco, each in its file's rest pose) and onto
// SMPL, and prints per rig and motion the mean / max angle between SMPL and rig bone directions
// and the feet: mean lowest foot-joint height above the rig's floor against the SMPL motion's
// (scaled), and the lowest over the motion. Without --motion: a real Bandai-Namco walk.
// Data from $SINC_DATA_CACHE (default build/data-cache). Docs: docs/RETARGET.md.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sinc/error.h"
#include "sinc/io_amc.h"
#include "sinc/io_bvh.h"
#include "sinc/load.h"
#include "sinc/rig_retarget.h"
#include "../tool_cli.h"

using namespace sinc;

int main(int argc, char** argv) {
  std::vector<std::string> motions;
  CLI::App app{"Retargets SMPL motions onto the real skeletons of ../shared/data and onto SMPL and prints "
               "per rig and motion the bone-direction angles and the feet (docs/RETARGET.md).", "sinc-rig-report"};
  app.add_option("--motion", motions, "FILE.npz|.bvh (repeatable; default: a real Bandai-Namco walk)");
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-rig-report", [&]() {
    const char* env = std::getenv("SINC_DATA_CACHE");
    const std::string cache = env && *env ? env : "build/data-cache";
    if (motions.empty())
      motions.push_back(cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh");
    struct Target { std::string label; Rig rig; };
    std::vector<Target> rigs;
    rigs.push_back({"CMU CC_Base (007_03.bvh, frame 0: T-pose)",
                    rig_from_source_skeleton(read_bvh(cache + "/cmu-subset/cmu/subjects/007/007_03.bvh"), 0)});
    rigs.push_back({"HDM05 ASF (HDM_mm.asf rest pose)",
                    rig_from_source_skeleton(asf_rest_pose(read_asf(cache + "/hdm05-subset/hdm05/test/3/HDM_mm.asf")), 0)});
    rigs.push_back({"Bandai-Namco (walk_normal_001.bvh, frame 0)",
                    rig_from_source_skeleton(read_bvh(cache + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"), 0)});
    std::printf("| rig | map | motion | frames | bones | mean angle ° | max angle ° | scale | lowest foot: rig / SMPL (m) | min foot (m) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& path : motions) {
      const Motion motion = load_motion_file(path);
      const std::string name = path.substr(path.find_last_of('/') + 1);
      for (const Target& t : rigs) {
        const RigMap map = detect_rig_map(t.rig);
        const RigMotion r = retarget_to_rig(motion, t.rig, map);
        const RigRetargetQuality q = rig_retarget_quality(motion, t.rig, map, r);
        std::printf("| %s | %s | %s | %d | %d | %.3f | %.3f | %.3f | %.3f / %.3f | %.3f |\n", t.label.c_str(),
                    map.name.c_str(), name.c_str(), r.frames, q.bones_compared, q.mean_angle_deg, q.max_angle_deg,
                    r.scale, q.mean_lowest_foot, q.smpl_mean_lowest_foot, q.min_foot_height);
      }
    }
    return 0;
  });
}
