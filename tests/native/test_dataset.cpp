// Dataset file format, labels, split assignment and the builder (on a fixture tree with
// synthetic motions, then on the real archives when they are unpacked).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "sinc/dataset.h"
#include "sinc/dataset_builder.h"
#include "sinc/dataset_labels.h"
#include "sinc/error.h"
#include "sinc/log.h"

using namespace sinc;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path p = fs::path(testing::TempDir()) / ("sinc_test_dataset_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Motion synthetic_motion(int frames, double fps, double phase) {
  Motion m(frames, fps);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < m.num_joints; ++j)
      m.set_axis_angle(t, j, Vec3(0.1 * std::sin(phase + 0.1 * t + j), 0.05 * j, -0.2 * std::cos(0.3 * t)));
    m.set_translation(t, Vec3(0.01 * t, phase, 0.9 + 0.01 * std::sin(t)));
  }
  return m;
}

Dataset small_dataset() {
  Dataset d;
  d.fps = 20;
  const char* splits[] = {"train", "val", "test"};
  for (int i = 0; i < 3; ++i) {
    Clip c;
    c.id = "bandai2/take_" + std::to_string(i);
    c.dataset = "bandai2";
    c.source = "data/take_" + std::to_string(i) + ".bvh";
    c.split = splits[i];
    c.content = "wave-right-hand";
    c.style = i == 1 ? "" : "exhausted";
    c.texts = {"wave with the right hand", "wave the right hand \xC3\xA9"};
    c.parts.set(PART_RIGHT_ARM);
    c.motion = synthetic_motion(30 + 10 * i, 20, i);
    d.clips.push_back(c);
  }
  return d;
}

std::string data_cache() {
  const char* env = std::getenv("SINC_DATA_CACHE");
  return env && *env ? env : SINC_SOURCE_DIR "/build/data-cache";
}

}  // namespace

// ---------------- file format ----------------

TEST(DatasetFile, RoundTrip) {
  fs::path dir = fresh_dir("roundtrip");
  Dataset d = small_dataset();
  dataset_save(d, (dir / "d.bin").string());
  Dataset e = dataset_load((dir / "d.bin").string());
  ASSERT_EQ(e.clips.size(), d.clips.size());
  EXPECT_EQ(e.fps, 20);
  for (size_t i = 0; i < d.clips.size(); ++i) {
    const Clip &a = d.clips[i], &b = e.clips[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.dataset, b.dataset);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.split, b.split);
    EXPECT_EQ(a.content, b.content);
    EXPECT_EQ(a.style, b.style);
    EXPECT_EQ(a.texts, b.texts);
    EXPECT_EQ(a.parts, b.parts);
    EXPECT_EQ(a.motion.fps, b.motion.fps);
    EXPECT_EQ(a.motion.num_joints, b.motion.num_joints);
    ASSERT_EQ(a.motion.poses.size(), b.motion.poses.size());
    ASSERT_EQ(a.motion.trans.size(), b.motion.trans.size());
    for (size_t k = 0; k < a.motion.poses.size(); ++k) EXPECT_NEAR(a.motion.poses[k], b.motion.poses[k], 1e-6);
    for (size_t k = 0; k < a.motion.trans.size(); ++k) EXPECT_NEAR(a.motion.trans[k], b.motion.trans[k], 1e-6);
  }
  EXPECT_FALSE(fs::exists(dir / "d.bin.tmp"));
}

TEST(DatasetFile, EveryTruncationIsAClearError) {
  fs::path dir = fresh_dir("truncated");
  dataset_save(small_dataset(), (dir / "d.bin").string());
  const std::string bytes = read_bytes(dir / "d.bin");
  for (size_t cut : {size_t(0), size_t(5), size_t(8), size_t(23), size_t(24), size_t(40), bytes.size() / 2, bytes.size() - 1}) {
    write_file(dir / "t.bin", bytes.substr(0, cut));
    try {
      dataset_load((dir / "t.bin").string());
      ADD_FAILURE() << "no error for a file cut at " << cut;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("t.bin"), std::string::npos) << e.what();
    }
  }
}

