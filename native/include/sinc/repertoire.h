// What the model was shown: the action phrases of its training data, and a check that names the
// words of a text no shown action uses (so a "cartwheel" gets a warning, not a silent walk).
//
//   Repertoire r(dataset_action_phrases(), vectors);
//   RepertoireCheck c = r.check("do a cartwheel");   // c.outside = {"cartwheel"}, c.nearest = {...}
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sinc/word_vectors.h"

namespace sinc {

struct RepertoireCheck {
  // Content words of the text that no known phrase uses, nor a listed synonym of one
  // (repertoire_synonym), in text order; words the vectors lack are left to
  // WordVectors::unknown_words.
  std::vector<std::string> outside;
  // Up to three known phrases nearest the text (mean word vectors, cosine), nearest first.
  std::vector<std::string> nearest;
};

class Repertoire {
 public:
  // Word vectors do not tell synonyms from opposites (sit~stand 0.74, fall~turn 0.70, while
  // stroll~walk is 0.50: tests/native/test_repertoire.cpp), so a word outside the phrases counts
  // as known only through the curated synonym table (repertoire_synonym).

  Repertoire(std::vector<std::string> phrases, std::shared_ptr<const WordVectors> vectors);
  RepertoireCheck check(const std::string& text) const;
  const std::vector<std::string>& phrases() const { return phrases_; }
  // The words the phrases use (lower-cased, with crude inflections stripped), sorted.
  std::vector<std::string> words() const;

 private:
  std::vector<std::string> phrases_;
  std::shared_ptr<const WordVectors> vectors_;
  std::vector<std::string> words_;           // known content words (stems)
  std::vector<std::vector<float>> phrase_vecs_;  // unit mean vectors of phrases_
};

// A word's stem for matching: lower-case, with -ing, -ed, -es/-s stripped where the rest is a
// word of at least three letters ("jumping" -> "jump", "waves" -> "wave", "hopped" -> "hop").
std::string repertoire_stem(const std::string& word);
// The known word a user's word stands for ("stroll" -> "walk", "leap" -> "jump", "idle" ->
// "stand"), or "" when the table has none. Stems in, stem out.
std::string repertoire_synonym(const std::string& stem);

}  // namespace sinc
