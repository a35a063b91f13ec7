// Private lexicon of the body-part labeler: action words with their typical parts, body-part
// nouns, objects that imply parts, function words, and a small lemmatiser.
#pragma once
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace sinc {
namespace labeler_detail {

// How a limb pair is used: one limb (side from the text, else the dominant right) or both.
enum LimbMode : unsigned char { LIMB_ONE = 0, LIMB_BOTH = 1 };

// Typical involvement of an action, each in [0,1].
struct ActionProfile {
  float global = 0, torso = 0, arms = 0, legs = 0;
  LimbMode arm_mode = LIMB_ONE, leg_mode = LIMB_BOTH;
};

enum ActionFlag : unsigned {
  ACTION_GENERIC = 1u,  // "raise", "shake": a body-noun object says which part moves instead
  ACTION_NOUN = 2u,     // may be used as a noun after an article ("do a squat")
  ACTION_CONTACT = 4u,  // "touch", "scratch": its body-noun object is a target, not a mover
  ACTION_LIGHT = 8u,    // "do", "play": carries no parts itself
};

struct ActionEntry {
  std::vector<std::string> lemmas;  // one to three lemma tokens
  ActionProfile profile;
  unsigned flags = 0;
};

enum BodyClass : unsigned char { BODY_ARM = 0, BODY_LEG = 1, BODY_TORSO = 2, BODY_GLOBAL = 3 };

struct BodyNoun {
  BodyClass body_class;
  bool plural_by_default = false;  // "shoulders" in "shrug" means both
};

struct Lexicon {
  std::vector<ActionEntry> actions;                       // verbs, action nouns, phrasal verbs
  std::unordered_map<std::string, ActionProfile> objects; // "guitar" -> both arms
  std::unordered_map<std::string, BodyNoun> body_nouns;   // lemma -> class
  std::unordered_set<std::string> neutral;                // articles, pronouns, subjects, adverbs
  std::unordered_set<std::string> instrument_preps, target_preps, determiners;
  std::unordered_map<std::string, std::string> irregular; // "ran" -> "run", "feet" -> "foot"
  std::unordered_set<std::string> known;                  // every lemma above (for the lemmatiser)
  size_t max_phrase_len = 1;
};

const Lexicon& lexicon();

struct Lemma {
  std::string lemma;
  bool plural = false;  // "hands", "feet"
  bool known = false;   // the lemma is in the lexicon
};
// Maps an inflected token to a lexicon lemma ("waving" -> "wave", "feet" -> "foot").
Lemma lemmatize(const std::string& token, const Lexicon& lex);

}  // namespace labeler_detail
}  // namespace sinc
