// Body-part labeler: text -> six part scores. Rules over the lexicon (labeler_lexicon.cpp):
//  1. tokens are lemmatised; lexicon actions are matched longest-first ("stand up", "wave");
//     an action word right after an article counts only if it is also a noun ("do a squat").
//  2. body-part nouns get a side ("left hand", "both arms", plural "hands") and a role from the
//     word before them: instrument ("with the left hand"), stance ("on one leg"), target
//     ("put the hands on the hips", "touch the toes") or mover ("raise the right arm").
//  3. each action adds its profile; its one-limb usage takes the side the text names for that
//     limb, else the dominant right (right = 0.65 at most, left below 0.5). Generic verbs
//     ("raise", "turn", "shake") give way to a body-noun object ("turn the head" = torso).
//  4. movers/instruments add their part, targets add nothing (head/face targets a weak torso).
//  5. when nothing above matched, unknown words borrow the profile of their nearest labelled
//     neighbours in word-vector space, damped by the similarity; no match at all = all zeros.
// Scores combine by per-part maximum. Then, with word vectors, a learned per-part logistic
// regression over these scores and the phrase's vectors gives the final probability
// (part_classifier.h); text with no rule match and no known word still scores all zeros.
#include "learned_stage.h"
#include "sinc/labeler.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "labeler_lexicon.h"
#include "sinc/part_classifier.h"
#include "sinc/error.h"
#include "sinc/log.h"

