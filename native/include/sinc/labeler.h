// Action text -> which of the six body parts it involves (our offline replacement for
// the paper's GPT-3 step). Deterministic; a lexicon of body-part words, side words and
// action verbs, generalised to unknown words by nearest labelled neighbours in word-vector space.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sinc/parts.h"
#include "sinc/word_vectors.h"

namespace sinc {

class Labeler {
 public:
  // vectors may be null (lexicon only; unknown verbs then get no parts from similarity).
  // learned: the rules' scores go through the shipped per-part classifier (part_classifier.h)
  // when vectors are given and match the store it was trained with; false = the rules alone.
  explicit Labeler(std::shared_ptr<const WordVectors> vectors, bool learned = true);
  PartScores score(const std::string& text) const;
  // The lexicon rules alone (the classifier's input features, and its fallback).
  PartScores rule_scores(const std::string& text) const;
  // Whether score() uses the learned classifier.
  bool learned() const;
  PartSet parts(const std::string& text) const { return part_set_from_scores(score(text)); }
 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

// Process-wide labeler over the default word-vector store (loaded once, thread-safe).
const Labeler& default_labeler();

// The content words of the labeler's lexicon: actions, objects, body parts, irregular forms
// (the word-vector builder keeps them all, and their near neighbours, in the store).
std::vector<std::string> labeler_lexicon_words();

}  // namespace sinc
