// Skinned characters (sinc/character.h, sinc/io_character.h): a hand-made skinned glTF turned
// Z up with its bind pose, weights renormalised and tails found; the .sincchar round trip and
// its clear errors; linear blend skinning of a posed bone; the shipped mannequin, reproducible
// from Quaternius' file in ../shared/data, and a real walk retargeted onto it (feet on its
// floor, stance foot planted as SMPL's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sinc/character.h"
#include "sinc/error.h"
#include "sinc/foot_contact.h"
#include "sinc/locomotion_augment.h"
#include "sinc/gait.h"
#include "sinc/io_character.h"
#include "sinc/io_gltf.h"
#include "sinc/load.h"
#include "sinc/metrics.h"
#include "sinc/rotations.h"
#include "sinc/skeleton.h"
#include "test_support.h"

using namespace sinc;
namespace fs = std::filesystem;

namespace {

// A 1 m quad standing on its lower edge: "hip" (joint 0, at the origin) holds the lower two
// vertices, "elbow" (1 m up Y) the upper right one; the upper left one weighs 0.25 / 0.25
// (renormalised to halves). Y up, as glTF.
std::string write_skinned_fixture() {
  const float positions[12] = {-0.5f, 0, 0, 0.5f, 0, 0, 0.5f, 1, 0, -0.5f, 1, 0};
  const unsigned char joints[16] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const float weights[16] = {1, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 0.25f, 0.25f, 0, 0};
  const uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  float ibm[32] = {};
  for (int k = 0; k < 4; ++k) ibm[k * 5] = ibm[16 + k * 5] = 1;
  ibm[16 + 13] = -1;  // the elbow's inverse bind: 1 m down Y (column-major translation)
  const fs::path dir = sinc_test::scratch_dir("character");
  {
    std::ofstream bin(dir / "quad.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.write(reinterpret_cast<const char*>(joints), sizeof joints);
    bin.write(reinterpret_cast<const char*>(weights), sizeof weights);
    bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
    bin.write(reinterpret_cast<const char*>(ibm), sizeof ibm);
  }
  const std::string gltf = R"({
  "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"name": "quad", "mesh": 0, "skin": 0}, {"name": "hip", "children": [2]},
            {"name": "elbow", "translation": [0, 1, 0]}],
  "meshes": [{"name": "Quad", "primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2},
                                               "indices": 3, "material": 0}]}],
  "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}}],
  "skins": [{"joints": [1, 2], "inverseBindMatrices": 4}],
  "buffers": [{"uri": "quad.bin", "byteLength": 268}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 16},
                  {"buffer": 0, "byteOffset": 64, "byteLength": 64}, {"buffer": 0, "byteOffset": 128, "byteLength": 12},
                  {"buffer": 0, "byteOffset": 140, "byteLength": 128}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, 0, 0], "max": [0.5, 1, 0]},
                {"bufferView": 1, "componentType": 5121, "count": 4, "type": "VEC4"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC4"},
                {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
                {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"}]})";
  return sinc_test::write_scratch_text("character", "quad.gltf", gltf);
}

Vec3 vertex(const Character& c, int v) { return Vec3(c.vertices[v * 3], c.vertices[v * 3 + 1], c.vertices[v * 3 + 2]); }

std::string cache_dir() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : std::string(SINC_SOURCE_DIR) + "/build/data-cache";
}

std::string quaternius_gltf() {
  return cache_dir() + "/quaternius-ual/quaternius-ual/glTF/AnimationLibrary_Godot_Standard.gltf";
}

std::string shipped_mannequin() { return std::string(SINC_SOURCE_DIR) + "/models/characters/mannequin.sincchar"; }

// The rig's mapped bone heads as a 22-joint track (SMPL order), for the gait figures.
JointTrack mapped_track(const Rig& rig, const RigMap& map, const RigPose& pose, int frames, double fps) {
  JointTrack t;
  t.fps = fps;
  t.frames = frames;
  t.joints = kNumBodyJoints;
  const size_t B = rig.bones.size();
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < kNumBodyJoints; ++j) t.xyz.push_back(pose.heads[f * B + rig.index(map.bones[j])]);
  return t;
}

}  // namespace

