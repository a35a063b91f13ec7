// The labeler's learned stage: feature layout, training on a toy problem, the shipped weights
// (active with the shipped store, off with another store), and that it beats the rules alone on
// the sealed half of the outside-sources set (the figure docs/LABELER.md reports).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "sinc/error.h"
#include "sinc/labeler.h"
#include "sinc/part_classifier.h"
#include "sinc/word_vectors.h"
#include "test_support.h"

using namespace sinc;

namespace {

std::shared_ptr<const WordVectors> shipped_vectors() {
  const auto v = sinc_test::shipped_word_vectors();
  if (!v) throw Error("models/word-vectors-100d.bin is missing: these tests need the shipped store");
  return v;
}

// A tiny store: "left"/"right" and two verbs with orthogonal vectors.
std::shared_ptr<const WordVectors> tiny_store() {
  std::vector<std::string> words = {"left", "right", "wave", "kick"};
  std::vector<float> v(words.size() * WordVectors::kDim, 0.0f);
  for (size_t i = 0; i < words.size(); ++i) v[i * WordVectors::kDim + i] = 2.0f;
  return std::make_shared<const WordVectors>(words, v);
}

}  // namespace

TEST(PartClassifierTest, FeaturesFollowTheirLayout) {
  const auto store = tiny_store();
  PartScores rules{0.95f, 0.05f, 0.2f, 0.6f, 0.0f, 0.0f};
  const auto x = part_classifier_features("Wave the LEFT hand", rules, *store);
  ASSERT_EQ(x.size(), static_cast<size_t>(kPartClassifierFeatures));
  for (int p = 0; p < kNumParts; ++p) {
    EXPECT_FLOAT_EQ(x[p], rules[p]);
    EXPECT_FLOAT_EQ(x[kNumParts + p], rules[p] >= 0.5f ? 1.0f : 0.0f);
  }
  const float* mean = &x[2 * kNumParts];
  const float* head = mean + WordVectors::kDim;
  const float* side = head + WordVectors::kDim;
  // content words with vectors: wave (dim 2) and left (dim 0), the mean normalised to length 1
  EXPECT_NEAR(mean[0], std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(mean[2], std::sqrt(0.5f), 1e-6);
  EXPECT_FLOAT_EQ(head[2], 1.0f);  // the first content word with a vector: "wave"
  EXPECT_FLOAT_EQ(head[0], 0.0f);
  EXPECT_FLOAT_EQ(side[0], 1.0f);
  EXPECT_FLOAT_EQ(side[1], 0.0f);
  EXPECT_FLOAT_EQ(side[2], 0.0f);
  EXPECT_FLOAT_EQ(x.back(), 1.0f);
  // no word known: both vector blocks stay zero
  const auto none = part_classifier_features("the qwzx", PartScores{}, *store);
  for (int i = 2 * kNumParts; i < kPartClassifierFeatures - 1; ++i) EXPECT_EQ(none[i], 0.0f) << i;
}

TEST(PartClassifierTest, LearnsASeparableRuleAndIgnoresUnjudgedLabels) {
  // Part p is involved when feature p is high, whatever the noise in the others; part 5 is
  // never judged in the first half (-1) and must still be learned from the second half.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<PartExample> train, test;
  for (int i = 0; i < 400; ++i) {
    PartExample e;
    e.features.assign(kPartClassifierFeatures, 0.0f);
    for (int k = 0; k < kPartClassifierFeatures - 1; ++k) e.features[k] = u(rng) * 0.2f;
    e.features.back() = 1.0f;
    for (int p = 0; p < kNumParts; ++p) {
      const bool on = u(rng) < 0.5f;
      e.features[p] += on ? 0.8f : 0.0f;
      e.truth[p] = on;
    }
    if (i < 100) e.truth[5] = -1;
    (i < 300 ? train : test).push_back(e);
  }
  const auto c = train_part_classifier(train, 0.1, 7);
  EXPECT_EQ(c.store_words, 7);
  int correct = 0, total = 0;
  for (const auto& e : test) {
    const auto s = c.apply(e.features);
    for (int p = 0; p < kNumParts; ++p) {
      EXPECT_GE(s[p], 0.0f);
      EXPECT_LE(s[p], 1.0f);
      correct += (s[p] >= 0.5f) == (e.truth[p] == 1);
      ++total;
    }
  }
  EXPECT_GT(double(correct) / total, 0.97);
  EXPECT_EQ(train_part_classifier(train, 0.1, 7).weights, c.weights);  // deterministic
  EXPECT_THROW(train_part_classifier(train, 0.0, 7), Error);
  EXPECT_THROW(train_part_classifier({}, 0.1, 7), Error);
  EXPECT_THROW(c.apply(std::vector<float>(3)), Error);
}

TEST(PartClassifierTest, SourceHoldsEveryWeight) {
  PartClassifier c;
  c.store_words = 12;
  for (int p = 0; p < kNumParts; ++p) c.weights[p].assign(kPartClassifierFeatures, 0.25f * p);
  const std::string src = part_classifier_source(c, "line one\nline two");
  EXPECT_NE(src.find("// line two\n"), std::string::npos);
  EXPECT_NE(src.find("kShippedStoreWords = 12;"), std::string::npos);
  size_t values = 0;
  for (size_t at = src.find("= {"); (at = src.find("f,", at)) != std::string::npos; ++at) ++values;
  EXPECT_EQ(values, static_cast<size_t>(kNumParts * kPartClassifierFeatures));
}

TEST(PartClassifierTest, ShippedWeightsServeTheShippedStoreOnly) {
  const auto& shipped = shipped_part_classifier();
  ASSERT_EQ(shipped.store_words, shipped_vectors()->size()) << "retrain: sinc-label --train-classifier (docs/LABELER.md)";
  const Labeler learned(shipped_vectors()), rules(shipped_vectors(), false), other(tiny_store());
  EXPECT_TRUE(learned.learned());
  EXPECT_FALSE(rules.learned());
  EXPECT_FALSE(other.learned());  // a different store: its vectors would mean nothing to the weights
  EXPECT_FALSE(Labeler(nullptr).learned());
  const std::string text = "ZombieWalkRightAngleTurns";
  EXPECT_EQ(rules.score(text), learned.rule_scores(text));
  // what the demo and the compositor rely on survives the learned stage
  auto names = [&](const std::string& t) {
    std::string out;
    for (const auto& n : part_set_names(learned.parts(t))) out += (out.empty() ? "" : ",") + n;
    return out;
  };
  EXPECT_EQ(names("wave with the right hand"), "right_arm");
  EXPECT_EQ(names("wave with the left hand"), "left_arm");
  EXPECT_EQ(names("raise both hands"), "left_arm,right_arm");
  EXPECT_EQ(names("walk in a circle"), "global,left_leg,right_leg");
  EXPECT_EQ(names("squat"), "global,left_leg,right_leg");
  EXPECT_EQ(names("nod"), "torso");
  // nothing recognised still means no part
  EXPECT_TRUE(learned.parts("qwertzuiop").empty());
  for (float s : learned.score("qwertzuiop")) EXPECT_EQ(s, 0.0f);
}

namespace {
// Pooled accuracy (judged part labels) of the labeler and of its rules alone on one split of a
// set; scored only, never printed (sealed rows must not be looked at).
struct Pooled {
  int judged = 0, labeler = 0, rules = 0;
};
Pooled pooled_accuracy(const std::string& set, const std::string& split) {
  const auto rows = sinc_test::labeler_eval_rows(set);
  const Labeler learned(shipped_vectors()), rules(shipped_vectors(), false);
  Pooled r;
  for (const auto& f : rows) {
    if (f.size() < 8 || f[7] != split) continue;
    const auto a = learned.score(f[0]), b = rules.score(f[0]);
    for (int p = 0; p < kNumParts; ++p) {
      if (f[1 + p] == "s") continue;
      const bool truth = f[1 + p] == "y";
      ++r.judged;
      r.labeler += (a[p] >= 0.5f) == truth;
      r.rules += (b[p] >= 0.5f) == truth;
    }
  }
  return r;
}
}  // namespace

// CMU-index descriptions (the style most of the learned stage's rows have): it adds ~5 points.
// Pooled accuracy; docs/LABELER.md reports the per-part means (0.905 labeler, 0.847 rules).
TEST(PartClassifierTest, BeatsTheRulesOnTheSealedOutsideRows) {
  const Pooled r = pooled_accuracy("labeler-eval-sources.tsv", "sealed");
  ASSERT_GT(r.judged, 2000);
  EXPECT_GT(double(r.labeler) / r.judged, 0.89);
  EXPECT_GT(r.labeler, r.rules + r.judged / 25);
}

// Short BABEL-style phrases (another style), our own lexicon-style test rows and the unseen
// verbs: the override margins keep the learned stage from doing worse than the rules anywhere.
TEST(PartClassifierTest, NoWorseThanTheRulesOnAnyStyle) {
  const Pooled babel = pooled_accuracy("labeler-eval-babel.tsv", "sealed");
  ASSERT_GT(babel.judged, 900);
  EXPECT_GE(babel.labeler, babel.rules);
  EXPECT_GT(double(babel.labeler) / babel.judged, 0.90);
  const Pooled ours = pooled_accuracy("labeler-eval.tsv", "test");
  EXPECT_GE(ours.labeler, ours.rules);
  const Pooled unseen = pooled_accuracy("labeler-eval-unseen.tsv", "test");
  EXPECT_GE(unseen.labeler, unseen.rules);
}
