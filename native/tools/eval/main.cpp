// sinc-eval: the paper's evaluation (DESIGN §5) on our fixed test sets.
//   sinc-eval --model M [--evaluator E] [--data DATASET] [--set single|pairs|unseen|all]
//             [--method sinc|compose|single] [--template and|while] [--limit N] [--seed S]
//             [--unseen-pairs FILE] [--sample] [--json out.json] [--strips DIR]
//   sinc-eval --real [--data DATASET] [--set ...] [--limit N]   (animator metrics of real motions)
//   sinc-eval --baseline reference|first-action --evaluator E ...  (scores real motions as if
//             generated: the references themselves = the metrics' ceiling; first-action = clip A
//             alone, without B's action, on pairs)
// Prints one markdown table row per set (the columns of docs/RESULTS.md); progress on stderr.
// --evaluator may be repeated: the motions are generated once and scored by each (rows "E1", "E2");
// without one, the TEMOS and retrieval columns are dashes (null in the JSON).
#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/file_write.h"
#include "sinc/eval.h"
#include "sinc/log.h"
#include "sinc/paths.h"
#include "sinc/render.h"
#include "sinc/threads.h"
#include "../tool_cli.h"

namespace {

using Json = nlohmann::ordered_json;

// A figure rounded to `digits` decimals (the JSON keeps what the tables show, not float noise).
double rounded(double v, int digits) {
  const double k = std::pow(10.0, digits);
  return std::round(v * k) / k;
}

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

Json positional_json(const sinc::PositionalErrors& e) {
  return {{"ape_root", rounded(e.ape_root, 5)},   {"ape_traj", rounded(e.ape_traj, 5)},
          {"ape_local", rounded(e.ape_local, 5)}, {"ape_global", rounded(e.ape_global, 5)},
          {"ave_root", rounded(e.ave_root, 5)},   {"ave_traj", rounded(e.ave_traj, 5)},
          {"ave_local", rounded(e.ave_local, 5)}, {"ave_global", rounded(e.ave_global, 5)},
          {"ape_part", rounded(e.ape_part, 5)},   {"ave_part", rounded(e.ave_part, 5)},
          {"frames", e.frames},                   {"part_frames", e.part_frames}};
}

Json animator_json(const sinc::AnimatorMetrics& a) {
  return {{"foot_skate_speed", rounded(a.foot_skate_speed, 5)}, {"foot_skate_ratio", rounded(a.foot_skate_ratio, 5)},
          {"foot_contact_ratio", rounded(a.foot_contact_ratio, 5)}, {"penetration_mean", rounded(a.penetration_mean, 6)},
          {"penetration_max", rounded(a.penetration_max, 5)}, {"penetration_ratio", rounded(a.penetration_ratio, 5)},
          {"jitter", rounded(a.jitter, 4)}, {"frames", a.frames}};
}

const char* kHeader =
    "| set | method | n | APE root | APE traj | APE local | APE global | AVE root | AVE traj | AVE local | "
    "AVE global | APE B | AVE B | TEMOS | R@1 | R@2 | R@3 | R@5 | R@10 | MedR | cands | skate m/s | skate % | pen. mm | jitter m/s3 |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";

std::string animator_cells(const sinc::AnimatorMetrics& a) {
  return fmt(a.foot_skate_speed) + " | " + fmt(100 * a.foot_skate_ratio, 1) + " | " + fmt(1000 * a.penetration_mean, 2) +
         " | " + fmt(a.jitter, 1) + " |";
}

// "APE B | AVE B" of pairs; dashes where the set has no second action (single actions).
std::string part_cells(const sinc::PositionalErrors& e) {
  return e.part_frames > 0 ? fmt(e.ape_part) + " | " + fmt(e.ave_part) + " | " : std::string("- | - | ");
}

// "TEMOS | R@1 ... | cands | " of a scored result; dashes without an evaluator.
std::string evaluator_cells(const sinc::EvalResult& r) {
  if (!r.evaluator_scored) return "- | - | - | - | - | - | - | - | ";
  const auto& q = r.retrieval;
  return fmt(r.temos_score) + " | " + fmt(100 * q.r1, 1) + " | " + fmt(100 * q.r2, 1) + " | " + fmt(100 * q.r3, 1) +
         " | " + fmt(100 * q.r5, 1) + " | " + fmt(100 * q.r10, 1) + " | " + fmt(q.median_rank, 1) + " | " +
         std::to_string(q.candidates) + " | ";
}

std::string result_row(const sinc::EvalResult& r) {
  const auto& e = r.positional;
  return "| " + r.set_name + " | " + r.method + " | " + std::to_string(r.items) + " | " + fmt(e.ape_root) + " | " +
         fmt(e.ape_traj) + " | " + fmt(e.ape_local) + " | " + fmt(e.ape_global) + " | " + fmt(e.ave_root) + " | " +
         fmt(e.ave_traj) + " | " + fmt(e.ave_local) + " | " + fmt(e.ave_global) + " | " + part_cells(e) +
         evaluator_cells(r) + animator_cells(r.animator);
}

// The "temos_score", "retrieval" and "part_scores" members: null when no evaluator scored.
void add_evaluator_json(Json& out, const sinc::EvalResult& r) {
  if (!r.evaluator_scored) {
    out["temos_score"] = nullptr;
    out["retrieval"] = nullptr;
    return;
  }
  const auto& q = r.retrieval;
  out["temos_score"] = rounded(r.temos_score, 5);
  out["retrieval"] = {{"r1", rounded(q.r1, 4)}, {"r2", rounded(q.r2, 4)}, {"r3", rounded(q.r3, 4)},
                      {"r5", rounded(q.r5, 4)}, {"r10", rounded(q.r10, 4)},
                      {"median_rank", rounded(q.median_rank, 1)}, {"candidates", q.candidates}};
  out["part_scores"] = r.part_scored ? Json{{"first", rounded(r.part_score_first, 5)},
                                            {"second", rounded(r.part_score_second, 5)}}
                                     : Json(nullptr);
}

Json item_json(const sinc::EvalResult& r, const sinc::EvalItemResult& it) {
  Json j = {{"id", it.id}, {"content", it.content}, {"text", it.text}, {"frames", it.frames},
            {"temos_score", r.evaluator_scored ? Json(rounded(it.temos_score, 5)) : Json(nullptr)},
            {"retrieval_rank", r.evaluator_scored ? Json(it.retrieval_rank) : Json(nullptr)}};
  if (r.part_scored) j["part_scores"] = {rounded(it.part_score_first, 5), rounded(it.part_score_second, 5)};
  j["positional"] = positional_json(it.positional);
  return j;
}

std::string safe_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s.substr(0, 80);
}