TEST(DatasetFile, CorruptionIsDetected) {
  fs::path dir = fresh_dir("corrupt");
  dataset_save(small_dataset(), (dir / "d.bin").string());
  std::string bytes = read_bytes(dir / "d.bin");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x5A);
  write_file(dir / "c.bin", flipped);
  EXPECT_THROW(dataset_load((dir / "c.bin").string()), Error);

  std::string magic = bytes;
  magic[0] = 'X';
  write_file(dir / "m.bin", magic);
  try {
    dataset_load((dir / "m.bin").string());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("SINCDATA"), std::string::npos);
  }
  std::string version = bytes;
  version[8] = 99;
  write_file(dir / "v.bin", version);
  try {
    dataset_load((dir / "v.bin").string());
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos);
  }
  write_file(dir / "extra.bin", bytes + "junk");
  EXPECT_THROW(dataset_load((dir / "extra.bin").string()), Error);
  EXPECT_THROW(dataset_load((dir / "missing.bin").string()), Error);
}

TEST(DatasetFile, SaveRejectsBadClips) {
  fs::path dir = fresh_dir("badsave");
  Dataset d = small_dataset();
  d.clips[1].split = "training";
  EXPECT_THROW(dataset_save(d, (dir / "a.bin").string()), Error);
  d = small_dataset();
  d.clips[0].texts.clear();
  EXPECT_THROW(dataset_save(d, (dir / "b.bin").string()), Error);
  d = small_dataset();
  d.clips[2].motion.trans[4] = std::nan("");
  EXPECT_THROW(dataset_save(d, (dir / "c.bin").string()), Error);
  EXPECT_FALSE(fs::exists(dir / "a.bin"));
}

TEST(DatasetFile, SplitSelectsClips) {
  Dataset d = small_dataset();
  ASSERT_EQ(d.split("train").size(), 1u);
  EXPECT_EQ(d.split("train")[0]->id, "bandai2/take_0");
  EXPECT_EQ(d.split("val")[0]->id, "bandai2/take_1");
  EXPECT_EQ(d.split("test")[0]->id, "bandai2/take_2");
  EXPECT_EQ(d.split("all").size(), 3u);
  EXPECT_THROW(d.split("training"), Error);
}

// ---------------- labels ----------------

TEST(DatasetLabels, Bandai) {
  ActionLabels a = bandai_labels("dataset-2_wave-right-hand", "dataset-2_exhausted");
  EXPECT_EQ(a.content, "wave-right-hand");
  EXPECT_EQ(a.style, "exhausted");
  ASSERT_GE(a.texts.size(), 4u);
  EXPECT_EQ(a.texts[0], "wave with the right hand in an exhausted way");
  EXPECT_EQ(a.texts[1], "wave with the right hand");
  EXPECT_EQ(a.parts, part_set_from_names({"right_arm"}));

  ActionLabels w = bandai_labels("walk-turn-left", "normal");
  EXPECT_EQ(w.texts[0], "walk and turn left");
  for (const auto& t : w.texts) EXPECT_EQ(t.find("normal"), std::string::npos) << t;
  EXPECT_EQ(w.parts, part_set_from_names({"global", "left_leg", "right_leg"}));
  EXPECT_EQ(bandai_labels("walk-back", "elderly").texts[0], "walk backwards like an elderly person");
  EXPECT_EQ(bandai_labels("raise-up-both-hands", "happy").texts[1], "raise both hands");
  EXPECT_EQ(bandai_labels("raise-up-both-hands", "happy").parts, part_set_from_names({"left_arm", "right_arm"}));
  EXPECT_EQ(bandai_labels("dance-long", "normal").parts.count(), 6);
  EXPECT_THROW(bandai_labels("moonwalk", "normal"), Error);
  EXPECT_THROW(bandai_labels("walk", "sleepy"), Error);
  for (const std::string& c : bandai_known_contents()) {
    ActionLabels l = bandai_labels(c, "active");
    EXPECT_FALSE(l.parts.empty()) << c;
    std::set<std::string> unique(l.texts.begin(), l.texts.end());
    EXPECT_EQ(unique.size(), l.texts.size()) << c << ": repeated sentences";
  }
}

