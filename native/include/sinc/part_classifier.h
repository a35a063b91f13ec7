// The labeler's learned stage: one logistic regression per body part over the rules' scores and
// the phrase's word vectors, trained on hand-labelled phrases written by others (the open half
// of tests/data/labeler-eval-sources.tsv) and ours (the dev half of tests/data/labeler-eval.tsv).
// The rules know the lexicon; the regression learns where their conventions and the words of
// free phrases ("ZombieWalk", "playground - climb") disagree with what people mark. Its output
// is a probability per part (calibration: docs/LABELER.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sinc/parts.h"
#include "sinc/word_vectors.h"

namespace sinc {

// Feature layout: rule scores (6), rule decisions >= 0.5 (6), normalised mean vector of the
// content words (100), normalised vector of the first content word with a vector (100), side
// words (left / right / both-or-plural: 3), bias (1).
constexpr int kPartClassifierFeatures = 2 * kNumParts + 2 * WordVectors::kDim + 3 + 1;

std::vector<float> part_classifier_features(const std::string& text, const PartScores& rule_scores,
                                            const WordVectors& vectors);
// Whether any content word of the phrase had a word vector (the mean-vector block is not zero).
bool part_classifier_saw_a_word(const std::vector<float>& features);

struct PartClassifier {
  // weights[p] has kPartClassifierFeatures entries; probability = sigmoid(weights[p] . x).
  std::array<std::vector<float>, kNumParts> weights;
  int store_words = 0;  // size of the word-vector store it was trained with (a mismatch disables it)

  PartScores apply(const std::vector<float>& features) const;
};

// One labelled phrase: features and per-part truth (1 yes, 0 no, -1 not judged).
struct PartExample {
  std::vector<float> features;
  std::array<int, kNumParts> truth{};
};

// L2-regularised logistic regression per part (Newton's method; the bias is regularised too,
// which the rule features make harmless). Deterministic.
PartClassifier train_part_classifier(const std::vector<PartExample>& examples, double lambda, int store_words);

// The shipped weights (native/src/text/part_classifier_weights.inc, written by part_classifier_source).
const PartClassifier& shipped_part_classifier();

// C++ source holding the weights, for native/src/text/part_classifier_weights.inc.
std::string part_classifier_source(const PartClassifier& c, const std::string& provenance);

}  // namespace sinc