namespace sinc {

using namespace labeler_detail;

namespace {

enum Side { SIDE_NONE = 0, SIDE_LEFT = 1, SIDE_RIGHT = 2, SIDE_BOTH = 3 };
enum Role { ROLE_MOVER, ROLE_INSTRUMENT, ROLE_STANCE, ROLE_TARGET };

struct BodyMention {
  int pos;
  BodyClass body_class;
  Side side;
  Role role;
};

struct ActionHit {
  int pos;
  const ActionEntry* entry;
};

// Labelled neighbours for unknown words: unit vectors of the single-word lexicon entries.
struct NeighbourPool {
  std::vector<std::string> words;
  std::vector<ActionProfile> profiles;
  std::vector<float> unit;  // words.size() x dim
};

constexpr float kUnsidedDominant = 0.65f;  // one limb, side not named: right, at most this
constexpr float kUnsidedOther = 0.45f;     // ... and the left at this fraction (below 0.5)
constexpr float kNamedOtherArm = 0.10f;    // side named: the other arm at this fraction
constexpr float kNamedOtherLeg = 0.35f;    // the other (supporting) leg of a kick
constexpr float kMentionScore = 0.90f;     // a named body part that moves
constexpr float kObjectWeight = 0.90f;     // objects imply their use a little less surely
constexpr float kNeighbourMinCos = 0.40f;  // below: an unknown word tells us nothing
constexpr float kNeighbourFullCos = 0.65f; // at and above: its neighbours' profile at full weight
constexpr int kNeighbours = 5;  // leave-one-out over the lexicon: k 1/3/5/7/10 -> 0.75/0.78/0.80/0.81/0.80

void raise_to(float& slot, float v) { slot = std::max(slot, std::min(1.0f, std::max(0.0f, v))); }

void apply_limbs(float score, LimbMode mode, Side side, float named_other, float& left, float& right) {
  if (mode == LIMB_BOTH || side == SIDE_BOTH) {
    raise_to(left, score);
    raise_to(right, score);
  } else if (side == SIDE_LEFT) {
    raise_to(left, score);
    raise_to(right, score * named_other);
  } else if (side == SIDE_RIGHT) {
    raise_to(right, score);
    raise_to(left, score * named_other);
  } else {
    raise_to(right, std::min(score, kUnsidedDominant));
    raise_to(left, score * kUnsidedOther);
  }
}

void apply_profile(const ActionProfile& p, float weight, Side arm_side, Side leg_side, PartScores& s) {
  raise_to(s[PART_GLOBAL], p.global * weight);
  raise_to(s[PART_TORSO], p.torso * weight);
  apply_limbs(p.arms * weight, p.arm_mode, arm_side, kNamedOtherArm, s[PART_LEFT_ARM], s[PART_RIGHT_ARM]);
  apply_limbs(p.legs * weight, p.leg_mode, leg_side, kNamedOtherLeg, s[PART_LEFT_LEG], s[PART_RIGHT_LEG]);
}

Side merge_side(Side a, Side b) {
  if (a == SIDE_NONE) return b;
  if (b == SIDE_NONE || a == b) return a;
  return SIDE_BOTH;
}

std::string join(const std::vector<std::string>& v, size_t begin, size_t len) {
  std::string out;
  for (size_t i = begin; i < begin + len; ++i) {
    if (i > begin) out += ' ';
    out += v[i];
  }
  return out;
}

bool is_article(const std::string& w) { return w == "a" || w == "an" || w == "the"; }

bool is_number(const std::string& w) {
  return std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

struct Labeler::Impl {
  std::shared_ptr<const WordVectors> vectors;
  const PartClassifier* classifier = nullptr;  // null: the rules alone
  PartMargins override_margins = shipped_override_margins();  // learned_stage.h
  std::unordered_map<std::string, const ActionEntry*> action_index;  // joined lemmas -> entry
  NeighbourPool pool;

  Impl(std::shared_ptr<const WordVectors> v, bool learned) : vectors(std::move(v)) {
    const Lexicon& lex = lexicon();
    if (learned && vectors) {
      const PartClassifier& c = shipped_part_classifier();
      if (c.store_words == vectors->size()) classifier = &c;
      else if (c.store_words > 0)
        log_message(SINC_LOG_WARN, "labeler: the word-vector store has " + std::to_string(vectors->size()) +
                                       " words, the part classifier was trained with " + std::to_string(c.store_words) +
                                       ": using the rules alone");
    }
    for (const auto& e : lex.actions) action_index[join(e.lemmas, 0, e.lemmas.size())] = &e;
    if (!vectors) return;
    std::vector<float> u;
    auto add = [&](const std::string& word, const ActionProfile& p) {
      if (!verb_sense_vector(word, u)) return;
      pool.words.push_back(word);
      pool.profiles.push_back(p);
      pool.unit.insert(pool.unit.end(), u.begin(), u.end());
    };
    for (const auto& e : lex.actions)
      if (e.lemmas.size() == 1 && !(e.flags & ACTION_LIGHT)) add(e.lemmas[0], e.profile);
    for (const auto& [word, p] : lex.objects) add(word, p);
  }

  // Unit mean of the unit vectors of a word's inflections found in the store ("walk", "walks",
  // "walking", "walked"): the shared verb sense outweighs any one form's other senses.
  bool verb_sense_vector(const std::string& word, std::vector<float>& out) const {
    std::vector<std::string> bases = {word};
    const size_t n = word.size();
    auto strip = [&](size_t k) { return word.substr(0, n - k); };
    if (n > 5 && word.compare(n - 3, 3, "ing") == 0) bases.insert(bases.end(), {strip(3), strip(3) + "e"});
    if (n > 4 && word.compare(n - 2, 2, "ed") == 0) bases.insert(bases.end(), {strip(2), strip(1)});
    if (n > 3 && word.back() == 's') bases.push_back(strip(1));
    std::vector<std::string> forms;
    for (const auto& b : bases) {
      forms.insert(forms.end(), {b, b + "s", b + "ing", b + "ed"});
      if (!b.empty() && b.back() == 'e') forms.insert(forms.end(), {b.substr(0, b.size() - 1) + "ing", b + "d"});
      if (b.size() >= 3) forms.insert(forms.end(), {b + b.back() + "ing", b + b.back() + "ed"});
    }
    std::sort(forms.begin(), forms.end());
    forms.erase(std::unique(forms.begin(), forms.end()), forms.end());
    out.assign(WordVectors::kDim, 0.0f);
    int found = 0;
    for (const auto& f : forms) {
      const int i = vectors->index(f);
      if (i < 0) continue;
      const float* v = vectors->vector(i);
      double norm = 0;
      for (int k = 0; k < WordVectors::kDim; ++k) norm += double(v[k]) * v[k];
      if (norm <= 0) continue;
      const float inv = static_cast<float>(1.0 / std::sqrt(norm));
      for (int k = 0; k < WordVectors::kDim; ++k) out[k] += v[k] * inv;
      ++found;
    }
    if (found == 0 || vectors->index(word) < 0) return false;  // the word itself must be known
    double norm = 0;
    for (float x : out) norm += double(x) * x;
    const float inv = static_cast<float>(1.0 / std::sqrt(norm));
    for (float& x : out) x *= inv;
    return true;
  }

  // Profile borrowed from the nearest labelled words; false when nothing is near.
  bool neighbour_profile(const std::string& token, ActionProfile& out, float& weight) const {
    if (!vectors || pool.words.empty()) return false;
    std::vector<float> q;
    if (!verb_sense_vector(token, q)) return false;
    const float* v = q.data();
    std::vector<std::pair<float, int>> sims;
    sims.reserve(pool.words.size());
    for (size_t w = 0; w < pool.words.size(); ++w) {
      const float* u = &pool.unit[w * WordVectors::kDim];
      float dot = 0;
      for (int k = 0; k < WordVectors::kDim; ++k) dot += u[k] * v[k];
      sims.emplace_back(dot, static_cast<int>(w));
    }
    const int k = std::min<int>(kNeighbours, static_cast<int>(sims.size()));
    // Ties broken by pool order, so the result is deterministic.
    std::partial_sort(sims.begin(), sims.begin() + k, sims.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    if (sims[0].first < kNeighbourMinCos) return false;
    ActionProfile avg;
    float total = 0, arm_one = 0, leg_one = 0;
    for (int i = 0; i < k; ++i) {
      if (sims[i].first < kNeighbourMinCos) break;
      const float w = sims[i].first;
      const ActionProfile& p = pool.profiles[sims[i].second];
      avg.global += w * p.global;
      avg.torso += w * p.torso;
      avg.arms += w * p.arms;
      avg.legs += w * p.legs;
      arm_one += p.arm_mode == LIMB_ONE ? w : 0;
      leg_one += p.leg_mode == LIMB_ONE ? w : 0;
      total += w;
    }
    avg.global /= total;
    avg.torso /= total;
    avg.arms /= total;
    avg.legs /= total;
    avg.arm_mode = arm_one * 2 > total ? LIMB_ONE : LIMB_BOTH;
    avg.leg_mode = leg_one * 2 > total ? LIMB_ONE : LIMB_BOTH;
    out = avg;
    weight = std::min(1.0f, (sims[0].first - kNeighbourMinCos) / (kNeighbourFullCos - kNeighbourMinCos) * 0.5f + 0.5f);
    return true;
  }

  PartScores score(const std::string& text) const {
    const PartScores rules = rule_scores(text);
    if (!classifier) return rules;
    const std::vector<float> x = part_classifier_features(text, rules, *vectors);
    const bool any_rule = std::any_of(rules.begin(), rules.end(), [](float v) { return v > 0; });
    if (!any_rule && !part_classifier_saw_a_word(x)) return rules;  // nothing recognised: no part involved
    return join_rules_and_learned(rules, classifier->apply(x), override_margins);
  }

  PartScores rule_scores(const std::string& text) const {
    const Lexicon& lex = lexicon();
    const std::vector<std::string> tokens = WordVectors::tokenize(text);
    check(!tokens.empty(), "labeler: the action text is empty (got '" + text + "'); give a phrase such as 'walk forward'");
    const int n = static_cast<int>(tokens.size());
    std::vector<Lemma> lemmas(n);
    std::vector<std::string> lemma_words(n);
    for (int i = 0; i < n; ++i) {
      lemmas[i] = lemmatize(tokens[i], lex);
      lemma_words[i] = lemmas[i].lemma;
    }
    std::vector<bool> used(n, false);

    // 1. Actions, longest phrase first.
    std::vector<ActionHit> actions;
    for (int i = 0; i < n; ++i) {
      if (used[i]) continue;
      for (int len = static_cast<int>(std::min<size_t>(lex.max_phrase_len, n - i)); len >= 1; --len) {
        auto it = action_index.find(join(lemma_words, i, len));
        if (it == action_index.end()) continue;
        const ActionEntry* e = it->second;
        if (len == 1 && i > 0 && is_article(tokens[i - 1]) && !(e->flags & ACTION_NOUN)) break;
        for (int k = i; k < i + len; ++k) used[k] = true;
        if (!(e->flags & ACTION_LIGHT)) actions.push_back({i, e});
        break;
      }
    }

    // 2. Body-part nouns with side and role.
    std::vector<BodyMention> mentions;
    for (int i = 0; i < n; ++i) {
      if (used[i]) continue;
      auto bn = lex.body_nouns.find(lemma_words[i]);
      if (bn == lex.body_nouns.end()) continue;
      // "back" is the body part only with a determiner ("stretch the back"), else a direction.
      if (lemma_words[i] == "back" && (i == 0 || !lex.determiners.count(tokens[i - 1]) || tokens[i - 1] == "and"))
        continue;
      used[i] = true;
      Side side = SIDE_NONE;
      bool one = false;
      int j = i - 1;
      for (; j >= 0 && lex.determiners.count(tokens[j]); --j) {
        const std::string& w = tokens[j];
        if (w == "left") side = merge_side(side, SIDE_LEFT);
        else if (w == "right") side = merge_side(side, SIDE_RIGHT);
        else if (w == "both" || w == "two") side = SIDE_BOTH;
        else if (w == "one" || w == "either" || w == "single" || w == "opposite" || w == "other") one = true;
      }
      const BodyNoun& noun = bn->second;
      if (side == SIDE_NONE && !one && (lemmas[i].plural || noun.plural_by_default)) side = SIDE_BOTH;
      Role role = ROLE_MOVER;
      const bool earlier_limb = std::any_of(mentions.begin(), mentions.end(),
                                            [](const BodyMention& m) { return m.role != ROLE_TARGET; });
      if (j >= 0) {
        const std::string& w = tokens[j];
        auto prev = std::find_if(mentions.begin(), mentions.end(), [&](const BodyMention& m) { return m.pos == j; });
        if (prev != mentions.end()) {
          role = prev->role;
        } else if (lex.instrument_preps.count(w)) {
          role = ROLE_INSTRUMENT;
        } else if (w == "on" && !earlier_limb) {
          role = noun.body_class == BODY_LEG ? ROLE_STANCE : ROLE_INSTRUMENT;
        } else if (lex.target_preps.count(w)) {
          role = ROLE_TARGET;
        } else {
          const ActionHit* governing = nullptr;
          for (const auto& a : actions)
            if (a.pos < i) governing = &a;
          if (governing && (governing->entry->flags & ACTION_CONTACT)) role = ROLE_TARGET;
        }
      }
      mentions.push_back({i, noun.body_class, side, role});
    }

    // Side the text names for each limb pair (instrument/mover/stance mentions).
    Side arm_side = SIDE_NONE, leg_side = SIDE_NONE;
    bool mover_named = false;
    for (const auto& m : mentions) {
      if (m.role == ROLE_TARGET) continue;
      if (m.role == ROLE_MOVER) mover_named = true;
      if (m.body_class == BODY_ARM) arm_side = merge_side(arm_side, m.side);
      if (m.body_class == BODY_LEG) leg_side = merge_side(leg_side, m.side);
    }

    PartScores s{};
    bool informative = false;
    // 3. Actions.
    for (const auto& a : actions) {
      if ((a.entry->flags & ACTION_GENERIC) && mover_named) continue;
      apply_profile(a.entry->profile, 1.0f, arm_side, leg_side, s);
      informative = true;
    }
    // 4. Named parts.
    for (const auto& m : mentions) {
      if (m.role == ROLE_TARGET) {
        if (m.body_class == BODY_TORSO) raise_to(s[PART_TORSO], 0.3f);
        continue;
      }
      informative = true;
      switch (m.body_class) {
        case BODY_ARM:
          apply_limbs(kMentionScore, LIMB_ONE, m.side, kNamedOtherArm, s[PART_LEFT_ARM], s[PART_RIGHT_ARM]);
          break;
        case BODY_LEG:
          if (m.role == ROLE_STANCE) {  // standing on one leg involves both: one holds, one lifts
            const Side both = m.side == SIDE_NONE ? SIDE_BOTH : m.side;
            apply_limbs(kMentionScore, LIMB_ONE, both, 0.8f, s[PART_LEFT_LEG], s[PART_RIGHT_LEG]);
          } else {
            apply_limbs(kMentionScore, LIMB_ONE, m.side, kNamedOtherArm, s[PART_LEFT_LEG], s[PART_RIGHT_LEG]);
          }
          break;
        case BODY_TORSO:
          raise_to(s[PART_TORSO], kMentionScore);
          break;
        case BODY_GLOBAL:
          raise_to(s[PART_GLOBAL], 0.8f);
          raise_to(s[PART_TORSO], 0.4f);
          break;
      }
    }
    // Objects ("play the guitar").
    for (int i = 0; i < n; ++i) {
      if (used[i]) continue;
      auto ob = lex.objects.find(lemma_words[i]);
      if (ob == lex.objects.end()) continue;
      used[i] = true;
      apply_profile(ob->second, kObjectWeight, arm_side, leg_side, s);
      informative = true;
    }
    // 5. Unknown words, only when nothing above spoke: the head word (the first content word
    //    with a vector; action phrases lead with their verb) borrows its neighbours' profile.
    if (!informative) {
      for (int i = 0; i < n; ++i) {
        if (used[i]) continue;
        const std::string& t = tokens[i];
        if (lex.neutral.count(t) || lex.determiners.count(t) || lex.instrument_preps.count(t) ||
            lex.target_preps.count(t) || is_number(t) || (t.size() > 4 && t.compare(t.size() - 2, 2, "ly") == 0))
          continue;
        ActionProfile p;
        float w = 0;
        if (neighbour_profile(t, p, w)) {
          apply_profile(p, w, arm_side, leg_side, s);
          break;
        }
      }
    }
    return s;
  }
};

Labeler::Labeler(std::shared_ptr<const WordVectors> vectors, bool learned)
    : impl_(std::make_shared<const Impl>(std::move(vectors), learned)) {}

PartScores Labeler::score(const std::string& text) const { return impl_->score(text); }
PartScores Labeler::rule_scores(const std::string& text) const { return impl_->rule_scores(text); }
bool Labeler::learned() const { return impl_->classifier != nullptr; }

const Labeler& default_labeler() {
  static const Labeler labeler = [] {
    std::shared_ptr<const WordVectors> vectors;
    try {
      vectors = WordVectors::load(WordVectors::default_path());
    } catch (const Error& e) {
      log_message(SINC_LOG_WARN, std::string("labeler: no word vectors, unknown words get no parts: ") + e.what());
    }
    return Labeler(vectors);
  }();
  return labeler;
}

std::vector<std::string> labeler_lexicon_words() {
  const Lexicon& lex = lexicon();
  std::vector<std::string> words(lex.known.begin(), lex.known.end());
  for (const auto& [form, lemma] : lex.irregular) words.push_back(form);
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  return words;
}

}  // namespace sinc