TEST(DatasetLabels, Hdm05) {
  EXPECT_EQ(hdm05_class_from_filename("HDM_bd_kickLFront1Reps_003_120.amc"), "kickLFront1Reps");
  EXPECT_EQ(hdm05_actor_from_filename("/x/y/HDM_tr_squat1Reps_040_120.amc"), "tr");
  EXPECT_THROW(hdm05_class_from_filename("squat.amc"), Error);
  EXPECT_EQ(hdm05_labels("kickLFront1Reps").texts[0], "kick forward with the left leg");
  EXPECT_EQ(hdm05_labels("kickLFront1Reps").parts, part_set_from_names({"left_leg"}));
  // the plain words a user types for a kick reach HDM05's front kicks too (not only Bandai's 4)
  const auto kick_texts = hdm05_labels("kickLFront1Reps").texts;
  EXPECT_NE(std::find(kick_texts.begin(), kick_texts.end(), "do a kick"), kick_texts.end());
  EXPECT_EQ(hdm05_labels("throwBasketball").texts[0], "throw a basketball");
  EXPECT_EQ(hdm05_labels("lieDownFloor").parts.count(), 6);
  EXPECT_EQ(hdm05_known_classes().size(), 11u);
  EXPECT_THROW(hdm05_labels("cartwheel"), Error);
}

TEST(DatasetLabels, Cmu) {
  ActionLabels w = cmu_labels("walk", {"A person walks forward."});
  EXPECT_EQ(w.content, "walk");
  EXPECT_EQ(w.texts[0], "walk");
  EXPECT_EQ(w.texts[1], "A person walks forward.");
  EXPECT_EQ(w.parts, part_set_from_names({"global", "left_leg", "right_leg"}));
  ActionLabels p = cmu_labels("playground - forward jumps, turn around", {});
  EXPECT_EQ(p.content, "jump");
  EXPECT_EQ(p.texts[0], "jump forward and turn around on the playground");
  ActionLabels d = cmu_labels("dance - expressive arms, pirouette", {});
  EXPECT_EQ(d.content, "dance");
  EXPECT_EQ(d.texts[0], "dance, move the arms expressively and do a pirouette");
  EXPECT_EQ(cmu_labels("walk, shake hands (2 subjects - subject A)", {}).texts[0], "walk and shake hands");
  ActionLabels o = cmu_labels("range of motion", {});
  EXPECT_EQ(o.content, "other");
  EXPECT_EQ(o.parts.count(), 6);
  EXPECT_THROW(cmu_labels("", {}), Error);
}

// ---------------- splits ----------------

TEST(DatasetSplit, StratifiedDeterministicByGroup) {
  std::vector<std::string> groups, forced;
  for (int i = 0; i < 100; ++i) groups.push_back("bandai2/walk");
  for (int i = 0; i < 30; ++i) groups.push_back("bandai2/run");
  for (int i = 0; i < 3; ++i) groups.push_back("bandai1/kick");
  groups.push_back("cmu/other");
  forced.assign(groups.size(), "");
  auto s = assign_splits(groups, forced, 0.8, 0.1, 2023);
  EXPECT_EQ(s, assign_splits(groups, forced, 0.8, 0.1, 2023));
  EXPECT_NE(s, assign_splits(groups, forced, 0.8, 0.1, 7));
  std::map<std::string, std::map<std::string, int>> count;
  for (size_t i = 0; i < s.size(); ++i) count[groups[i]][s[i]]++;
  EXPECT_EQ(count["bandai2/walk"]["train"], 80);
  EXPECT_EQ(count["bandai2/walk"]["val"], 10);
  EXPECT_EQ(count["bandai2/walk"]["test"], 10);
  EXPECT_EQ(count["bandai2/run"]["train"], 24);
  EXPECT_EQ(count["bandai2/run"]["val"], 3);
  EXPECT_EQ(count["bandai1/kick"]["train"], 1);
  EXPECT_EQ(count["bandai1/kick"]["val"], 1);
  EXPECT_EQ(count["bandai1/kick"]["test"], 1);
  EXPECT_EQ(count["cmu/other"]["train"], 1);
}

