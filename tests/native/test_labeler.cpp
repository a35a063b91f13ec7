// Body-part labeler: key phrases (sides, stance, direction words) through the rules (the learned
// stage on top has its own tests, test_part_classifier.cpp, and follows the conventions of the
// outside annotators: "kick" both legs, "turn left" steps), bad input, determinism,
// generalisation through word vectors, and the evaluation-set accuracy as a regression guard.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sinc/error.h"
#include "sinc/labeler.h"
#include "sinc/word_vectors.h"
#include "test_support.h"

using namespace sinc;

namespace {

std::shared_ptr<const WordVectors> shipped_vectors() { return sinc_test::shipped_word_vectors(); }

const Labeler& labeler() {
  static const Labeler l(shipped_vectors());
  return l;
}

std::string describe(PartSet s) {
  std::string out;
  for (const auto& n : part_set_names(s)) out += (out.empty() ? "" : ",") + n;
  return out.empty() ? "(none)" : out;
}

void expect_parts(const std::string& text, std::initializer_list<BodyPart> expected) {
  PartSet want;
  for (BodyPart p : expected) want.set(p);
  EXPECT_EQ(describe(part_set_from_scores(labeler().rule_scores(text))), describe(want)) << "text: " << text;
}

}  // namespace

TEST(Labeler, SidesComeFromTheTextAndDefaultToTheRight) {
  expect_parts("wave with the right hand", {PART_RIGHT_ARM});
  expect_parts("wave with the left hand", {PART_LEFT_ARM});
  expect_parts("wave-left-hand", {PART_LEFT_ARM});
  expect_parts("waving both hands", {PART_LEFT_ARM, PART_RIGHT_ARM});
  expect_parts("using both arms, push forward", {PART_LEFT_ARM, PART_RIGHT_ARM});
  expect_parts("raise the left hand", {PART_LEFT_ARM});
  expect_parts("punch with the right fist", {PART_RIGHT_ARM});
  // No side named: the rules take the dominant right, the left stays below 0.5 (the learned
  // stage, as the outside annotators, marks both arms).
  const PartScores s = labeler().rule_scores("wave");
  EXPECT_GE(s[PART_RIGHT_ARM], 0.5f);
  EXPECT_LT(s[PART_LEFT_ARM], 0.5f);
  EXPECT_LE(s[PART_RIGHT_ARM], 0.7f) << "a guessed side is not a certain one";
}

