// Test sets and the evaluation loop: the pairs file format, deterministic and well-formed sets
// (synthetic and, when built, the real dataset), and evaluate() on a tiny untrained model.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "sinc/error.h"
#include "sinc/compose.h"
#include "sinc/eval.h"
#include "sinc/features.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

Clip clip(const std::string& id, const std::string& content, PartSet ps, int joint, double freq, bool walk,
          int frames = 60, const std::string& split = "test") {
  Clip c;
  c.id = id;
  c.dataset = "synthetic";
  c.split = split;
  c.content = content;
  c.parts = ps;
  c.texts = {content == "walk" ? "walk forward" : content == "run" ? "run forward" : content == "wave" ? "wave with the right hand" : "raise the left arm"};
  c.motion = Motion(frames, 20.0);
  for (int t = 0; t < frames; ++t) {
    const double ph = 2 * M_PI * freq * t / 20.0;
    c.motion.set_rotation(t, 0, y_up_to_z_up());
    c.motion.set_axis_angle(t, joint, Vec3(0.8 * std::sin(ph), 0.2, 0.4 * std::cos(ph)));
    if (walk) {
      c.motion.set_axis_angle(t, 1, Vec3(0.5 * std::sin(ph), 0, 0));
      c.motion.set_axis_angle(t, 2, Vec3(-0.5 * std::sin(ph), 0, 0));
    }
    c.motion.set_translation(t, Vec3(0.0, walk ? -0.05 * t : 0.0, 0.9));
  }
  return c;
}

Dataset synthetic_dataset() {
  const PartSet loco = part_set_from_names({"global", "left_leg", "right_leg"});
  Dataset d;
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i);
    d.clips.push_back(clip("walk_" + n, "walk", loco, 4, 1.0 + 0.1 * i, true, 50 + 10 * i));
    d.clips.push_back(clip("run_" + n, "run", loco, 5, 2.0 + 0.1 * i, true, 45 + 5 * i));
    d.clips.push_back(clip("wave_" + n, "wave", part_set_from_names({"right_arm"}), 17, 2.0, false, 40 + 20 * i));
    d.clips.push_back(clip("raise_" + n, "raise", part_set_from_names({"left_arm"}), 16, 0.5, false, 70));
  }
  d.clips.push_back(clip("walk_train", "walk", loco, 4, 1.0, true, 60, "train"));
  d.clips.push_back(clip("walk_short", "walk", loco, 4, 1.0, true, 10));  // 0.5 s: skipped
  return d;
}

std::vector<std::string> ids(const std::vector<EvalItem>& items) {
  std::vector<std::string> out;
  for (const auto& it : items) out.push_back(it.id);
  return out;
}

TEST(EvalPairsFile, ParsesTheTrainingFormat) {
  const ContentPairs p = content_pairs_parse("# comment\nrun wave-right-hand\n\n walk,raise  # tail\nsquat\tgrab\n", "x.txt");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], std::make_pair(std::string("run"), std::string("wave-right-hand")));
  EXPECT_EQ(p[1], std::make_pair(std::string("walk"), std::string("raise")));
  EXPECT_EQ(p[2], std::make_pair(std::string("squat"), std::string("grab")));
}