// Strips of the lowest- and highest-scoring items (generated above, reference below): by TEMOS
// score, or by global APE (low = good) without an evaluator.
void write_strips(const std::string& dir, const sinc::EvalResult& r, const std::vector<sinc::EvalItem>& items,
                  int count) {
  std::filesystem::create_directories(dir);
  std::vector<int> order(r.per_item.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto badness = [&](int i) {
    return r.evaluator_scored ? -r.per_item[i].temos_score : r.per_item[i].positional.ape_global;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return badness(a) > badness(b); });
  auto write = [&](int i, const std::string& tag) {
    sinc::StripParams sp;
    sp.title = r.per_item[i].text + (r.evaluator_scored ? "  (TEMOS " + fmt(r.per_item[i].temos_score) + ")"
                                                        : "  (APE " + fmt(r.per_item[i].positional.ape_global) + " m)");
    const std::string stem = dir + "/" + r.set_name + "-" + safe_name(r.method) + "-" + tag + "-" + safe_name(r.per_item[i].text);
    sinc::write_png_strip(r.motions[i], stem + "-generated.png", sp);
    sp.title = "reference: " + items[i].id;
    sinc::write_png_strip(items[i].reference, stem + "-reference.png", sp);
  };
  const int n = static_cast<int>(order.size());
  for (int k = 0; k < std::min(count, n); ++k) write(order[k], "worst" + std::to_string(k + 1));
  for (int k = 0; k < std::min(count, n); ++k) write(order[n - 1 - k], "best" + std::to_string(k + 1));
}

}  // namespace

