// sinc-label --train-classifier: the labeler's learned stage from the hand-labelled sets. Only
// rows marked open (outside sources) or dev (ours) are read; sealed and test rows never are.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "../../src/text/learned_stage.h"  // private to the text layer: how rules and learned join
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


// Accuracy of the given scores on the rows of one style.
Accuracy style_accuracy(const std::vector<EvalItem>& items, const std::vector<int>& style, int s,
                        const std::vector<sinc::PartScores>& scores) {
  std::vector<EvalItem> rows;
  std::vector<sinc::PartScores> picked;
  for (size_t i = 0; i < items.size(); ++i)
    if (style[i] == s) {
      rows.push_back(items[i]);
      picked.push_back(scores[i]);
    }
  return evaluate_scores(rows, picked, "all", nullptr);
}

// Each part's margin (learned_stage.h): of 0, 0.05, ..., 0.5 the one whose worst judged style
// gains most over the rules on that part (ties: the higher mean over the judged styles). Prints
// one table: per style, the rules' and the joined labeler's mean accuracy at the chosen margins.
sinc::PartMargins margin_table(std::ostream& out, const std::string& title, const std::vector<EvalItem>& items,
                               const std::vector<int>& style, const std::vector<std::string>& set_paths,
                               const std::vector<bool>& judged, const std::vector<sinc::PartScores>& rules,
                               const std::vector<sinc::PartScores>& learned) {
  const int styles = static_cast<int>(set_paths.size());
  std::vector<Accuracy> rules_acc(styles);
  for (int s = 0; s < styles; ++s) rules_acc[s] = style_accuracy(items, style, s, rules);
  sinc::PartMargins best{};
  std::array<double, sinc::kNumParts> best_worst, best_mean;
  best_worst.fill(-1e9);
  best_mean.fill(-1e9);
  for (int k = 0; k <= 10; ++k) {
    sinc::PartMargins margins;
    margins.fill(0.05f * static_cast<float>(k));
    std::vector<sinc::PartScores> joined(items.size());
    for (size_t i = 0; i < items.size(); ++i) joined[i] = sinc::join_rules_and_learned(rules[i], learned[i], margins);
    std::array<double, sinc::kNumParts> worst, mean{};
    worst.fill(1e9);
    for (int s = 0; s < styles; ++s) {
      if (!judged[s]) continue;
      const Accuracy a = style_accuracy(items, style, s, joined);
      for (int p = 0; p < sinc::kNumParts; ++p) {
        worst[p] = std::min(worst[p], a.part(p) - rules_acc[s].part(p));
        mean[p] += a.part(p);
      }
    }
    for (int p = 0; p < sinc::kNumParts; ++p)
      if (worst[p] > best_worst[p] + 1e-9 || (std::abs(worst[p] - best_worst[p]) <= 1e-9 && mean[p] > best_mean[p])) {
        best[p] = margins[p];
        best_worst[p] = worst[p];
        best_mean[p] = mean[p];
      }
  }
  std::vector<sinc::PartScores> joined(items.size());
  for (size_t i = 0; i < items.size(); ++i) joined[i] = sinc::join_rules_and_learned(rules[i], learned[i], best);
  char buf[96];
  out << "\n| " << title << " | margins |";
  for (int s = 0; s < styles; ++s) out << " " << set_paths[s] << (judged[s] ? " (judged)" : "") << ": rules / joined |";
  out << "\n|---|---|";
  for (int s = 0; s < styles; ++s) out << "---|";
  out << "\n| |";
  for (int p = 0; p < sinc::kNumParts; ++p) {
    std::snprintf(buf, sizeof buf, "%s%.2f", p ? " " : " ", best[p]);
    out << buf;
  }
  out << " |";
  for (int s = 0; s < styles; ++s) {
    std::snprintf(buf, sizeof buf, " %.3f / %.3f |", rules_acc[s].mean(), style_accuracy(items, style, s, joined).mean());
    out << buf;
  }
  out << "\n";
  return best;
}

