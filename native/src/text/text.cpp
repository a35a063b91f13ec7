// Joining several action phrases into one sentence (DESIGN §3), with a real gerund step.
#include "sinc/text.h"

#include <algorithm>
#include <cctype>
#include <unordered_map>
#include <unordered_set>

#include "sinc/error.h"

namespace sinc {
namespace {

bool is_vowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::string cur;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!cur.empty()) words.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) words.push_back(cur);
  return words;
}

std::string join_words(const std::vector<std::string>& words, size_t from) {
  std::string out;
  for (size_t i = from; i < words.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += words[i];
  }
  return out;
}

// Vowel groups, a cheap syllable count ("swim" 1, "visit" 2); 'u' after 'q' is not a vowel.
int vowel_groups(const std::string& w) {
  int groups = 0;
  bool prev = false;
  for (size_t i = 0; i < w.size(); ++i) {
    bool v = is_vowel(w[i]) && !(w[i] == 'u' && i > 0 && w[i - 1] == 'q');
    if (v && !prev) ++groups;
    prev = v;
  }
  return groups;
}

// Spellings no rule gets right, and stressed-final-syllable verbs that double.
const std::unordered_map<std::string, std::string>& irregular_gerunds() {
  static const std::unordered_map<std::string, std::string> table = {
      {"be", "being"},         {"see", "seeing"},       {"flee", "fleeing"},
      {"ski", "skiing"},       {"lie", "lying"},        {"die", "dying"},
      {"tie", "tying"},        {"quit", "quitting"},    {"panic", "panicking"},
      {"picnic", "picnicking"},{"begin", "beginning"},  {"forget", "forgetting"},
      {"admit", "admitting"},  {"commit", "committing"},{"permit", "permitting"},
      {"regret", "regretting"},{"occur", "occurring"},  {"refer", "referring"},
      {"prefer", "preferring"},{"control", "controlling"}, {"patrol", "patrolling"},
      {"equip", "equipping"},  {"submit", "submitting"},{"upset", "upsetting"},
      {"singe", "singeing"},   {"dye", "dyeing"},
  };
  return table;
}

// Verbs that may follow "and" inside one clause; a closed list so nouns/adjectives never change.
bool is_known_action_verb(const std::string& w) {
  static const std::unordered_set<std::string> verbs = {
      "turn", "wave", "raise", "walk", "run", "jog", "jump", "hop", "sit", "stand", "kick", "punch",
      "bow", "look", "step", "lower", "rise", "lift", "climb", "swing", "drop", "dangle", "descend",
      "lean", "hang", "go", "shoot", "dribble", "touch", "rotate", "put", "grab", "reach", "throw",
      "lie", "sneak", "squat", "dance", "clap", "spin", "stop", "come", "return", "crouch", "get",
      "pick", "place", "hold", "push", "pull", "stretch", "bend", "shake", "nod", "point", "catch"};
  return verbs.count(w) > 0;
}

// Words a phrase may start with before its verb: subjects and auxiliaries ("a person is ...").
bool is_subject_word(const std::string& w) {
  static const std::unordered_set<std::string> words = {
      "a", "an", "the", "person", "human", "man", "woman", "someone", "somebody",
      "he", "she", "they", "subject", "actor", "character", "figure", "body"};
  return words.count(w) > 0;
}
bool is_auxiliary(const std::string& w) {
  return w == "is" || w == "are" || w == "was" || w == "were" || w == "keeps" || w == "starts";
}

// "walks" -> "walk", "punches" -> "punch", "carries" -> "carry", "does" -> "do".
std::string base_from_third_person(const std::string& w) {
  static const std::unordered_map<std::string, std::string> irregular = {
      {"does", "do"}, {"goes", "go"}, {"has", "have"}, {"is", "be"}};
  auto it = irregular.find(w);
  if (it != irregular.end()) return it->second;
  size_t n = w.size();
  if (n > 3 && w.compare(n - 3, 3, "ies") == 0 && !is_vowel(w[n - 4])) return w.substr(0, n - 3) + "y";
  for (const char* ending : {"ches", "shes", "sses", "xes", "zzes", "oes"}) {
    size_t k = std::char_traits<char>::length(ending);
    if (n > k && w.compare(n - k, k, ending) == 0) return w.substr(0, n - 2);
  }
  if (n > 2 && w[n - 1] == 's' && w[n - 2] != 's' && w[n - 2] != 'u' && w[n - 2] != 'i') return w.substr(0, n - 1);
  return w;
}

bool looks_third_person(const std::string& w) {
  size_t n = w.size();
  return n > 2 && w[n - 1] == 's' && w[n - 2] != 's' && w[n - 2] != 'u' && w[n - 2] != 'i';
}

// Strips a leading subject/auxiliary so the phrase starts with its verb; reports whether the
// verb was in the third person ("a person walks") so it can be turned back to its base form.
std::vector<std::string> verb_first_words(const std::string& phrase, bool* stripped_subject) {
  std::vector<std::string> words = split_words(phrase);
  size_t i = 0;
  while (i < words.size() && (is_subject_word(lower(words[i])) || is_auxiliary(lower(words[i])))) ++i;
  *stripped_subject = i > 0 && i < words.size();
  if (!*stripped_subject) return words;
  return std::vector<std::string>(words.begin() + static_cast<long>(i), words.end());
}

// Trims spaces and the final full stop/comma, and lower-cases the first letter (the
// templates put clauses mid-sentence).
std::string clean_clause(const std::string& phrase) {
  std::string s = join_words(split_words(phrase), 0);
  while (!s.empty() && (s.back() == '.' || s.back() == ',' || s.back() == ';' || s.back() == '!')) s.pop_back();
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() > 1 && !(s[0] == 'I' && s[1] == ' ')) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