int main(int argc, char** argv) {
  sinc::set_compute_threads(1);  // DESIGN §4
  sinc::log_set_callback([](sinc::LogLevel level, const std::string& msg) {
    if (level >= sinc::SINC_LOG_WARN) std::fprintf(stderr, "%s\n", msg.c_str());
  });
  std::string model_path, data_path, set_name = "all", json_path, strips_dir, method, text_template = "and";
  std::string unseen_path = sinc::models_dir() + "/unseen-pairs.txt";
  bool real = false, no_evaluator = false;
  std::vector<std::string> evaluator_paths;  // several: motions generated once, scored by each
  std::string baseline;
  int strips_count = 3;
  sinc::EvalSetParams sp = sinc::eval_set_params_default();
  sinc::EvalParams ep = sinc::eval_params_default();
  CLI::App app{"The paper's evaluation (DESIGN §5) on our fixed test sets: one markdown row per set (the columns "
               "of docs/RESULTS.md). --real: animator metrics of the real motions; --baseline: real motions scored "
               "as if generated (reference = the metrics' ceiling; first-action = clip A alone on pairs).",
               "sinc-eval"};
  app.add_option("--model", model_path, "M.sinc to evaluate");
  app.add_option("--evaluator", evaluator_paths,
                 "E.sinc; repeatable (generate once, score with each); default <models dir>/evaluator/model.sinc");
  app.add_flag("--no-evaluator", no_evaluator, "no TEMOS score or retrieval");
  app.add_option("--data", data_path, "DATASET (default: $SINC_DATA_CACHE/dataset-20fps.bin)");
  app.add_option("--set", set_name, "single|pairs|unseen|all")->capture_default_str();
  app.add_option("--method", method, "sinc|compose|single");
  app.add_option("--template", text_template, "and|while: how a pair's texts are joined")
      ->check(CLI::IsMember({"and", "while"}))->capture_default_str();
  app.add_option("--limit", sp.limit, "N items per set (0: all)")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", sp.seed, "S")->capture_default_str();
  app.add_option("--unseen-pairs", unseen_path,
                 "FILE of the pairs kept out of training (the one given to sinc-train --exclude-pairs)")
      ->capture_default_str();
  app.add_flag("--sample", ep.sample, "sample the latent (default: its mean)");
  app.add_option("--max-seconds", sp.max_seconds, "S: longest item");
  app.add_option("--json", json_path, "out.json: every figure, per item too");
  app.add_option("--strips", strips_dir, "DIR: PNG strips of the best and worst items");
  app.add_option("--strips-count", strips_count, "N best and N worst")->check(CLI::NonNegativeNumber);
  app.add_flag("--real", real, "animator metrics of the real motions");
  app.add_option("--baseline", baseline, "reference|first-action")->check(CLI::IsMember({"reference", "first-action"}));
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  const bool unseen_path_given = app.count("--unseen-pairs") > 0;
  return sinc_tools::run("sinc-eval", [&]() {
    ep.seed = sp.seed;
    if (!method.empty()) ep.method = sinc::generate_method_from_name(method);
    sp.text_template = text_template == "while" ? sinc::TEXT_WHILE : sinc::TEXT_AT_THE_SAME_TIME;
    // The committed evaluator (models/evaluator) scores by default, so TEMOS and R@k re-run anywhere.
    const std::string committed = sinc::models_dir() + "/evaluator/model.sinc";
    if (evaluator_paths.empty() && !no_evaluator && std::filesystem::exists(committed)) evaluator_paths.push_back(committed);
    if (data_path.empty()) {
      const char* cache = std::getenv("SINC_DATA_CACHE");
      data_path = std::string(cache && *cache ? cache : "build/data-cache") + "/dataset-20fps.bin";
    }
    std::vector<sinc::EvalSet> sets;
    if (set_name == "all") sets = {sinc::EVAL_SET_SINGLE, sinc::EVAL_SET_PAIRS, sinc::EVAL_SET_UNSEEN};
    else sets = {sinc::eval_set_from_name(set_name)};
    for (auto s : sets)
      if (s == sinc::EVAL_SET_UNSEEN) {
        if (!unseen_path_given && !std::filesystem::exists(unseen_path) && set_name == "all") {
          std::fprintf(stderr, "no %s: skipping the unseen set\n", unseen_path.c_str());
          sets.pop_back();
          break;
        }
        sp.unseen_pairs = sinc::content_pairs_read(unseen_path);
      }
    if (!real && model_path.empty() && baseline.empty())
      throw sinc::Error("--model (or --baseline) is required (or --real)");

    const sinc::Dataset data = sinc::dataset_load(data_path);
    Json json_sets = Json::array();
    if (real) {
      std::printf("| set | motions | n | skate m/s | skate %% | pen. mm | jitter m/s3 | contact %% | pen. max mm | pen. frames %% |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n");
      for (auto s : sets) {
        const auto items = sinc::eval_set_build(data, s, sp);
        const sinc::AnimatorMetrics a = sinc::evaluate_reference_animator(items);
        std::printf("| %s | real | %zu | %s %s | %s | %s |\n", sinc::eval_set_name(s), items.size(),
                    animator_cells(a).c_str(), fmt(100 * a.foot_contact_ratio, 1).c_str(),
                    fmt(1000 * a.penetration_max, 1).c_str(), fmt(100 * a.penetration_ratio, 1).c_str());
        std::fflush(stdout);
        json_sets.push_back({{"set", sinc::eval_set_name(s)}, {"motions", "real"}, {"items", items.size()},
                             {"animator", animator_json(a)}});
      }
    } else {
      std::unique_ptr<sinc::Model> model;
      if (baseline.empty()) model = std::make_unique<sinc::Model>(sinc::Model::load(model_path));
      std::vector<sinc::Model> evaluators;
      for (const auto& e : evaluator_paths) evaluators.push_back(sinc::Model::load(e));
      // No evaluator: one unscored pass (positional and animator metrics only).
      const size_t passes = std::max<size_t>(1, evaluators.size());
      auto evaluator_at = [&](size_t k) { return evaluators.empty() ? nullptr : &evaluators[k]; };
      ep.keep_motions = true;
      std::printf("%s\n", kHeader);
      for (auto s : sets) {
        const auto items = sinc::eval_set_build(data, s, sp);
        // Set (c) has only a few contents: its retrieval negatives also come from set (b).
        sinc::EvalParams set_ep = ep;
        if (s == sinc::EVAL_SET_UNSEEN) {
          sinc::EvalSetParams all_pairs = sp;
          all_pairs.limit = 0;
          for (const auto& it : sinc::eval_set_build(data, sinc::EVAL_SET_PAIRS, all_pairs))
            set_ep.negative_pool.emplace_back(it.text, it.content);
        }
        sinc::EvalResult first;
        if (model) {
          first = sinc::evaluate(*model, evaluator_at(0), items, set_ep, [&](int done, int total) {
            std::fprintf(stderr, "\r%s: %d/%d", sinc::eval_set_name(s), done, total);
          });
        } else {
          std::vector<sinc::Motion> motions;
          for (const auto& it : items)
            motions.push_back(baseline == "first-action" && it.first_action.frames() > 0 ? it.first_action : it.reference);
          first = sinc::evaluate_motions(evaluator_at(0), items, motions, set_ep, "real:" + baseline);
          first.motions = motions;
        }
        for (size_t k = 0; k < passes; ++k) {
        sinc::EvalResult r = k == 0 ? first : sinc::evaluate_motions(evaluator_at(k), items, first.motions, set_ep, first.method);
        r.set_name = sinc::eval_set_name(s);
        if (evaluators.size() > 1) r.method += " E" + std::to_string(k + 1);
        std::fprintf(stderr, "  (%.1f s)\n", r.seconds);
        std::printf("%s\n", result_row(r).c_str());
        std::fflush(stdout);
        if (!strips_dir.empty() && k == 0) write_strips(strips_dir, r, items, strips_count);
        Json set_json = {{"set", r.set_name},
                         {"evaluator", evaluators.empty() ? Json(nullptr) : Json(evaluator_paths[k])},
                         {"method", r.method}, {"items", r.items}, {"seconds", rounded(r.seconds, 1)},
                         {"positional", positional_json(r.positional)}};
        add_evaluator_json(set_json, r);
        set_json["animator"] = animator_json(r.animator);
        set_json["per_item"] = Json::array();
        for (const auto& it : r.per_item) set_json["per_item"].push_back(item_json(r, it));
        json_sets.push_back(std::move(set_json));
        }
      }
    }
    if (!json_path.empty()) {
      const Json out = {{"model", baseline.empty() ? model_path : "baseline:" + baseline},
                        {"evaluators", evaluator_paths}, {"data", data_path}, {"seed", sp.seed},
                        {"limit", sp.limit}, {"template", text_template}, {"sample", ep.sample},
                        {"sets", json_sets}};
      sinc::write_file_atomically(json_path, out.dump(1) + "\n");
    }
    return 0;
  });
}
