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
#include "sinc/word_vectors.h"

namespace {

struct Options {
  std::vector<std::string> texts;
  std::string eval_path, velocity_path, vectors_path, split = "all", classifier_out;
  std::vector<std::string> train_sets;
  double lambda = 0.3;
  int folds = 5;
  bool no_vectors = false, errors = false, rules_only = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw sinc::Error("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--eval") o.eval_path = next();
    else if (a == "--velocity-eval") o.velocity_path = next();
    else if (a == "--vectors") o.vectors_path = next();
    else if (a == "--split") o.split = next();
    else if (a == "--no-vectors") o.no_vectors = true;
    else if (a == "--rules-only") o.rules_only = true;
    else if (a == "--train-classifier") o.classifier_out = next();
    else if (a == "--train") o.train_sets.push_back(next());
    else if (a == "--lambda") o.lambda = std::stod(next());
    else if (a == "--cv") o.folds = std::stoi(next());
    else if (a == "--errors") o.errors = true;
    else if (a == "-h" || a == "--help") {
      std::cout << "usage: sinc-label TEXT... | --eval TSV [--split dev|test|open|sealed|all] [--errors] | "
                   "--velocity-eval DATASET\n       | --train-classifier OUT.inc --train TSV... [--lambda L] [--cv K]\n"
                   "       [--vectors FILE | --no-vectors] [--rules-only]\n";
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      throw sinc::Error("unknown option '" + a + "' (see --help)");
    } else {
      o.texts.push_back(a);
    }
  }
  if (o.split != "dev" && o.split != "test" && o.split != "open" && o.split != "sealed" && o.split != "all")
    throw sinc::Error("--split must be dev, test, open, sealed or all, got '" + o.split + "'");
  if (o.texts.empty() && o.eval_path.empty() && o.velocity_path.empty() && o.classifier_out.empty())
    throw sinc::Error("give a text, --eval TSV, --velocity-eval DATASET or --train-classifier OUT (see --help)");
  if (!o.classifier_out.empty() && (o.train_sets.empty() || o.no_vectors || !o.vectors_path.empty()))
    throw sinc::Error("--train-classifier needs --train TSV and the shipped word vectors (no --vectors / --no-vectors)");
  return o;
}

int run(const Options& o) {
  std::shared_ptr<const sinc::WordVectors> vectors;
  if (!o.no_vectors) vectors = sinc::WordVectors::load(o.vectors_path.empty() ? sinc::WordVectors::default_path() : o.vectors_path);
  const sinc::Labeler labeler(vectors, !o.rules_only);
  if (!o.classifier_out.empty()) {
    sinc_label_tool::train_classifier(std::cout, labeler, *vectors, o.train_sets, o.lambda, o.folds, o.classifier_out);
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
    std::cout << "| split (phrases) | global | torso | left arm | right arm | left leg | right leg | mean |\n"
              << "|---|---|---|---|---|---|---|---|\n";
    sinc_label_tool::print_accuracy(std::cout, "majority guess, " + o.split, sinc_label_tool::majority_baseline(items, o.split));
    if (o.split == "all") {
      for (const char* split : {"dev", "test", "open", "sealed", "all"}) {
        // Sealed rows are scored, never shown (they must not be looked at while tuning).
        const bool show = o.errors && std::string(split) != "sealed" && std::string(split) != "all";
        const auto a = sinc_label_tool::evaluate(labeler, items, split, show ? &std::cout : nullptr);
        if (a.phrases > 0) sinc_label_tool::print_accuracy(std::cout, split, a);
      }
    } else {
      const bool show = o.errors && o.split != "sealed";  // sealed rows are scored, never shown
      sinc_label_tool::print_accuracy(std::cout, o.split, sinc_label_tool::evaluate(labeler, items, o.split, show ? &std::cout : nullptr));
    }
  }
  if (!o.velocity_path.empty()) sinc_label_tool::velocity_eval(std::cout, labeler, o.velocity_path);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "sinc-label: " << e.what() << "\n";
    return 1;
  }
}