TEST(DatasetSplit, ForcedTestStaysAndTheRestSplitsTrainVal) {
  std::vector<std::string> groups(27, "hdm05/squat1Reps"), forced(27, "");
  for (int i = 18; i < 27; ++i) forced[i] = "test";
  auto s = assign_splits(groups, forced, 0.8, 0.1, 1);
  int train = 0, val = 0;
  for (int i = 0; i < 18; ++i) {
    EXPECT_NE(s[i], "test");
    train += s[i] == "train";
    val += s[i] == "val";
  }
  for (int i = 18; i < 27; ++i) EXPECT_EQ(s[i], "test");
  EXPECT_EQ(val, 2);
  EXPECT_EQ(train, 16);
  EXPECT_THROW(assign_splits(groups, forced, 0.9, 0.2, 1), Error);
}

// ---------------- builder on a fixture tree ----------------

namespace {
// A small tree laid out like the archives, with placeholder motion files.
fs::path make_fixture_tree() {
  fs::path root = fresh_dir("tree");
  fs::path b = root / "bandai-namco-2" / "Bandai-Namco-Research-Motiondataset-2";
  write_file(b / "cfg" / "content_label.txt", "dataset-2_walk\ndataset-2_wave-right-hand");  // no final newline, as shipped
  write_file(b / "cfg" / "style_label.txt", "dataset-2_active\ndataset-2_normal\n");
  for (int i = 0; i < 10; ++i) {
    std::string name = "dataset-2_walk_active_" + std::to_string(100 + i);
    write_file(b / "data" / (name + ".bvh"), "placeholder");
    write_file(b / "data" / (name + ".json"), "{\"content\": 0, \"style\": 0}");
  }
  for (int i = 0; i < 10; ++i) {
    std::string name = "dataset-2_wave-right-hand_normal_" + std::to_string(100 + i);
    write_file(b / "data" / (name + ".bvh"), "placeholder");
    write_file(b / "data" / (name + ".json"), "{\"content\": 1, \"style\": 1}");
  }
  write_file(b / "data" / "dataset-2_bad_index.bvh", "placeholder");
  write_file(b / "data" / "dataset-2_bad_index.json", "{\"content\": 7, \"style\": 0}");
  write_file(b / "data" / "dataset-2_bad_json.bvh", "placeholder");
  write_file(b / "data" / "dataset-2_bad_json.json", "{\"content\": 1,");
  fs::path h = root / "hdm05-subset" / "hdm05";
  write_file(h / "train" / "10" / "HDM_bd.asf", "placeholder");
  write_file(h / "train" / "10" / "HDM_bd_squat1Reps_001_120.amc", "placeholder");
  write_file(h / "train" / "10" / "HDM_bd_squat1Reps_002_120.amc", "placeholder");
  write_file(h / "test" / "10" / "HDM_mm.asf", "placeholder");
  write_file(h / "test" / "10" / "HDM_mm_squat1Reps_037_120.amc", "placeholder");
  write_file(h / "test" / "10" / "HDM_xx_squat1Reps_099_120.amc", "placeholder");  // no HDM_xx.asf
  fs::path c = root / "cmu-subset" / "cmu";
  write_file(c / "cmu-index.csv",
             "\"Subject\",\"Trial #\",\"Motion Description\",\"framerate\"\n"
             "7,3,\"walk\",120\n1,1,\"playground - forward jumps, turn around\",120\n");
  write_file(c / "kitml-sentences-cmu-subjects-1-7.json",
             "{\"02702\": {\"path\": \"CMU/07/07_03_poses\", \"duration\": 3.4, \"annotations\": "
             "[{\"seg_id\": \"02702_0\", \"text\": \"A person walks forward.\", \"start\": 0.0, \"end\": 3.4}]},"
             "\"M02702\": {\"path\": \"M/CMU/07/07_03_poses\", \"duration\": 3.4, \"annotations\": "
             "[{\"text\": \"mirrored copy\"}]}}");
  write_file(c / "subjects" / "007" / "007_03.bvh", "placeholder");
  write_file(c / "subjects" / "001" / "001_01.bvh", "placeholder");
  write_file(c / "subjects" / "001" / "001_99.bvh", "placeholder");  // not in the index
  return root;
}

// Lengths by take: the long CMU take is 25 s (-> 3 chunks), one Bandai take is too short,
// one fails to "load".
Motion fixture_loader(const TakeRef& t, double fps) {
  if (t.id == "bandai2/dataset-2_walk_active_103") throw Error(t.path + ":12: broken on purpose");
  double seconds = 4.0;
  if (t.id == "cmu/001_01") seconds = 25.0;
  if (t.id == "bandai2/dataset-2_walk_active_104") seconds = 0.3;
  return synthetic_motion(static_cast<int>(seconds * fps), fps, static_cast<double>(t.id.size()));
}
}  // namespace