TEST(EvalPairsFile, BadLinesNameFileAndLine) {
  for (const char* bad : {"run\n", "a b c\n", "walk walk\n"}) {
    try {
      content_pairs_parse(std::string("ok pair\n") + bad, "pairs.txt");
      FAIL() << "accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("pairs.txt:2"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(content_pairs_read("/nonexistent/pairs.txt"), Error);
}

TEST(EvalPairsFile, ShippedListIsValid) {
  const ContentPairs p = content_pairs_read(SINC_SOURCE_DIR "/models/unseen-pairs.txt");
  EXPECT_GE(p.size(), 3u);
}

TEST(EvalSets, SingleUsesTestClipsOnlyAndIsSeeded) {
  const Dataset d = synthetic_dataset();
  EvalSetParams p = eval_set_params_default();
  const auto a = eval_set_build(d, EVAL_SET_SINGLE, p);
  EXPECT_EQ(a.size(), 16u);  // not the train clip, not the 0.5 s clip
  for (const auto& it : a) {
    EXPECT_NE(it.id, "walk_train");
    EXPECT_NE(it.id, "walk_short");
    EXPECT_EQ(it.actions.size(), 1u);
  }
  EXPECT_EQ(ids(a), ids(eval_set_build(d, EVAL_SET_SINGLE, p)));
  p.seed = 5;
  EXPECT_NE(ids(a), ids(eval_set_build(d, EVAL_SET_SINGLE, p)));
}

TEST(EvalSets, LimitIsAPrefixOfTheFullDraw) {
  const Dataset d = synthetic_dataset();
  EvalSetParams p = eval_set_params_default();
  p.pair_count = 20;
  for (EvalSet s : {EVAL_SET_SINGLE, EVAL_SET_PAIRS}) {
    const auto full = ids(eval_set_build(d, s, p));
    EvalSetParams q = p;
    q.limit = 5;
    const auto head = ids(eval_set_build(d, s, q));
    ASSERT_EQ(head.size(), 5u);
    EXPECT_EQ(head, std::vector<std::string>(full.begin(), full.begin() + 5));
  }
}

TEST(EvalSets, PairsAreLowerBodyPlusUpperBodyWithTheirComposite) {
  const Dataset d = synthetic_dataset();
  EvalSetParams p = eval_set_params_default();
  p.pair_count = 30;
  p.max_seconds = 2.5;
  const auto items = eval_set_build(d, EVAL_SET_PAIRS, p);
  EXPECT_EQ(items.size(), 30u);
  std::map<std::string, int> seen;
  for (const auto& it : items) {
    ASSERT_EQ(it.actions.size(), 2u);
    EXPECT_TRUE(it.actions[0] == "walk forward" || it.actions[0] == "run forward") << it.id;
    EXPECT_TRUE(it.actions[1] == "wave with the right hand" || it.actions[1] == "raise the left arm") << it.id;
    EXPECT_EQ(it.text, join_actions(it.actions, TEXT_AT_THE_SAME_TIME));
    EXPECT_LE(it.reference.frames(), 50);  // cropped to max_seconds
    EXPECT_EQ(++seen[it.id], 1) << "duplicate pair " << it.id;
    // The reference walks (legs + trajectory from A).
    const Vec3 d0 = it.reference.translation(0), d1 = it.reference.translation(it.reference.frames() - 1);
    EXPECT_GT((d1 - d0).head<2>().norm(), 0.5) << it.id;
  }
  p.text_template = TEXT_WHILE;
  EXPECT_EQ(eval_set_build(d, EVAL_SET_PAIRS, p)[0].text, join_actions(items[0].actions, TEXT_WHILE));
}

TEST(EvalSets, UnseenDrawsOnlyTheListedPairs) {
  const Dataset d = synthetic_dataset();
  EvalSetParams p = eval_set_params_default();
  p.unseen_pairs = {{"wave", "run"}, {"walk", "nonexistent"}};  // order in the file does not matter
  p.unseen_count = 10;
  const auto items = eval_set_build(d, EVAL_SET_UNSEEN, p);
  EXPECT_EQ(items.size(), 10u);
  for (const auto& it : items) EXPECT_EQ(it.content, "run + wave");
  p.unseen_pairs = {{"walk", "run"}};  // overlapping parts: nothing can be built
  EXPECT_THROW(eval_set_build(d, EVAL_SET_UNSEEN, p), Error);
  p.unseen_pairs.clear();
  EXPECT_THROW(eval_set_build(d, EVAL_SET_UNSEEN, p), Error);
}

TEST(EvalSets, BadParametersAreErrors) {
  const Dataset d = synthetic_dataset();
  EvalSetParams p = eval_set_params_default();
  p.max_seconds = 0.5;
  EXPECT_THROW(eval_set_build(d, EVAL_SET_SINGLE, p), Error);
  EXPECT_THROW(eval_set_build(Dataset{}, EVAL_SET_SINGLE, eval_set_params_default()), Error);
  EXPECT_THROW(eval_set_from_name("doubles"), Error);
}

std::shared_ptr<const WordVectors> tiny_vectors() {
  static auto v = [] {
    std::vector<std::string> words = {"walk", "forward", "run", "wave", "with", "the", "right", "hand", "raise",
                                      "left", "arm", "and", "at", "same", "time", "while", "waving", "raising"};
    std::mt19937_64 rng(7);
    std::normal_distribution<float> n(0.f, 0.5f);
    std::vector<float> vec(words.size() * WordVectors::kDim);
    for (auto& x : vec) x = n(rng);
    return std::make_shared<const WordVectors>(words, vec);
  }();
  return v;
}

Model tiny_model(const Dataset& d, uint64_t seed) {
  ModelConfig c = model_config_default();
  c.latent_dim = 32;
  c.ff_size = 64;
  c.text_layers = c.motion_layers = c.decoder_layers = 1;
  c.max_frames = 100;
  Model m(c, tiny_vectors(), seed);
  std::vector<std::vector<float>> f;
  for (const auto& cl : d.clips) f.push_back(motion_to_features(cl.motion));
  m.set_normalizer(Normalizer::fit(f));
  return m;
}

TEST(Evaluate, ScoresEveryItemWithinRange) {
  at::set_num_threads(1);
  const Dataset d = synthetic_dataset();
  const Model model = tiny_model(d, 1), evaluator = tiny_model(d, 2);
  EvalSetParams sp = eval_set_params_default();
  sp.pair_count = 6;
  const auto items = eval_set_build(d, EVAL_SET_PAIRS, sp);
  const EvalResult r = evaluate(model, &evaluator, items, eval_params_default());
  EXPECT_EQ(r.items, 6);
  EXPECT_EQ(r.per_item.size(), 6u);
  EXPECT_GT(r.positional.ape_global, 0.0);
  EXPECT_TRUE(std::isfinite(r.positional.ave_local));
  EXPECT_GE(r.temos_score, 0.0);
  EXPECT_LE(r.temos_score, 1.0);
  EXPECT_EQ(r.retrieval.queries, 6);
  std::set<std::string> texts;
  for (const auto& it : items) texts.insert(it.text);
  // Fewer than 32 distinct texts: 1 positive + every other distinct text.
  EXPECT_EQ(r.retrieval.candidates, static_cast<int>(texts.size()));
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(r.per_item[i].frames, std::min(items[i].reference.frames(), 100));
    EXPECT_GE(r.per_item[i].retrieval_rank, 1);
    EXPECT_LE(r.per_item[i].retrieval_rank, static_cast<int>(texts.size()));
  }
  // Deterministic: the mean z, fixed negatives.
  const EvalResult again = evaluate(model, &evaluator, items, eval_params_default());
  EXPECT_EQ(again.temos_score, r.temos_score);
  EXPECT_EQ(again.positional.ape_global, r.positional.ape_global);
  EXPECT_THROW(evaluate(model, &evaluator, {}, eval_params_default()), Error);
  EXPECT_TRUE(r.evaluator_scored);
  // Without an evaluator: the same positional and animator numbers, no TEMOS/retrieval.
  const EvalResult bare = evaluate(model, nullptr, items, eval_params_default());
  EXPECT_FALSE(bare.evaluator_scored);
  EXPECT_EQ(bare.positional.ape_global, r.positional.ape_global);
  EXPECT_EQ(bare.positional.ape_part, r.positional.ape_part);
  EXPECT_EQ(bare.animator.jitter, r.animator.jitter);
  EXPECT_EQ(bare.retrieval.queries, 0);
  EXPECT_FALSE(bare.part_scored);  // part scores need the evaluator
  EXPECT_TRUE(r.part_scored);
  const auto singles = eval_set_build(d, EVAL_SET_SINGLE, sp);
  EXPECT_FALSE(evaluate(model, &evaluator, {singles.begin(), singles.begin() + 3}, eval_params_default()).part_scored);
  EXPECT_EQ(bare.per_item.size(), 6u);
}

TEST(Evaluate, ReferencesScoredAsMotionsAreTheCeiling) {
  const Dataset d = synthetic_dataset();
  const Model evaluator = tiny_model(d, 2);
  EvalSetParams sp = eval_set_params_default();
  sp.pair_count = 6;
  const auto items = eval_set_build(d, EVAL_SET_PAIRS, sp);
  std::vector<Motion> refs, firsts;
  for (const auto& it : items) {
    refs.push_back(it.reference);
    firsts.push_back(it.first_action);
    EXPECT_EQ(it.first_action.frames(), it.reference.frames()) << it.id;
    EXPECT_FALSE(it.second_action_joints.empty()) << it.id;  // B's arm/torso joints
  }
  const EvalResult r = evaluate_motions(&evaluator, items, refs, eval_params_default(), "real");
  EXPECT_NEAR(r.positional.ape_global, 0.0, 1e-9);
  EXPECT_NEAR(r.positional.ave_global, 0.0, 1e-9);
  EXPECT_NEAR(r.temos_score, 1.0, 1e-6);
  // A alone keeps A's legs and trajectory but lacks B's arm: only the local error sees it.
  const EvalResult f = evaluate_motions(&evaluator, items, firsts, eval_params_default(), "first");
  EXPECT_NEAR(f.positional.ape_traj, 0.0, 1e-9);
  EXPECT_GT(f.positional.ape_local, 0.01);
  // ... and the error on B's joints sees it more sharply than the all-joint mean
  EXPECT_GT(f.positional.ape_part, f.positional.ape_local);
  EXPECT_NEAR(r.positional.ape_part, 0.0, 1e-9);
  EXPECT_EQ(r.positional.part_sequences, static_cast<int>(items.size()));
  // Part scores: the composite does A's parts like A and B's like B; A alone does A's parts
  // like A but keeps A's own arms where B's action is scored, so only B's score drops.
  EXPECT_TRUE(r.part_scored);
  EXPECT_NEAR(r.part_score_first, 1.0, 1e-4);
  EXPECT_NEAR(r.part_score_second, 1.0, 1e-4);
  EXPECT_NEAR(f.part_score_first, 1.0, 1e-4);
  EXPECT_LT(f.part_score_second, r.part_score_second - 1e-4);  // (an untrained evaluator: a small drop)
  for (const auto& it : items) {
    EXPECT_EQ(it.second_action.frames(), it.reference.frames()) << it.id;
    EXPECT_TRUE(parts_compatible(it.first_action_parts, it.second_action_parts)) << it.id;
  }
  refs.pop_back();
  EXPECT_THROW(evaluate_motions(&evaluator, items, refs, eval_params_default(), "x"), Error);
}

TEST(Evaluate, ReferenceAnimatorMetricsOfStandingClipsDoNotSkate) {
  const Dataset d = synthetic_dataset();
  std::vector<EvalItem> items;
  for (const auto& it : eval_set_build(d, EVAL_SET_SINGLE, eval_set_params_default()))
    if (it.content == "wave") items.push_back(it);
  const AnimatorMetrics a = evaluate_reference_animator(items);
  EXPECT_GT(a.frames, 0);
  EXPECT_LT(a.foot_skate_speed, 1e-9);
}

// The real dataset, when built: every set can be drawn and is well formed.
TEST(EvalSets, RealDatasetSets) {
  const char* env = std::getenv("SINC_DATA_CACHE");
  const std::string path = std::string(env && *env ? env : SINC_SOURCE_DIR "/build/data-cache") + "/dataset-20fps.bin";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no built dataset at " << path;
  const Dataset d = dataset_load(path);
  std::map<std::string, const Clip*> by_id;
  for (const auto& c : d.clips) by_id[c.id] = &c;
  EvalSetParams p = eval_set_params_default();
  p.unseen_pairs = content_pairs_read(SINC_SOURCE_DIR "/models/unseen-pairs.txt");
  const auto single = eval_set_build(d, EVAL_SET_SINGLE, p);
  EXPECT_GT(single.size(), 100u);
  for (const auto& it : single) EXPECT_EQ(by_id.at(it.id)->split, "test");
  for (EvalSet s : {EVAL_SET_PAIRS, EVAL_SET_UNSEEN}) {
    const auto items = eval_set_build(d, s, p);
    EXPECT_EQ(static_cast<int>(items.size()), s == EVAL_SET_PAIRS ? p.pair_count : p.unseen_count);
    for (const auto& it : items) {
      const auto plus = it.id.find(" + ");
      ASSERT_NE(plus, std::string::npos);
      const Clip* a = by_id.at(it.id.substr(0, plus));
      const Clip* b = by_id.at(it.id.substr(plus + 3));
      EXPECT_EQ(a->split, "test");
      EXPECT_EQ(b->split, "test");
      EXPECT_TRUE(a->parts.disjoint(b->parts)) << it.id;
      EXPECT_TRUE(a->parts.has(PART_GLOBAL) || a->parts.has(PART_LEFT_LEG) || a->parts.has(PART_RIGHT_LEG)) << it.id;
      EXPECT_LE(it.reference.frames(), static_cast<int>(p.max_seconds * d.fps));
    }
  }
}

}  // namespace
}  // namespace sinc
