// sinc-label --velocity-eval: the velocity baseline and the text labeler on real clips,
// against the clips' ground-truth part sets (dataset_labels.h).
#include <cstdio>
#include <map>
#include <set>

#include "label_eval.h"
#include "sinc/dataset.h"
#include "sinc/error.h"
#include "sinc/velocity_baseline.h"

namespace sinc_label_tool {

void velocity_eval(std::ostream& out, const sinc::Labeler& labeler, const std::string& dataset_path) {
  const sinc::Dataset data = sinc::dataset_load(dataset_path);
  std::vector<const sinc::Clip*> clips;
  for (const auto& c : data.clips)
    if (c.motion.frames() >= 2) clips.push_back(&c);
  if (clips.size() < 2) throw sinc::Error(dataset_path + ": fewer than 2 clips with motion");

  std::vector<sinc::PartSpeeds> speeds;
  std::vector<sinc::PartSet> truth;
  for (const auto* c : clips) {
    speeds.push_back(sinc::part_speeds(c->motion));
    truth.push_back(c->parts);
  }
  const sinc::PartSpeedStats stats = sinc::PartSpeedStats::fit(speeds);
  auto velocity_at = [&](double threshold) {
    std::vector<sinc::PartSet> pred;
    for (const auto& s : speeds) pred.push_back(sinc::velocity_parts(s, stats, threshold));
    return score_sets(pred, truth);
  };
  double best_threshold = 0, best_mean = -1;
  for (int k = -20; k <= 30; ++k) {
    const double th = k * 0.1;
    const double m = velocity_at(th).mean();
    if (m > best_mean + 1e-12) { best_mean = m; best_threshold = th; }
  }

  // Text labeler: the canonical sentence (texts[0]) and every sentence of every clip.
  std::vector<sinc::PartSet> by_first, all_pred, all_truth;
  for (const auto* c : clips) {
    by_first.push_back(labeler.parts(c->texts.at(0)));
    for (const auto& t : c->texts) {
      all_pred.push_back(labeler.parts(t));
      all_truth.push_back(c->parts);
    }
  }
  // Distinct actions (dataset + content label), so frequent labels (walk) do not dominate.
  std::map<std::string, size_t> first_of_content;
  for (size_t i = 0; i < clips.size(); ++i) first_of_content.emplace(clips[i]->dataset + "/" + clips[i]->content, i);
  std::vector<sinc::PartSet> distinct_pred, distinct_truth, distinct_velocity;
  for (const auto& [key, i] : first_of_content) {
    distinct_pred.push_back(by_first[i]);
    distinct_truth.push_back(truth[i]);
  }

  char buf[160];
  out << "clips: " << clips.size() << " (" << first_of_content.size() << " distinct dataset/content labels) from "
      << dataset_path << "\n";
  out << "| method | global | torso | left arm | right arm | left leg | right leg | mean |\n|---|---|---|---|---|---|---|---|\n";
  print_accuracy(out, "velocity, threshold z > 0", velocity_at(0.0));
  std::snprintf(buf, sizeof buf, "velocity, best threshold z > %.1f (tuned on these clips)", best_threshold);
  print_accuracy(out, buf, velocity_at(best_threshold));
  print_accuracy(out, "labeler on texts[0], per clip", score_sets(by_first, truth));
  print_accuracy(out, "labeler on every sentence", score_sets(all_pred, all_truth));
  print_accuracy(out, "labeler, distinct labels", score_sets(distinct_pred, distinct_truth));

  // Where the labeler disagrees with the table, once per distinct label.
  out << "\nlabeler disagreements (distinct labels):\n";
  for (const auto& [key, i] : first_of_content) {
    if (by_first[i] == truth[i]) continue;
    std::string p, t;
    for (const auto& n : sinc::part_set_names(by_first[i])) p += (p.empty() ? "" : ",") + n;
    for (const auto& n : sinc::part_set_names(truth[i])) t += (t.empty() ? "" : ",") + n;
    out << "  " << key << " '" << clips[i]->texts[0] << "': labeler {" << p << "}, truth {" << t << "}\n";
  }
}

}  // namespace sinc_label_tool
