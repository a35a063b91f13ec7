// The repertoire check (sinc/repertoire.h): exact stems first, then word-vector synonyms.
#include "sinc/repertoire.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "sinc/error.h"

namespace sinc {
namespace {

// Words that carry no action: function words, sentence templates' glue and generic fillers.
const std::unordered_set<std::string>& filler_words() {
  static const std::unordered_set<std::string> words = {
      "a", "an", "the", "with", "of", "to", "and", "in", "on", "at", "his", "her", "their", "its", "by",
      "while", "from", "for", "up", "is", "then", "as", "same", "time", "simultaneously", "during", "do",
      "does", "doing", "make", "makes", "making", "some", "something", "someone", "again", "little", "bit",
      "very", "really", "just", "person", "man", "woman", "he", "she", "they", "it", "also", "both", "one",
      "two", "three", "times", "once", "twice", "around", "into", "over", "down", "back", "off", "out",
      "your", "my", "own", "like", "way", "go", "goes", "keep", "keeps", "start", "starts", "being", "be",
      "are", "this", "that", "there", "here", "other", "each", "all", "few", "more", "now",
      "place", "spot", "ahead", "about"};
  return words;
}

std::vector<float> unit(std::vector<float> v) {
  double n = 0;
  for (float x : v) n += double(x) * x;
  if (n <= 0) return {};
  const float inv = static_cast<float>(1.0 / std::sqrt(n));
  for (float& x : v) x *= inv;
  return v;
}

double dot(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += double(a[i]) * b[i];
  return s;
}

// Everyday words for actions the data shows under another word.
const std::unordered_map<std::string, std::string>& synonyms() {
  static const std::unordered_map<std::string, std::string> table = {
      {"stroll", "walk"},   {"amble", "walk"},    {"saunter", "walk"},  {"wander", "walk"},  {"march", "walk"},
      {"stride", "walk"},   {"trudge", "walk"},   {"pace", "walk"},     {"step", "walk"},    {"strut", "walk"},
      {"hike", "walk"},     {"jog", "run"},       {"sprint", "run"},    {"race", "run"},     {"rush", "run"},
      {"leap", "jump"},     {"bounce", "jump"},   {"spring", "jump"},   {"bound", "jump"},   {"skip", "hop"},
      {"crouch", "squat"},  {"kneel", "squat"},   {"duck", "squat"},    {"idle", "stand"},   {"rest", "stand"},
      {"pause", "stand"},   {"stay", "stand"},    {"freeze", "stand"},  {"remain", "stand"}, {"hit", "punch"},
      {"jab", "punch"},     {"strike", "punch"},  {"fight", "box"},     {"toss", "throw"},   {"hurl", "throw"},
      {"pitch", "throw"},   {"lob", "throw"},     {"greet", "wave"},    {"hello", "wave"},   {"hi", "wave"},
      {"goodbye", "wave"},  {"bye", "wave"},      {"lift", "raise"},    {"hoist", "raise"},  {"reach", "raise"},
      {"boogie", "dance"},  {"groove", "dance"},  {"twirl", "dance"},   {"sway", "dance"},   {"curtsy", "bow"},
      {"lay", "lie"},       {"recline", "lie"},   {"stomp", "kick"},    {"rotate", "turn"},  {"pivot", "turn"},
      {"swivel", "turn"},   {"spin", "turn"},     {"backward", "backwards"}, {"forwards", "forward"},
      {"sideways", "sidestep"}, {"creep", "sneak"}, {"prowl", "sneak"},  {"stalk", "sneak"},
  };
  return table;
}

}  // namespace

std::string repertoire_synonym(const std::string& stem) {
  auto it = synonyms().find(stem);
  return it == synonyms().end() ? std::string() : it->second;
}

std::string repertoire_stem(const std::string& word) {
  std::string w;
  for (char c : word) w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto strip = [&](const std::string& suffix) {
    if (w.size() >= suffix.size() + 3 && w.compare(w.size() - suffix.size(), suffix.size(), suffix) == 0) {
      w.erase(w.size() - suffix.size());
      // "hopping" -> "hopp" -> "hop": a doubled final consonant
      if (w.size() >= 4 && w[w.size() - 1] == w[w.size() - 2] && !std::strchr("aeiousl", w.back())) w.pop_back();
      return true;
    }
    return false;
  };
  if (strip("ing") || strip("ed")) return w;
  if (w.size() >= 5 && w.compare(w.size() - 3, 3, "hes") == 0) return w.substr(0, w.size() - 2);  // "punches"
  if (w.size() >= 4 && w.back() == 's' && w[w.size() - 2] != 's') w.pop_back();
  return w;
}

Repertoire::Repertoire(std::vector<std::string> phrases, std::shared_ptr<const WordVectors> vectors)
    : phrases_(std::move(phrases)), vectors_(std::move(vectors)) {
  sinc::check(vectors_ != nullptr, "Repertoire: no word vectors");
  sinc::check(!phrases_.empty(), "Repertoire: no phrases");
  std::set<std::string> stems;
  std::vector<float> v(WordVectors::kDim);
  for (const std::string& p : phrases_) {
    std::vector<float> mean(WordVectors::kDim, 0.0f);
    for (const std::string& w : WordVectors::tokenize(p)) {
      if (filler_words().count(w)) continue;
      stems.insert(repertoire_stem(w));
      if (vectors_->lookup(w, v.data()))
        for (int i = 0; i < WordVectors::kDim; ++i) mean[i] += v[i];
    }
    phrase_vecs_.push_back(unit(mean));
  }
  words_.assign(stems.begin(), stems.end());
}

std::vector<std::string> Repertoire::words() const { return words_; }

RepertoireCheck Repertoire::check(const std::string& text) const {
  RepertoireCheck out;
  std::vector<float> v(WordVectors::kDim), mean(WordVectors::kDim, 0.0f);
  for (const std::string& w : WordVectors::tokenize(text)) {
    if (filler_words().count(w) || w.size() < 2) continue;
    const bool has_vector = vectors_->lookup(w, v.data());
    if (has_vector)
      for (int i = 0; i < WordVectors::kDim; ++i) mean[i] += v[i];
    const std::string stem = repertoire_stem(w);
    if (std::binary_search(words_.begin(), words_.end(), stem)) continue;
    const std::string same = repertoire_synonym(stem);
    if (!same.empty() && std::binary_search(words_.begin(), words_.end(), same)) continue;
    if (!has_vector) continue;  // unknown to the vectors: WordVectors::unknown_words reports it
    if (std::find(out.outside.begin(), out.outside.end(), w) == out.outside.end()) out.outside.push_back(w);
  }
  const std::vector<float> q = unit(mean);
  if (!q.empty()) {
    std::vector<std::pair<double, size_t>> scored;
    for (size_t i = 0; i < phrase_vecs_.size(); ++i)
      if (!phrase_vecs_[i].empty()) scored.emplace_back(-dot(q, phrase_vecs_[i]), i);
    std::sort(scored.begin(), scored.end());
    for (const auto& [score, i] : scored) {
      if (out.nearest.size() == 3) break;
      if (std::find(out.nearest.begin(), out.nearest.end(), phrases_[i]) == out.nearest.end())
        out.nearest.push_back(phrases_[i]);
    }
  }
  return out;
}

}  // namespace sinc