std::string join_list(const std::vector<std::string>& items, const std::string& last_sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? last_sep : ", ";
    out += items[i];
  }
  return out;
}

}  // namespace

std::string gerund(const std::string& verb_in) {
  std::string verb = lower(verb_in);
  check(!verb.empty(), "gerund: empty verb");
  auto it = irregular_gerunds().find(verb);
  if (it != irregular_gerunds().end()) return it->second;
  size_t n = verb.size();
  if (n > 4 && verb.compare(n - 3, 3, "ing") == 0) return verb;  // already a gerund
  if (n >= 2 && verb.compare(n - 2, 2, "ie") == 0) return verb.substr(0, n - 2) + "ying";
  if (n >= 2 && verb[n - 1] == 'e' && (verb[n - 2] == 'e' || verb[n - 2] == 'o' || verb[n - 2] == 'y'))
    return verb + "ing";  // see/agree, hoe, eye: keep the e
  if (n >= 2 && verb[n - 1] == 'e') return verb.substr(0, n - 1) + "ing";  // dance, raise, take
  if (n == 1) return verb + "ing";
  // Consonant-vowel-consonant at the end of a one-syllable verb doubles: run, sit, jog, swim.
  char c3 = verb[n - 1], c2 = verb[n - 2];
  bool c2_vowel = is_vowel(c2) && !(c2 == 'u' && n >= 3 && verb[n - 3] == 'q');
  bool c1_consonant = n >= 3 ? (!is_vowel(verb[n - 3]) || (verb[n - 3] == 'u' && n >= 4 && verb[n - 4] == 'q')) : true;
  if (!is_vowel(c3) && c3 != 'w' && c3 != 'x' && c3 != 'y' && c2_vowel && c1_consonant && vowel_groups(verb) == 1)
    return verb + c3 + "ing";
  if (c3 == 'c' && n >= 2 && is_vowel(c2)) return verb + "king";  // mimic -> mimicking
  return verb + "ing";
}

std::string imperative_phrase(const std::string& phrase) {
  std::string s = clean_clause(phrase);
  bool stripped = false;
  std::vector<std::string> words = verb_first_words(s, &stripped);
  if (words.empty()) return s;
  if (stripped) {
    std::string first = lower(words[0]);
    if (first.size() > 4 && first.compare(first.size() - 3, 3, "ing") == 0) {
      // "a person is walking" stays progressive in meaning; keep the gerund.
    } else if (looks_third_person(first)) {
      words[0] = base_from_third_person(first);
    }
  }
  return join_words(words, 0);
}

std::string gerund_phrase(const std::string& phrase) {
  std::string s = imperative_phrase(phrase);
  check(!s.empty(), "gerund_phrase: empty phrase");
  std::vector<std::string> words = split_words(s);
  // An adverb in front ("slowly walk") keeps its place; the verb after it takes -ing.
  size_t v = 0;
  if (words.size() > 1 && lower(words[0]).size() > 3 &&
      lower(words[0]).compare(lower(words[0]).size() - 2, 2, "ly") == 0)
    v = 1;
  // The first verb changes; a verb coordinated by "and"/"then" changes too, but only when it is
  // a known action verb ("walk and turn left" -> "walking and turning left", while "wave the
  // left and right hands" keeps "right").
  words[v] = gerund(words[v]);
  for (size_t i = v + 1; i + 1 < words.size(); ++i) {
    std::string w = lower(words[i]);
    if ((w == "and" || w == "then") && is_known_action_verb(lower(words[i + 1]))) words[i + 1] = gerund(words[i + 1]);
  }
  return join_words(words, 0);
}

std::string join_actions(const std::vector<std::string>& actions_in, TextTemplate tmpl) {
  check(!actions_in.empty(), "join_actions: no actions given");
  std::vector<std::string> actions;
  for (size_t i = 0; i < actions_in.size(); ++i) {
    std::string a = imperative_phrase(actions_in[i]);
    check(!a.empty(), "join_actions: action " + std::to_string(i) + " is empty");
    actions.push_back(a);
  }
  if (actions.size() == 1) return actions[0];
  std::vector<std::string> rest(actions.begin() + 1, actions.end());
  switch (tmpl) {
    case TEXT_WHILE:
    case TEXT_DURING: {
      std::vector<std::string> gerunds;
      for (const std::string& a : rest) gerunds.push_back(gerund_phrase(a));
      return actions[0] + (tmpl == TEXT_WHILE ? " while " : " during ") + join_list(gerunds, " and ");
    }
    case TEXT_SIMULTANEOUSLY:
      return "simultaneously " + join_list(actions, " and ");
    case TEXT_COMMA:
      return join_list(actions, ", ");
    case TEXT_AT_THE_SAME_TIME:
      return join_list(actions, " and ") + " at the same time";
  }
  throw Error("join_actions: unknown template " + std::to_string(static_cast<int>(tmpl)));
}

std::string join_actions_random(std::vector<std::string> actions, std::mt19937_64& rng) {
  // Fisher-Yates with our own draws so the result does not depend on the standard library.
  for (size_t i = actions.size(); i > 1; --i) {
    size_t j = static_cast<size_t>(rng() % i);
    std::swap(actions[i - 1], actions[j]);
  }
  auto tmpl = static_cast<TextTemplate>(rng() % kNumTextTemplates);
  return join_actions(actions, tmpl);
}

}  // namespace sinc
