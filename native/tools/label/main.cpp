// sinc-label: body-part labels for action text, and the accuracy tables of docs/LABELER.md.
//
//   sinc-label "wave with the right hand"          six scores and the involved parts
//   sinc-label --eval tests/data/labeler-eval.tsv  per-part / mean accuracy (paper protocol)
//              [--split dev|test|open|sealed|all] [--errors]
//   sinc-label --velocity-eval DATASET_FILE        velocity baseline and labeler vs ground truth
//   sinc-label --train-classifier OUT.inc --train TSV [--train TSV...] [--lambda 0.3] [--cv 5]
//              the learned stage from the open/dev rows (cross-validated), as C++ source
//   options: --vectors FILE (default: the shipped store), --no-vectors (lexicon only),
//            --rules-only (the lexicon rules without the learned classifier)
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "label_eval.h"
#include "sinc/error.h"
#include "sinc/labeler.h"
#include "sinc/part_classifier.h"
#include "sinc/word_vectors.h"
#include "../tool_cli.h"

namespace {

struct Options {
  std::vector<std::string> texts;
  std::string eval_path, velocity_path, vectors_path, split = "all", classifier_out;
  std::vector<std::string> train_sets, judge_sets;
  double lambda = 0.3;
  int folds = 5;
  bool no_vectors = false, errors = false, rules_only = false, learned_only = false;
};

// Reads the command line into `o`; -1 to go on, else the exit code (--help, bad options).
int parse(int argc, char** argv, Options& o) {
  CLI::App app{"Body-part labels for action text, and the accuracy tables of docs/LABELER.md.", "sinc-label"};
  app.add_option("texts", o.texts, "TEXT: print its six part scores and the involved parts");
  app.add_option("--eval", o.eval_path, "TSV: per-part / mean accuracy (paper protocol)");
  app.add_option("--split", o.split, "dev|test|open|sealed|all")
      ->check(CLI::IsMember({"dev", "test", "open", "sealed", "all"}))->capture_default_str();
  app.add_flag("--errors", o.errors, "list the wrong rows (never sealed ones)");
  app.add_option("--velocity-eval", o.velocity_path, "DATASET: velocity baseline and labeler vs ground truth");
  app.add_option("--train-classifier", o.classifier_out, "OUT.inc: the learned stage, as C++ source");
  app.add_option("--train", o.train_sets, "TSV of rows to learn from (repeatable)");
  app.add_option("--judge", o.judge_sets, "a --train TSV whose style the override margin is judged on (repeatable; "
                                          "default: every --train set)");
  app.add_option("--lambda", o.lambda, "L2 weight of the classifier")->capture_default_str();
  app.add_option("--cv", o.folds, "K cross-validation folds")->capture_default_str();
  app.add_option("--vectors", o.vectors_path, "FILE (default: the shipped store)");
  app.add_flag("--no-vectors", o.no_vectors, "lexicon only");
  app.add_flag("--rules-only", o.rules_only, "the lexicon rules without the learned classifier");
  app.add_flag("--learned-only", o.learned_only, "the learned classifier wherever it disagrees with the rules "
                                                 "(no override margins)");
  return sinc_tools::parse(app, argc, argv);
}

void check_options(const Options& o) {
  if (o.texts.empty() && o.eval_path.empty() && o.velocity_path.empty() && o.classifier_out.empty())
    throw sinc::Error("give a text, --eval TSV, --velocity-eval DATASET or --train-classifier OUT (see --help)");
  if (!o.classifier_out.empty() && (o.train_sets.empty() || o.no_vectors || !o.vectors_path.empty()))
    throw sinc::Error("--train-classifier needs --train TSV and the shipped word vectors (no --vectors / --no-vectors)");
}

int run(const Options& o) {
  std::shared_ptr<const sinc::WordVectors> vectors;
  if (!o.no_vectors) vectors = sinc::WordVectors::load(o.vectors_path.empty() ? sinc::WordVectors::default_path() : o.vectors_path);
  const sinc::Labeler labeler(vectors, !o.rules_only);
  if (!o.classifier_out.empty()) {
    sinc_label_tool::train_classifier(std::cout, labeler, *vectors, o.train_sets, o.judge_sets, o.lambda, o.folds,
                                     o.classifier_out);
    return 0;
  }
  const auto& names = sinc::part_names();
  for (const auto& text : o.texts) {
    const sinc::PartScores s = labeler.score(text);
    std::cout << text << "\n";
    for (int p = 0; p < sinc::kNumParts; ++p)
      std::printf("  %-10s %.2f%s\n", names[p], s[p], s[p] >= 0.5f ? "  *" : "");
  }
  if (!o.eval_path.empty()) {
    const auto items = sinc_label_tool::read_eval_set(o.eval_path);
    // The scores of the labeler asked for: the rules, the learned stage alone, or the two joined.
    std::vector<sinc::PartScores> scores;
    for (const auto& it : items) {
      if (!o.learned_only || !labeler.learned()) {
        scores.push_back(labeler.score(it.phrase));
        continue;
      }
      const sinc::PartScores rules = labeler.rule_scores(it.phrase);
      const auto x = sinc::part_classifier_features(it.phrase, rules, *vectors);
      scores.push_back(sinc::shipped_part_classifier().apply(x));
    }
    std::cout << "| split (phrases) | global | torso | left arm | right arm | left leg | right leg | mean | calibration |\n"
              << "|---|---|---|---|---|---|---|---|---|\n";
    std::ostringstream majority;
    sinc_label_tool::print_accuracy(majority, "majority guess, " + o.split, sinc_label_tool::majority_baseline(items, o.split));
    std::cout << majority.str().substr(0, majority.str().size() - 1) << " |\n";
    for (const std::string split : std::vector<std::string>{"dev", "test", "open", "sealed", "all"}) {
      if (o.split != "all" && split != o.split) continue;
      // Sealed rows are scored, never shown (they must not be looked at while tuning).
      const bool show = o.errors && split != "sealed" && split != "all";
      const auto a = sinc_label_tool::evaluate_scores(items, scores, split, show ? &std::cout : nullptr);
      if (a.phrases == 0) continue;
      std::ostringstream row;
      sinc_label_tool::print_accuracy(row, split, a);
      std::string line = row.str();
      char ece[32];
      std::snprintf(ece, sizeof ece, " %.3f |\n", sinc_label_tool::calibration_error(items, scores, split));
      std::cout << line.substr(0, line.size() - 1) << ece;
    }
  }
  if (!o.velocity_path.empty()) sinc_label_tool::velocity_eval(std::cout, labeler, o.velocity_path);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int code = parse(argc, argv, o); code >= 0) return code;
  return sinc_tools::run("sinc-label", [&]() {
    check_options(o);
    return run(o);
  });
}
