// sinc-label --train-classifier: the labeler's learned stage from the hand-labelled sets. Only
// rows marked open (outside sources) or dev (ours) are read; sealed and test rows never are.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "label_eval.h"
#include "sinc/error.h"
#include "sinc/part_classifier.h"

namespace sinc_label_tool {

namespace {

bool trainable(const EvalItem& it) { return it.split == "open" || it.split == "dev"; }

sinc::PartExample example_of(const sinc::PartScores& rules, const sinc::WordVectors& vectors, const EvalItem& it) {
  sinc::PartExample e;
  e.features = sinc::part_classifier_features(it.phrase, rules, vectors);
  for (int p = 0; p < sinc::kNumParts; ++p) e.truth[p] = it.truth[p] == 'y' ? 1 : it.truth[p] == 'n' ? 0 : -1;
  return e;
}

// Expected calibration error over 10 equal-width probability bins of every judged (row, part).
double calibration_error(const std::vector<sinc::PartExample>& ex, const std::vector<sinc::PartScores>& pred) {
  double conf[10] = {}, hits[10] = {}, n[10] = {}, total = 0;
  for (size_t i = 0; i < ex.size(); ++i)
    for (int p = 0; p < sinc::kNumParts; ++p) {
      if (ex[i].truth[p] < 0) continue;
      const int b = std::min(9, static_cast<int>(pred[i][p] * 10));
      conf[b] += pred[i][p];
      hits[b] += ex[i].truth[p];
      n[b] += 1;
      total += 1;
    }
  double ece = 0;
  for (int b = 0; b < 10; ++b)
    if (n[b] > 0) ece += std::abs(hits[b] - conf[b]) / total;
  return ece;
}

}  // namespace

void train_classifier(std::ostream& out, const sinc::Labeler& labeler, const sinc::WordVectors& vectors,
                      const std::vector<std::string>& set_paths, double lambda, int folds, const std::string& out_path) {
  sinc::check(folds >= 2 && folds <= 50, "--cv must be in [2, 50], got " + std::to_string(folds));
  sinc::check(lambda > 0 && lambda < 1e6, "--lambda must be in (0, 1e6)");
  std::vector<EvalItem> items;
  for (const auto& path : set_paths)
    for (const auto& it : read_eval_set(path))
      if (trainable(it)) items.push_back(it);
  sinc::check(!items.empty(), "--train-classifier: the sets have no open or dev rows");
  std::vector<sinc::PartScores> rules(items.size());
  std::vector<sinc::PartExample> ex;
  for (size_t i = 0; i < items.size(); ++i) {
    rules[i] = labeler.rule_scores(items[i].phrase);
    ex.push_back(example_of(rules[i], vectors, items[i]));
  }

  // K-fold cross-validation: a fixed shuffle (rng() % n, the same with any standard library).
  std::vector<int> order(items.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::mt19937 rng(0);
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::vector<sinc::PartScores> cv(items.size());
  for (int k = 0; k < folds; ++k) {
    std::vector<sinc::PartExample> train;
    for (size_t j = 0; j < order.size(); ++j)
      if (static_cast<int>(j % folds) != k) train.push_back(ex[order[j]]);
    const auto c = sinc::train_part_classifier(train, lambda, vectors.size());
    for (size_t j = k; j < order.size(); j += folds) cv[order[j]] = c.apply(ex[order[j]].features);
  }
  out << "| " << folds << "-fold cross-validation (rows) | global | torso | left arm | right arm | left leg | right leg | mean |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const char* split : {"open", "dev"}) {
    const auto a = evaluate_scores(items, rules, split, nullptr);
    if (a.phrases == 0) continue;
    print_accuracy(out, std::string("rules, ") + split, a);
    print_accuracy(out, std::string("classifier, ") + split, evaluate_scores(items, cv, split, nullptr));
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "calibration error (10 bins, cross-validated): rules %.3f, classifier %.3f\n",
                calibration_error(ex, rules), calibration_error(ex, cv));
  out << buf;

  const auto c = sinc::train_part_classifier(ex, lambda, vectors.size());
  std::string provenance = "trained on " + std::to_string(items.size()) + " open/dev rows of";
  for (const auto& p : set_paths) provenance += " " + p;
  std::snprintf(buf, sizeof buf, "\nlambda %g; word-vector store of %d words", lambda, vectors.size());
  provenance += buf;
  std::ofstream f(out_path);
  if (!f) throw sinc::Error("cannot write '" + out_path + "'");
  f << sinc::part_classifier_source(c, provenance);
  if (!f) throw sinc::Error("writing '" + out_path + "' failed");
  out << "wrote " << out_path << " (rebuild to ship it)\n";
}

}  // namespace sinc_label_tool
