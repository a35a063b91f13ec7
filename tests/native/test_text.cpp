// Templates and the gerund step (SPEC §3).
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "sinc/error.h"
#include "sinc/text.h"

using namespace sinc;

TEST(Gerund, SpellingRules) {
  const std::map<std::string, std::string> expected = {
      {"wave", "waving"},     {"run", "running"},   {"sit", "sitting"},     {"lie", "lying"},
      {"walk", "walking"},    {"kick", "kicking"},  {"dance", "dancing"},   {"raise", "raising"},
      {"bow", "bowing"},      {"take", "taking"},   {"jog", "jogging"},     {"hop", "hopping"},
      {"swim", "swimming"},   {"see", "seeing"},    {"be", "being"},        {"tie", "tying"},
      {"fix", "fixing"},      {"play", "playing"},  {"visit", "visiting"},  {"open", "opening"},
      {"begin", "beginning"}, {"step", "stepping"}, {"clap", "clapping"},   {"turn", "turning"},
      {"squat", "squatting"}, {"quit", "quitting"}, {"throw", "throwing"},  {"do", "doing"},
      {"go", "going"},        {"stand", "standing"},{"jump", "jumping"},    {"punch", "punching"},
      {"sneak", "sneaking"},  {"rotate", "rotating"}, {"agree", "agreeing"}, {"walking", "walking"}};
  for (const auto& kv : expected) EXPECT_EQ(gerund(kv.first), kv.second) << kv.first;
  EXPECT_EQ(gerund("Wave"), "waving");
  EXPECT_THROW(gerund(""), Error);
}

TEST(Gerund, OnlyTheFirstVerbOfAPhrase) {
  EXPECT_EQ(gerund_phrase("wave with the right hand"), "waving with the right hand");
  EXPECT_EQ(gerund_phrase("raise both hands"), "raising both hands");
  EXPECT_EQ(gerund_phrase("sit down"), "sitting down");
  // A known action verb after "and" follows; other words after "and" never change.
  EXPECT_EQ(gerund_phrase("walk and turn left"), "walking and turning left");
  EXPECT_EQ(gerund_phrase("wave the left and right hands"), "waving the left and right hands");
  EXPECT_EQ(gerund_phrase("slowly walk forward"), "slowly walking forward");
}

TEST(Gerund, PhrasesWithASubject) {
  EXPECT_EQ(gerund_phrase("a person walks"), "walking");
  EXPECT_EQ(gerund_phrase("A person walks forward."), "walking forward");
  EXPECT_EQ(gerund_phrase("The person is running in a circle"), "running in a circle");
  EXPECT_EQ(gerund_phrase("someone punches the air"), "punching the air");
  EXPECT_EQ(gerund_phrase("a human carries a box"), "carrying a box");
  EXPECT_EQ(imperative_phrase("A person hops forward."), "hop forward");
  EXPECT_EQ(imperative_phrase("  Wave  with the left hand. "), "wave with the left hand");
  EXPECT_THROW(gerund_phrase("   "), Error);
}

TEST(JoinActions, TheFiveTemplates) {
  const std::vector<std::string> a = {"walk in a circle", "wave with the right hand"};
  EXPECT_EQ(join_actions(a, TEXT_WHILE), "walk in a circle while waving with the right hand");
  EXPECT_EQ(join_actions(a, TEXT_SIMULTANEOUSLY), "simultaneously walk in a circle and wave with the right hand");
  EXPECT_EQ(join_actions(a, TEXT_COMMA), "walk in a circle, wave with the right hand");
  EXPECT_EQ(join_actions(a, TEXT_AT_THE_SAME_TIME), "walk in a circle and wave with the right hand at the same time");
  EXPECT_EQ(join_actions(a, TEXT_DURING), "walk in a circle during waving with the right hand");
}

TEST(JoinActions, ThreeActionsAndOne) {
  const std::vector<std::string> a = {"walk", "wave with the right hand", "raise the left hand"};
  EXPECT_EQ(join_actions(a, TEXT_WHILE), "walk while waving with the right hand and raising the left hand");
  EXPECT_EQ(join_actions(a, TEXT_AT_THE_SAME_TIME), "walk, wave with the right hand and raise the left hand at the same time");
  EXPECT_EQ(join_actions({"Run forward."}, TEXT_WHILE), "run forward");
  EXPECT_EQ(join_actions({"A person walks.", "jog"}, TEXT_WHILE), "walk while jogging");
}

TEST(JoinActions, BadInput) {
  EXPECT_THROW(join_actions({}, TEXT_WHILE), Error);
  EXPECT_THROW(join_actions({"walk", ""}, TEXT_COMMA), Error);
  EXPECT_THROW(join_actions({"walk", "run"}, static_cast<TextTemplate>(9)), Error);
}

TEST(JoinActions, RandomIsSeededAndCoversEveryTemplateAndOrder) {
  const std::vector<std::string> a = {"walk", "wave with the right hand"};
  std::mt19937_64 r1(7), r2(7);
  std::set<std::string> seen;
  for (int i = 0; i < 200; ++i) {
    std::string s1 = join_actions_random(a, r1);
    EXPECT_EQ(s1, join_actions_random(a, r2));
    seen.insert(s1);
  }
  // 5 templates x 2 orders; every one must appear in 200 draws.
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_TRUE(seen.count("wave with the right hand while walking"));
  EXPECT_TRUE(seen.count("walk during waving with the right hand"));
}