TEST(Labeler, LocomotionPostureAndDirectionWords) {
  expect_parts("walk forward", {PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("a person walks in a circle", {PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("turn left", {PART_GLOBAL});
  expect_parts("look left", {PART_TORSO});
  expect_parts("bend forward", {PART_TORSO});
  expect_parts("sit down", {PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("stand on one leg", {PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("hop on the left foot", {PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("kick with the left foot", {PART_LEFT_LEG});
  expect_parts("turn the head to the right", {PART_TORSO});
  expect_parts("put the hands on the hips", {PART_LEFT_ARM, PART_RIGHT_ARM});
  expect_parts("walk back", {PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
  expect_parts("stretch the back", {PART_TORSO});
}

TEST(Labeler, EmptyTextIsAClearErrorAndUnknownWordsGiveLowScores) {
  for (const std::string bad : {"", "   ", "?!,.", "--"}) {
    try {
      labeler().score(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
    }
  }
  // Documented behaviour: nothing recognised -> every score 0 (no part involved).
  for (const std::string unknown : {"qwertzuiop", "zxcvb asdfg", "\xc3\xa9\xc3\xa9\xc3\xa9", "42"}) {
    const PartScores s = labeler().score(unknown);
    for (float v : s) EXPECT_EQ(v, 0.0f) << unknown;
  }
}

TEST(Labeler, ScoresAreInRangeDeterministicAndSurviveHugeInput) {
  std::string huge;
  for (int i = 0; i < 5000; ++i) huge += (i % 3 ? "walk " : "wave with the left hand and ");
  for (const std::string text : {std::string("dance"), std::string("do a cartwheel"), huge}) {
    const PartScores a = labeler().score(text), b = labeler().score(text);
    for (int p = 0; p < kNumParts; ++p) {
      EXPECT_GE(a[p], 0.0f);
      EXPECT_LE(a[p], 1.0f);
      EXPECT_EQ(a[p], b[p]);
    }
  }
}

TEST(Labeler, WorksWithoutWordVectors) {
  const Labeler lexicon_only(nullptr);
  EXPECT_EQ(describe(lexicon_only.parts("wave with the right hand")), "right_arm");
  for (float v : lexicon_only.score("meander")) EXPECT_EQ(v, 0.0f);
}

TEST(Labeler, UnknownVerbsBorrowTheirNeighboursParts) {
  if (!shipped_vectors()) GTEST_SKIP() << "no shipped word-vector store (scripts/build-word-vectors.sh)";
  // None of these is in the lexicon; all are locomotion in their meaning.
  int locomotion = 0;
  const std::vector<std::string> walks = {"meander", "trudge", "hurry", "gallop", "descend", "plod"};
  for (const auto& w : walks) {
    ASSERT_GE(shipped_vectors()->index(w), 0) << w << " should be in the store";
    const PartSet s = labeler().parts(w);
    locomotion += s.has(PART_LEFT_LEG) && s.has(PART_RIGHT_LEG);
  }
  EXPECT_GE(locomotion, 4) << "most unknown locomotion verbs should get both legs";
  // And an arm verb does not become a leg verb.
  const PartSet cheer = labeler().parts("cheer");
  EXPECT_FALSE(cheer.has(PART_LEFT_LEG));
}

TEST(Labeler, DefaultLabelerLoadsOnce) {
  const Labeler& a = default_labeler();
  const Labeler& b = default_labeler();
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(describe(a.parts("clap hands")), "left_arm,right_arm");
}

// Per-part accuracy on an evaluation TSV (paper protocol: y = 1, n = 0, s ignored).
struct EvalResult {
  int rows = 0;
  std::array<double, kNumParts> part{};
  double mean = 0;
};

EvalResult evaluate_file(const std::string& name) {
  EvalResult r;
  const auto rows = sinc_test::labeler_eval_rows(name);
  EXPECT_FALSE(rows.empty()) << name << " missing";
  std::array<int, kNumParts> correct{}, total{};
  for (const auto& f : rows) {
    EXPECT_EQ(f.size(), 8u) << f[0];
    if (f.size() != 8) continue;
    ++r.rows;
    const PartScores s = labeler().score(f[0]);
    for (int p = 0; p < kNumParts; ++p) {
      if (f[1 + p] == "s") continue;
      ++total[p];
      correct[p] += (s[p] >= 0.5f) == (f[1 + p] == "y");
    }
  }
  for (int p = 0; p < kNumParts; ++p) {
    r.part[p] = total[p] ? double(correct[p]) / total[p] : 0.0;
    r.mean += r.part[p] / kNumParts;
  }
  return r;
}

// Regression guards; the numbers themselves are in docs/LABELER.md (sinc-label --eval).
TEST(Labeler, EvaluationSetAccuracyMeetsTheTargets) {
  if (!shipped_vectors()) GTEST_SKIP() << "no shipped word-vector store";
  const EvalResult r = evaluate_file("labeler-eval.tsv");
  EXPECT_GE(r.rows, 150);
  EXPECT_GE(r.mean, 0.90);
  EXPECT_GE(r.part[PART_GLOBAL], 0.85);
  EXPECT_GE(r.part[PART_TORSO], 0.85);
}

// Verbs outside the lexicon: only the word vectors can help (majority guess ~0.62-0.67).
TEST(Labeler, UnseenVerbSetBeatsTheMajorityGuess) {
  if (!shipped_vectors()) GTEST_SKIP() << "no shipped word-vector store";
  const EvalResult r = evaluate_file("labeler-eval-unseen.tsv");
  EXPECT_GE(r.rows, 50);
  EXPECT_GE(r.mean, 0.65);
}