TEST(Character, SkinnedGltfTurnsZUpInItsBindPose) {
  const Character c = character_from_gltf(write_skinned_fixture());
  EXPECT_EQ(c.name, "Quad");
  ASSERT_EQ(c.vertex_count(), 4);
  ASSERT_EQ(c.triangle_count(), 2);
  ASSERT_EQ(c.rig.bones.size(), 2u);
  EXPECT_EQ(c.rig.bones[0].name, "hip");
  EXPECT_EQ(c.rig.bones[1].parent, 0);
  EXPECT_NEAR((c.rig.bones[1].head - Vec3(0, 0, 1)).norm(), 0, 1e-6);            // 1 m up Y is 1 m up Z
  EXPECT_NEAR((c.rig.bones[0].tail - Vec3(0, 0, 1)).norm(), 0, 1e-6);            // reaches its child
  EXPECT_NEAR((c.rig.bones[1].tail - Vec3(0, 0, 1.5)).norm(), 0, 1e-6);          // a leaf: half its parent
  EXPECT_NEAR((c.rig.bones[1].rest.col(1) - Vec3(0, 0, 1)).norm(), 0, 1e-6);     // Y along the bone
  EXPECT_NEAR((vertex(c, 2) - Vec3(0.5, 0, 1)).norm(), 0, 1e-6);
  EXPECT_FLOAT_EQ(c.skin_weights[2 * 4], 1.0f);                                  // 2 renormalised
  EXPECT_FLOAT_EQ(c.skin_weights[3 * 4], 0.5f);
  EXPECT_FLOAT_EQ(c.skin_weights[3 * 4 + 1], 0.5f);
  ASSERT_EQ(c.materials.size(), 1u);
  EXPECT_EQ(c.materials[0].name, "red");
  EXPECT_FLOAT_EQ(c.materials[0].colour[1], 0.0f);
  EXPECT_NEAR(character_height(c), 1.0, 1e-6);
  sinc_test::expect_error_with([&] { character_from_gltf(write_skinned_fixture(), "Body"); },
                               {"quad.gltf", "no skinned mesh named 'Body'"});
}

TEST(Character, FileRoundTripAndClearErrors) {
  Character c = character_from_gltf(write_skinned_fixture());
  c.licence = "CC0 1.0";
  const std::string path = (sinc_test::scratch_dir("character") / "quad.sincchar").string();
  write_character(c, path);
  const Character back = read_character(path);
  EXPECT_EQ(back.licence, "CC0 1.0");
  EXPECT_EQ(back.vertices, c.vertices);
  EXPECT_EQ(back.triangles, c.triangles);
  EXPECT_EQ(back.skin_bones, c.skin_bones);
  EXPECT_EQ(back.skin_weights, c.skin_weights);
  EXPECT_EQ(back.rig.bones[1].name, "elbow");
  EXPECT_NEAR((back.rig.bones[1].rest - c.rig.bones[1].rest).norm(), 0, 1e-12);

  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& name, const std::string& b) {
    return sinc_test::write_scratch_text("character", name, b);
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  sinc_test::expect_error_with([&] { read_character(variant("flipped.sincchar", flipped)); }, {"flipped.sincchar", "CRC"});
  sinc_test::expect_error_with([&] { read_character(variant("short.sincchar", bytes.substr(0, bytes.size() - 40))); },
                               {"short.sincchar"});
  sinc_test::expect_error_with([&] { read_character(variant("magic.sincchar", "GLTF" + bytes.substr(4))); },
                               {"magic.sincchar", "not a SINC character file"});
  sinc_test::expect_error_with([&] { read_character(variant("empty.sincchar", "")); }, {"empty.sincchar"});
  sinc_test::expect_error_with([&] { read_character(path + ".missing"); }, {"cannot open"});
  Character bad = c;
  bad.skin_weights[0] = 0.5f;
  sinc_test::expect_error_with([&] { write_character(bad, path + ".bad"); }, {"vertex 0", "sum to"});
  EXPECT_FALSE(fs::exists(path + ".bad"));
  bad = c;
  bad.triangles[0] = 99;
  sinc_test::expect_error_with([&] { write_character(bad, path + ".bad"); }, {"triangle vertex 99 out of range"});
}

