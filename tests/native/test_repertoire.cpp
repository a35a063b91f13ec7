// The repertoire check: words no training action uses are named, synonyms of known words are
// not, and the nearest known actions are sensible; with the shipped word-vector store.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sinc/dataset_labels.h"
#include "sinc/error.h"
#include "sinc/repertoire.h"
#include "test_support.h"

using namespace sinc;

namespace {

const Repertoire* shipped() {
  static const auto vectors = sinc_test::shipped_word_vectors();
  if (!vectors) return nullptr;
  static const Repertoire r(dataset_action_phrases(), vectors);
  return &r;
}

double cosine(const WordVectors& v, const std::string& a, const std::string& b) {
  std::vector<float> x(WordVectors::kDim), y(WordVectors::kDim);
  EXPECT_TRUE(v.lookup(a, x.data()) && v.lookup(b, y.data())) << a << " " << b;
  double xy = 0, xx = 0, yy = 0;
  for (int i = 0; i < WordVectors::kDim; ++i) xy += x[i] * y[i], xx += x[i] * x[i], yy += y[i] * y[i];
  return xy / std::sqrt(xx * yy);
}

}  // namespace

TEST(Repertoire, StemsStripInflections) {
  EXPECT_EQ(repertoire_stem("jumping"), "jump");
  EXPECT_EQ(repertoire_stem("hopping"), "hop");
  EXPECT_EQ(repertoire_stem("waves"), "wave");
  EXPECT_EQ(repertoire_stem("Punches"), "punch");
  EXPECT_EQ(repertoire_stem("walked"), "walk");
  EXPECT_EQ(repertoire_stem("dress"), "dress");
  EXPECT_EQ(repertoire_stem("sing"), "sing");  // too short to strip
}

TEST(Repertoire, KnownActionsPassAndUnseenOnesAreNamed) {
  const Repertoire* r = shipped();
  if (!r) GTEST_SKIP() << "no shipped word-vector store";
  for (const char* known : {"walk in a circle", "wave with the right hand", "jump", "crouch down", "stand still",
                            "lie down on the ground", "kick with the left leg", "punch forward", "do a squat",
                            "bow", "throw a ball", "dance happily", "run forward while waving both hands",
                            "hop forward", "sidestep to the left", "stroll", "leap forward", "jumping", "jog in place", "spin around", "toss a ball"})
    EXPECT_TRUE(r->check(known).outside.empty()) << known << ": " << (r->check(known).outside.empty() ? "" : r->check(known).outside[0]);
  EXPECT_EQ(r->check("do a handstand").outside, std::vector<std::string>{"handstand"});
  EXPECT_EQ(r->check("ride a bicycle").outside, (std::vector<std::string>{"ride", "bicycle"}));
  EXPECT_EQ(r->check("play the guitar").outside, (std::vector<std::string>{"play", "guitar"}));
  // the data since DeepMimic and Quaternius: cartwheels, crawling, sitting down
  for (const char* now_known : {"do a cartwheel", "crawl on all fours", "sit down on a chair", "do a backflip"})
    EXPECT_TRUE(r->check(now_known).outside.empty()) << now_known;
  // Words the vectors lack are WordVectors::unknown_words' to report, not the repertoire's.
  EXPECT_TRUE(r->check("walk blorfly").outside.empty());
  const auto c = r->check("do a handstand");
  ASSERT_EQ(c.nearest.size(), 3u);
  for (const auto& n : c.nearest) EXPECT_FALSE(n.empty());
}

TEST(Repertoire, WordVectorsDoNotTellSynonymsFromOpposites) {
  // Why synonyms are a table: a cosine threshold that let "stroll" stand for "walk" would let
  // "sit" stand for "stand" and "fall" for "turn".
  const auto vectors = sinc_test::shipped_word_vectors();
  if (!vectors) GTEST_SKIP() << "no shipped word-vector store";
  const double stroll_walk = cosine(*vectors, "stroll", "walk");
  EXPECT_GT(cosine(*vectors, "sit", "stand"), stroll_walk);
  EXPECT_GT(cosine(*vectors, "fall", "turn"), stroll_walk);
  EXPECT_EQ(repertoire_synonym("stroll"), "walk");
  EXPECT_EQ(repertoire_synonym("sit"), "");
  // every synonym's target is a word the data's phrases use
  const Repertoire* r = shipped();
  const auto words = r->words();
  for (const char* w : {"stroll", "jog", "leap", "crouch", "idle", "jab", "toss", "curtsy", "spin", "creep"})
    EXPECT_TRUE(std::binary_search(words.begin(), words.end(), repertoire_synonym(w))) << w;
}

TEST(Repertoire, BadConstruction) {
  EXPECT_THROW(Repertoire({"walk"}, nullptr), Error);
  const auto vectors = sinc_test::shipped_word_vectors();
  if (vectors) EXPECT_THROW(Repertoire({}, vectors), Error);
}