TEST(DatasetBuilder, FixtureTree) {
  fs::path root = make_fixture_tree();
  std::vector<std::string> warnings;
  log_set_callback([&](LogLevel level, const std::string& m) {
    if (level >= SINC_LOG_WARN) warnings.push_back(m);
  });
  DatasetBuildParams p = dataset_build_default_params();
  p.cache_dir = root.string();
  p.datasets = {"bandai2", "hdm05", "cmu"};
  p.loader = fixture_loader;
  p.threads = 3;
  DatasetSummary s;
  Dataset d = build_dataset(p, &s);
  log_set_callback(nullptr);

  // 20 Bandai takes - 1 failed - 1 too short; 3 HDM05; CMU 1 + 3 chunks.
  EXPECT_EQ(s.per_dataset["bandai2"].clips, 18);
  EXPECT_EQ(s.per_dataset["hdm05"].clips, 3);
  EXPECT_EQ(s.per_dataset["cmu"].clips, 4);
  EXPECT_EQ(s.per_dataset["cmu"].takes, 2);
  EXPECT_EQ(s.dropped_short, 1);
  // bad index, bad json, missing asf, missing CMU description, load failure.
  EXPECT_EQ(s.skipped_files, 5);
  EXPECT_EQ(warnings.size(), 5u);
  EXPECT_EQ(d.clips.size(), 25u);
  EXPECT_NEAR(s.total.seconds, 18 * 4 + 3 * 4 + 4 + 25, 1e-9);

  std::map<std::string, const Clip*> by_id;
  for (const Clip& c : d.clips) by_id[c.id] = &c;
  ASSERT_TRUE(by_id.count("cmu/001_01#0") && by_id.count("cmu/001_01#2"));
  for (int k = 0; k < 3; ++k) {
    const Clip* c = by_id["cmu/001_01#" + std::to_string(k)];
    EXPECT_LE(c->motion.seconds(), p.max_seconds);
    EXPECT_GE(c->motion.seconds(), p.min_seconds);
    EXPECT_EQ(c->split, by_id["cmu/001_01#0"]->split);
  }
  const Clip* walk = by_id["cmu/007_03"];
  ASSERT_TRUE(walk);
  EXPECT_EQ(walk->texts, (std::vector<std::string>{"walk", "A person walks forward."}));
  EXPECT_EQ(walk->source, "cmu/subjects/007/007_03.bvh");
  const Clip* wave = by_id["bandai2/dataset-2_wave-right-hand_normal_105"];
  ASSERT_TRUE(wave);
  EXPECT_EQ(wave->content, "wave-right-hand");
  EXPECT_EQ(wave->style, "normal");
  EXPECT_EQ(wave->texts[0], "wave with the right hand");
  EXPECT_EQ(wave->parts, part_set_from_names({"right_arm"}));
  EXPECT_EQ(by_id["hdm05/HDM_mm_squat1Reps_037_120"]->split, "test");
  // Stratified: each Bandai content has train, val and test takes.
  std::map<std::string, std::set<std::string>> splits_of;
  for (const Clip& c : d.clips) splits_of[c.dataset + "/" + c.content].insert(c.split);
  EXPECT_EQ(splits_of["bandai2/walk"].size(), 3u);
  EXPECT_EQ(splits_of["bandai2/wave-right-hand"].size(), 3u);

  // Same input, same output (thread count does not matter).
  p.threads = 1;
  Dataset again = build_dataset(p);
  ASSERT_EQ(again.clips.size(), d.clips.size());
  for (size_t i = 0; i < d.clips.size(); ++i) {
    EXPECT_EQ(again.clips[i].id, d.clips[i].id);
    EXPECT_EQ(again.clips[i].split, d.clips[i].split);
    EXPECT_EQ(again.clips[i].motion.poses, d.clips[i].motion.poses);
  }

  // The summary of the saved file agrees with the build summary.
  dataset_save(d, (root / "d.bin").string());
  DatasetSummary loaded = summarize_dataset(dataset_load((root / "d.bin").string()));
  EXPECT_EQ(loaded.total.clips, s.total.clips);
  EXPECT_EQ(loaded.total.takes, s.total.takes);
  EXPECT_NE(format_summary(loaded).find("bandai2/wave-right-hand"), std::string::npos);
}