// The margins by which the learned stage must be sure to overrule the rules (learned_stage.h),
// chosen across the styles of the training sets (one style per set file): on the K-fold rows
// (folds drawn over all sets, so each style is scored by classifiers that learned every style).
// The leave-one-style-out table (each set scored by a classifier trained on the other sets
// only) shows what a style the stage never saw can expect; it is printed, not used.
sinc::PartMargins choose_override_margins(std::ostream& out, const std::vector<EvalItem>& items,
                                          const std::vector<int>& style, const std::vector<std::string>& set_paths,
                                          const std::vector<bool>& judged, const std::vector<sinc::PartScores>& rules,
                                          const std::vector<sinc::PartScores>& cv,
                                          const std::vector<sinc::PartExample>& ex, double lambda, int store_words) {
  const sinc::PartMargins margins = margin_table(out, "K-fold over all sets", items, style, set_paths, judged, rules, cv);
  std::vector<sinc::PartScores> held_out(items.size());
  for (int s = 0; s < static_cast<int>(set_paths.size()); ++s) {
    std::vector<sinc::PartExample> train;
    for (size_t i = 0; i < ex.size(); ++i)
      if (style[i] != s) train.push_back(ex[i]);
    if (train.empty()) continue;
    const auto c = sinc::train_part_classifier(train, lambda, store_words);
    for (size_t i = 0; i < ex.size(); ++i)
      if (style[i] == s) held_out[i] = c.apply(ex[i].features);
  }
  margin_table(out, "leave-one-style-out (its own margins; not used)", items, style, set_paths, judged, rules, held_out);
  return margins;
}

}  // namespace

void train_classifier(std::ostream& out, const sinc::Labeler& labeler, const sinc::WordVectors& vectors,
                      const std::vector<std::string>& set_paths, const std::vector<std::string>& judge_paths,
                      double lambda, int folds, const std::string& out_path) {
  sinc::check(folds >= 2 && folds <= 50, "--cv must be in [2, 50], got " + std::to_string(folds));
  sinc::check(lambda > 0 && lambda < 1e6, "--lambda must be in (0, 1e6)");
  std::vector<EvalItem> items;
  std::vector<int> style;  // the set (file) of each row: a style of phrasing
  for (size_t k = 0; k < set_paths.size(); ++k)
    for (const auto& it : read_eval_set(set_paths[k]))
      if (trainable(it)) {
        items.push_back(it);
        style.push_back(static_cast<int>(k));
      }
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
                calibration_error(items, rules, "all"), calibration_error(items, cv, "all"));
  out << buf;
    std::vector<bool> judged(set_paths.size(), judge_paths.empty());
  for (size_t k = 0; k < set_paths.size(); ++k)
    for (const auto& j : judge_paths) judged[k] = judged[k] || j == set_paths[k];
  const sinc::PartMargins margins =
      choose_override_margins(out, items, style, set_paths, judged, rules, cv, ex, lambda, vectors.size());

  const auto c = sinc::train_part_classifier(ex, lambda, vectors.size());
  std::string provenance = "trained on " + std::to_string(items.size()) + " open/dev rows of";
  for (const auto& p : set_paths) provenance += " " + p;
  std::snprintf(buf, sizeof buf, "\nlambda %g; word-vector store of %d words", lambda, vectors.size());
  provenance += buf;
  std::ofstream f(out_path);
  if (!f) throw sinc::Error("cannot write '" + out_path + "'");
  std::string margin_list;
  for (int p = 0; p < sinc::kNumParts; ++p) {
    std::snprintf(buf, sizeof buf, "%s%.2ff", p ? ", " : "", margins[p]);
    margin_list += buf;
  }
  provenance += "; override margins (global ... right leg) " + margin_list + ", judged on";
  for (const auto& j : judge_paths) provenance += " " + j;
  f << sinc::part_classifier_source(c, provenance);
  f << "constexpr float kShippedOverrideMargins[" << sinc::kNumParts << "] = {" << margin_list << "};\n";
  if (!f) throw sinc::Error("writing '" + out_path + "' failed");
  out << "wrote " << out_path << " (rebuild to ship it)\n";
}

}  // namespace sinc_label_tool
