// Accuracy tables for sinc-label: the labeler on the hand-labelled evaluation set, and the
// velocity baseline + labeler on real dataset clips against their ground-truth parts.
#pragma once
#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "sinc/labeler.h"
#include "sinc/parts.h"
#include "sinc/word_vectors.h"

namespace sinc_label_tool {

// One row of tests/data/labeler-eval.tsv: 'y' = 1, 'n' = 0, 's' = sometimes (ignored).
struct EvalItem {
  std::string phrase, split;
  std::array<char, sinc::kNumParts> truth{};
  int line = 0;
};

struct Accuracy {
  std::array<int, sinc::kNumParts> correct{}, total{};
  int phrases = 0;
  double part(int p) const { return total[p] ? double(correct[p]) / total[p] : 0.0; }
  double mean() const;  // mean of the per-part accuracies (as the paper's table)
};

// Throws sinc::Error naming the file and line on a malformed row.
std::vector<EvalItem> read_eval_set(const std::string& path);
// split: "dev", "test", "open", "sealed" or "all"; errors (optional) gets one line per wrong part.
Accuracy evaluate(const sinc::Labeler& labeler, const std::vector<EvalItem>& items, const std::string& split,
                  std::ostream* errors);
// The same for given scores (one per item, in order).
Accuracy evaluate_scores(const std::vector<EvalItem>& items, const std::vector<sinc::PartScores>& scores,
                         const std::string& split, std::ostream* errors);
// Trains the part classifier on the open/dev rows of the sets, prints its K-fold
// cross-validated accuracy and calibration, picks the margin by which it must be sure to
// overrule the rules (judged on judge_paths' styles; empty: every set), and writes the weights
// and the margin as C++ source to out_path.
// vectors: the store the labeler was built with (the shipped one: the weights are for it).
void train_classifier(std::ostream& out, const sinc::Labeler& labeler, const sinc::WordVectors& vectors,
                      const std::vector<std::string>& set_paths, const std::vector<std::string>& judge_paths,
                      double lambda, int folds, const std::string& out_path);
// Expected calibration error over 10 equal-width probability bins of every judged (row, part)
// of the split.
double calibration_error(const std::vector<EvalItem>& items, const std::vector<sinc::PartScores>& scores,
                         const std::string& split);
// Constant guess per part: its more frequent y/n answer in the same rows (an optimistic floor).
Accuracy majority_baseline(const std::vector<EvalItem>& items, const std::string& split);
Accuracy score_sets(const std::vector<sinc::PartSet>& predicted, const std::vector<sinc::PartSet>& truth);
void print_accuracy(std::ostream& out, const std::string& title, const Accuracy& a);
// Loads a dataset file (sinc-data build) and prints both tables over its clips.
void velocity_eval(std::ostream& out, const sinc::Labeler& labeler, const std::string& dataset_path);

}  // namespace sinc_label_tool