TEST(DatasetBuilder, MissingOrUnknownDataset) {
  fs::path root = fresh_dir("empty");
  DatasetBuildParams p = dataset_build_default_params();
  p.cache_dir = root.string();
  p.datasets = {"bandai1"};
  EXPECT_THROW(find_takes(p), Error);
  p.datasets = {"amass"};
  EXPECT_THROW(find_takes(p), Error);
  p.cache_dir = "";
  EXPECT_THROW(find_takes(p), Error);
}

// ---------------- real archives ----------------

TEST(DatasetBuilderReal, EveryTakeIsFoundAndLabelled) {
  const std::string cache = data_cache();
  if (!fs::is_directory(fs::path(cache) / "bandai-namco-2")) GTEST_SKIP() << "no unpacked data in " << cache;
  DatasetBuildParams p = dataset_build_default_params();
  p.cache_dir = cache;
  std::vector<std::string> skipped;
  std::vector<TakeRef> takes = find_takes(p, &skipped);
  EXPECT_TRUE(skipped.empty()) << skipped.front();
  std::map<std::string, int> per_dataset;
  for (const TakeRef& t : takes) per_dataset[t.dataset]++;
  EXPECT_EQ(per_dataset["bandai1"], 174);
  EXPECT_EQ(per_dataset["bandai2"], 2762);
  EXPECT_EQ(per_dataset["hdm05"], 287);
  EXPECT_EQ(per_dataset["cmu"], 61);
  EXPECT_EQ(per_dataset["cmuextra"], 12);   // 13 files, jump.bvh repeats hop.bvh
  EXPECT_EQ(per_dataset["reactidle"], 22);  // 25 takes, 3 acted ones missing upstream
  EXPECT_EQ(per_dataset["deepmimic"], 20);
  EXPECT_EQ(per_dataset["quaternius"], 35);  // 46 animations less the T-pose and in-place loops
}

TEST(DatasetBuilderReal, SmallRealBuild) {
  const std::string cache = data_cache();
  if (!fs::is_directory(fs::path(cache) / "bandai-namco-2")) GTEST_SKIP() << "no unpacked data in " << cache;
  DatasetBuildParams p = dataset_build_default_params();
  p.cache_dir = cache;
  p.limit_per_dataset = 2;
  DatasetSummary s;
  Dataset d = build_dataset(p, &s);
  EXPECT_EQ(s.skipped_files, 0) << (s.skipped.empty() ? "" : s.skipped.front());
  EXPECT_GE(d.clips.size(), 8u);
  for (const Clip& c : d.clips) {
    EXPECT_EQ(c.motion.fps, 20.0);
    EXPECT_EQ(c.motion.num_joints, 22);
    EXPECT_GE(c.motion.seconds(), p.min_seconds - 1e-9);
    EXPECT_LE(c.motion.seconds(), p.max_seconds + 1e-9);
    // Retargeted to SMPL: the pelvis stays at a human height above the floor.
    double z = c.motion.translation(0).z();
    EXPECT_GT(z, 0.1) << c.id;
    EXPECT_LT(z, 1.5) << c.id;
  }
}
