#include "label_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sinc/error.h"

namespace sinc_label_tool {

double Accuracy::mean() const {
  double sum = 0;
  for (int p = 0; p < sinc::kNumParts; ++p) sum += part(p);
  return sum / sinc::kNumParts;
}

std::vector<EvalItem> read_eval_set(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw sinc::Error("cannot open evaluation set '" + path + "'");
  std::vector<EvalItem> items;
  std::string line;
  bool header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, '\t');) f.push_back(cell);
    const std::string where = path + ":" + std::to_string(number);
    if (!header) {
      if (f.empty() || f[0] != "phrase") throw sinc::Error(where + ": expected the header row 'phrase<TAB>global...'");
      header = true;
      continue;
    }
    if (f.size() != 8 && f.size() != 9)  // phrase, six parts, split [, source]
      throw sinc::Error(where + ": expected 8 or 9 tab-separated fields, got " + std::to_string(f.size()));
    EvalItem it;
    it.phrase = f[0];
    it.split = f[7];
    it.line = number;
    for (int p = 0; p < sinc::kNumParts; ++p) {
      if (f[1 + p] != "y" && f[1 + p] != "n" && f[1 + p] != "s")
        throw sinc::Error(where + ": part " + sinc::part_names()[p] + " must be y, n or s, got '" + f[1 + p] + "'");
      it.truth[p] = f[1 + p][0];
    }
    if (it.split != "dev" && it.split != "test" && it.split != "open" && it.split != "sealed")
      throw sinc::Error(where + ": split must be dev, test, open or sealed");
    items.push_back(it);
  }
  if (items.empty()) throw sinc::Error(path + ": no evaluation rows");
  return items;
}

Accuracy evaluate_scores(const std::vector<EvalItem>& items, const std::vector<sinc::PartScores>& scores,
                         const std::string& split, std::ostream* errors) {
  Accuracy a;
  for (size_t i = 0; i < items.size(); ++i) {
    const auto& it = items[i];
    if (split != "all" && it.split != split) continue;
    ++a.phrases;
    const sinc::PartScores& s = scores[i];
    for (int p = 0; p < sinc::kNumParts; ++p) {
      if (it.truth[p] == 's') continue;
      const bool predicted = s[p] >= 0.5f, truth = it.truth[p] == 'y';
      ++a.total[p];
      if (predicted == truth) {
        ++a.correct[p];
      } else if (errors) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f", s[p]);
        *errors << "  [" << it.split << "] " << it.phrase << ": " << sinc::part_names()[p] << " = " << buf
                << ", truth " << (truth ? "yes" : "no") << "\n";
      }
    }
  }
  return a;
}

double calibration_error(const std::vector<EvalItem>& items, const std::vector<sinc::PartScores>& scores,
                         const std::string& split) {
  double conf[10] = {}, hits[10] = {}, n[10] = {}, total = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    if (split != "all" && items[i].split != split) continue;
    for (int p = 0; p < sinc::kNumParts; ++p) {
      if (items[i].truth[p] == 's') continue;
      const int b = std::min(9, static_cast<int>(scores[i][p] * 10));
      conf[b] += scores[i][p];
      hits[b] += items[i].truth[p] == 'y';
      n[b] += 1;
      total += 1;
    }
  }
  double ece = 0;
  for (int b = 0; b < 10; ++b)
    if (n[b] > 0) ece += std::abs(hits[b] - conf[b]) / total;
  return ece;
}

Accuracy evaluate(const sinc::Labeler& labeler, const std::vector<EvalItem>& items, const std::string& split,
                  std::ostream* errors) {
  std::vector<sinc::PartScores> scores(items.size(), sinc::PartScores{});
  for (size_t i = 0; i < items.size(); ++i)
    if (split == "all" || items[i].split == split)
      scores[i] = labeler.score(items[i].phrase);
  return evaluate_scores(items, scores, split, errors);
}

Accuracy majority_baseline(const std::vector<EvalItem>& items, const std::string& split) {
  std::array<int, sinc::kNumParts> yes{}, no{};
  Accuracy a;
  for (const auto& it : items) {
    if (split != "all" && it.split != split) continue;
    ++a.phrases;
    for (int p = 0; p < sinc::kNumParts; ++p) {
      yes[p] += it.truth[p] == 'y';
      no[p] += it.truth[p] == 'n';
    }
  }
  for (int p = 0; p < sinc::kNumParts; ++p) {
    a.total[p] = yes[p] + no[p];
    a.correct[p] = std::max(yes[p], no[p]);
  }
  return a;
}

Accuracy score_sets(const std::vector<sinc::PartSet>& predicted, const std::vector<sinc::PartSet>& truth) {
  Accuracy a;
  for (size_t i = 0; i < predicted.size(); ++i) {
    ++a.phrases;
    for (int p = 0; p < sinc::kNumParts; ++p) {
      const auto part = static_cast<sinc::BodyPart>(p);
      ++a.total[p];
      a.correct[p] += predicted[i].has(part) == truth[i].has(part);
    }
  }
  return a;
}

void print_accuracy(std::ostream& out, const std::string& title, const Accuracy& a) {
  char buf[256];
  out << "| " << title << " (" << a.phrases << ") |";
  for (int p = 0; p < sinc::kNumParts; ++p) {
    std::snprintf(buf, sizeof buf, " %.3f (%d) |", a.part(p), a.total[p]);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, " **%.3f** |\n", a.mean());
  out << buf;
}

}  // namespace sinc_label_tool