TEST(Character, LinearBlendSkinningFollowsTheBones) {
  const Character c = character_from_gltf(write_skinned_fixture());
  RigMotion r;
  r.frames = 1;
  r.root_bone = 0;
  r.quaternions = {1, 0, 0, 0, 1, 0, 0, 0};
  r.root_location = {0, 0, 0};
  std::vector<Vec3> rest = skin_vertices(c, rig_pose(c.rig, r), 0);
  for (int v = 0; v < 4; ++v) EXPECT_NEAR((rest[v] - vertex(c, v)).norm(), 0, 1e-6) << v;
  // The elbow turns 90 degrees about its own Z (the world's -Y): its right vertex goes up.
  const Quat q(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  r.quaternions = {1, 0, 0, 0, q.w(), q.x(), q.y(), q.z()};
  const std::vector<Vec3> posed = skin_vertices(c, rig_pose(c.rig, r), 0);
  EXPECT_NEAR((posed[0] - vertex(c, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR((posed[2] - Vec3(0, 0, 1.5)).norm(), 0, 1e-6);
  EXPECT_NEAR((posed[3] - Vec3(-0.25, 0, 0.75)).norm(), 0, 1e-6);  // half of each bone's move
  EXPECT_THROW(skin_vertices(c, rig_pose(c.rig, r), 1), Error);
}

TEST(Character, ShippedMannequinIsQuaterniusConverted) {
  const Character c = read_character(shipped_mannequin());
  EXPECT_EQ(c.name, "Mannequin");
  EXPECT_EQ(c.licence, "CC0 1.0");
  EXPECT_EQ(c.vertex_count(), 8547);
  EXPECT_EQ(c.rig.bones.size(), 53u);
  EXPECT_NEAR(character_height(c), 1.83, 0.01);
  const RigMap map = detect_rig_map(c.rig);
  EXPECT_EQ(map.name, "rigify-game");
  auto length = [&](const char* bone) { return (c.rig.bones[c.rig.index(bone)].tail - c.rig.bones[c.rig.index(bone)].head).norm(); };
  EXPECT_NEAR(length("DEF-thigh.L"), 0.40, 0.01);
  EXPECT_NEAR(length("DEF-shin.L"), 0.43, 0.01);
  EXPECT_NEAR(length("DEF-upper_arm.R"), 0.27, 0.01);
  if (!std::ifstream(quaternius_gltf())) GTEST_SKIP() << "quaternius-ual not unpacked";
  const Character fresh = character_from_gltf(quaternius_gltf(), "Mannequin");
  EXPECT_EQ(fresh.vertices, c.vertices);  // the committed file is the source, converted
  EXPECT_EQ(fresh.skin_weights, c.skin_weights);
  EXPECT_EQ(fresh.triangles, c.triangles);
}

TEST(Character, RealWalkOnTheMannequinKeepsItsFeet) {
  const std::string walk_path =
      cache_dir() + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh";
  if (!std::ifstream(walk_path)) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const Motion walk = load_bvh_smpl(walk_path, 20.0);
  const Character c = read_character(shipped_mannequin());
  const RigMap map = detect_rig_map(c.rig);
  const RigMotion r = retarget_to_rig(walk, c.rig, map);
  const RigRetargetQuality q = rig_retarget_quality(walk, c.rig, map, r);
  EXPECT_LT(q.limb_mean_angle_deg, 1.5);  // the leg fit's few degrees; the other limbs exact
  EXPECT_LT(q.mean_angle_deg, 4.0);       // with the torso's own carriage (its neck leans 19 degrees less)
  EXPECT_NEAR(q.mean_lowest_foot, q.smpl_mean_lowest_foot, 0.02);
  const RigPose pose = rig_pose(c.rig, r);
  const GaitFigures rig_gait = gait_figures(mapped_track(c.rig, map, pose, r.frames, walk.fps));
  const GaitFigures smpl_gait = gait_figures(joint_track_from_motion(walk));
  EXPECT_LE(rig_gait.stance_slip, smpl_gait.stance_slip + 0.02);
  // A planted foot stays planted: the walk bent onto a circle and foot-locked, as generation
  // makes it (SMPL slip ~0). Pure bone directions slide the mannequin's foot (its hips are
  // 5 cm wider and its shins relatively longer); the leg fit keeps it.
  const Motion circle = bent_onto_circle(walk, 75.0);
  const Motion locked = foot_lock(circle, foot_contact_labels(joint_track_from_motion(circle)));
  auto slip_on_rig = [&](bool fit) {
    RigRetargetOptions o;
    o.leg_ik = fit;
    const RigMotion m = retarget_to_rig(locked, c.rig, map, o);
    return gait_figures(mapped_track(c.rig, map, rig_pose(c.rig, m), m.frames, locked.fps)).stance_slip;
  };
  const double smpl_slip = gait_figures(joint_track_from_motion(locked)).stance_slip;
  EXPECT_LE(slip_on_rig(true), smpl_slip + 0.02);
  EXPECT_GT(slip_on_rig(false), smpl_slip + 0.02);
  // The skinned sole stays near the floor: its lowest vertex within 3 cm of z = 0 most frames.
  int near_floor = 0;
  for (int t = 0; t < r.frames; t += 5) {
    double low = 1e9;
    for (const Vec3& v : skin_vertices(c, pose, t)) low = std::min(low, v.z());
    near_floor += std::abs(low) < 0.03;
  }
  EXPECT_GE(near_floor, 0.9 * ((r.frames + 4) / 5));
}

TEST(Character, GltfExportReadsBackThroughOurReaders) {
  const std::string walk_path =
      cache_dir() + "/bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh";
  if (!std::ifstream(walk_path)) GTEST_SKIP() << "Bandai-Namco set 2 not unpacked";
  const Motion walk = load_bvh_smpl(walk_path, 20.0).slice(0, 30);
  const Character c = read_character(shipped_mannequin());
  const RigMotion r = retarget_to_rig(walk, c.rig, detect_rig_map(c.rig));
  const std::string path = (sinc_test::scratch_dir("character") / "walk.glb").string();
  write_character_gltf(c, r, path, "walk");
  // The skinned mesh comes back as it went (Z up again, bind pose = rest).
  const Character back = character_from_gltf(path);
  ASSERT_EQ(back.vertex_count(), c.vertex_count());
  ASSERT_EQ(back.rig.bones.size(), c.rig.bones.size());
  double worst = 0;
  for (size_t i = 0; i < c.vertices.size(); ++i) worst = std::max(worst, double(std::abs(back.vertices[i] - c.vertices[i])));
  EXPECT_LT(worst, 1e-5);
  for (size_t b = 0; b < c.rig.bones.size(); ++b)
    EXPECT_LT((back.rig.bones[b].head - c.rig.bones[b].head).norm(), 1e-5) << c.rig.bones[b].name;
  // The animation's node positions are the retargeted pose's bone heads (glTF Y up).
  const SourceMotion sm = read_gltf_animation(path, "walk", walk.fps);
  ASSERT_EQ(sm.frames, walk.frames());
  const RigPose pose = rig_pose(c.rig, r);
  const Mat3 to_y_up = y_up_to_z_up().transpose();
  worst = 0;
  for (int t = 0; t < sm.frames; ++t)
    for (size_t b = 0; b < c.rig.bones.size(); ++b) {
      const int node = sm.skeleton.index(c.rig.bones[b].name);
      ASSERT_GE(node, 0);
      worst = std::max(worst, (sm.at(t, node) - to_y_up * pose.heads[t * c.rig.bones.size() + b]).norm());
    }
  EXPECT_LT(worst, 1e-4);
  sinc_test::expect_error_with([&] { write_character_gltf(c, RigMotion(), path, "x"); }, {"not for this character"});
}
