// Test sets (a) single, (b) pairs, (c) unseen pairs, and the evaluation loop: generate at the
// reference length, then APE/AVE, TEMOS score, retrieval ranks and animator metrics.
#include "sinc/eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "sinc/compose.h"
#include "sinc/parts.h"
#include "sinc/skeleton.h"
#include "sinc/error.h"
#include "sinc/log.h"
#include "sinc/resample.h"

namespace sinc {
namespace {

constexpr int kMaxDrawAttemptsPerItem = 50;

bool uses_lower_body(PartSet s) {
  return s.has(PART_GLOBAL) || s.has(PART_LEFT_LEG) || s.has(PART_RIGHT_LEG);
}

// The clip's sentence without its style adverb (texts[1] when texts[0] carries the style,
// see dataset_labels.h), for joining two actions into one text.
const std::string& plain_text(const Clip& c) {
  const bool styled = !c.style.empty() && c.style != "normal" && c.texts.size() > 1;
  return styled ? c.texts[1] : c.texts[0];
}

Motion center_crop(const Motion& m, int max_frames) {
  if (m.frames() <= max_frames) return m;
  const int begin = (m.frames() - max_frames) / 2;
  return m.slice(begin, begin + max_frames);
}

int frames_for(double seconds, double fps) { return static_cast<int>(std::lround(seconds * fps)); }

std::vector<const Clip*> usable_test_clips(const Dataset& data, const EvalSetParams& p) {
  std::vector<const Clip*> out;
  for (const Clip* c : data.split("test")) {
    if (c->texts.empty() || c->parts.empty()) continue;
    if (c->motion.frames() < frames_for(p.min_seconds, c->motion.fps)) continue;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Clip* a, const Clip* b) { return a->id < b->id; });
  return out;
}

// A (lower body / global) first, B second; reference = their ground-truth composite.
EvalItem make_pair_item(const Clip& a, const Clip& b, const EvalSetParams& p) {
  EvalItem it;
  it.id = a.id + " + " + b.id;
  it.content = a.content + " + " + b.content;
  it.actions = {plain_text(a), plain_text(b)};
  it.text = join_actions(it.actions, p.text_template);
  Motion ref = compose_motions(a.motion, a.parts, b.motion, b.parts, TRIM_CENTERED).motion;
  it.reference = center_crop(ref, frames_for(p.max_seconds, ref.fps));
  // A alone on the same frames: the compositor trims both to the common length, centred.
  const int common = ref.frames();
  const int begin = (a.motion.frames() - common) / 2;
  it.first_action = center_crop(a.motion.slice(begin, begin + common), frames_for(p.max_seconds, ref.fps));
  for (int j = 1; j < kNumBodyJoints; ++j)
    if (b.parts.has(joint_part(j))) it.second_action_joints.push_back(j);
  const Motion b_at = at_fps(b.motion, a.motion.fps);
  const int b_begin = (b_at.frames() - common) / 2;
  it.second_action = center_crop(b_at.slice(b_begin, b_begin + common), frames_for(p.max_seconds, ref.fps));
  it.first_action_parts = a.parts;
  it.second_action_parts = b.parts;
  return it;
}

// Draws `count` distinct compatible (a, b) pairs; `pick` returns the two clips of one
// draw (k = number of the item being drawn). Stops early when no new pair turns up.
template <typename Pick>
std::vector<EvalItem> draw_pairs(int count, std::mt19937_64& rng, const EvalSetParams& p, Pick pick) {
  std::vector<EvalItem> items;
  std::set<std::pair<const Clip*, const Clip*>> seen;
  int misses = 0;
  while (static_cast<int>(items.size()) < count && misses < kMaxDrawAttemptsPerItem * std::max(1, count)) {
    auto [a, b] = pick(static_cast<int>(items.size()), rng);
    if (!a || !b || !parts_compatible(a->parts, b->parts) || !seen.insert({a, b}).second) {
      ++misses;
      continue;
    }
    const int common = std::min(a->motion.frames(), b->motion.frames());
    if (common < frames_for(p.min_seconds, a->motion.fps)) {
      ++misses;
      continue;
    }
    items.push_back(make_pair_item(*a, *b, p));
  }
  return items;
}

const Clip* pick_one(const std::vector<const Clip*>& v, std::mt19937_64& rng) {
  if (v.empty()) return nullptr;
  return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
}

std::vector<EvalItem> build_single(const std::vector<const Clip*>& clips, const EvalSetParams& p,
                                   std::mt19937_64& rng) {
  std::vector<const Clip*> order = clips;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<EvalItem> items;
  for (const Clip* c : order) {
    EvalItem it;
    it.id = c->id;
    it.content = c->content;
    it.actions = {c->texts[0]};
    it.text = c->texts[0];
    it.reference = center_crop(c->motion, frames_for(p.max_seconds, c->motion.fps));
    items.push_back(std::move(it));
  }
  return items;
}

std::vector<EvalItem> build_pairs(const std::vector<const Clip*>& clips, const EvalSetParams& p,
                                  std::mt19937_64& rng) {
  std::vector<const Clip*> lower, upper;
  for (const Clip* c : clips) (uses_lower_body(c->parts) ? lower : upper).push_back(c);
  check(!lower.empty() && !upper.empty(),
        "eval pairs: the test split needs clips with legs/global parts (" + std::to_string(lower.size()) +
            ") and clips with only arm/torso parts (" + std::to_string(upper.size()) + ")");
  // B is drawn among A's compatible partners so every draw counts.
  return draw_pairs(p.pair_count, rng, p, [&](int, std::mt19937_64& r) {
    const Clip* a = pick_one(lower, r);
    std::vector<const Clip*> partners;
    for (const Clip* b : upper)
      if (parts_compatible(a->parts, b->parts)) partners.push_back(b);
    return std::make_pair(a, pick_one(partners, r));
  });
}

std::vector<EvalItem> build_unseen(const std::vector<const Clip*>& clips, const EvalSetParams& p,
                                   std::mt19937_64& rng) {
  check(!p.unseen_pairs.empty(), "eval unseen: no content pairs given (pass the --exclude-pairs file of training)");
  std::map<std::string, std::vector<const Clip*>> by_content;
  for (const Clip* c : clips) by_content[c->content].push_back(c);
  struct Usable {
    std::vector<const Clip*> first, second;
  };
  std::vector<Usable> usable;
  std::string why;
  for (const auto& [ca, cb] : p.unseen_pairs) {
    auto ia = by_content.find(ca), ib = by_content.find(cb);
    if (ia == by_content.end() || ib == by_content.end()) {
      why += " '" + ca + "'+'" + cb + "': " + (ia == by_content.end() ? ca : cb) + " has no test clip;";
      continue;
    }
    if (!parts_compatible(ia->second[0]->parts, ib->second[0]->parts)) {
      why += " '" + ca + "'+'" + cb + "': ground-truth parts overlap;";
      continue;
    }
    // Lower-body action first, as in set (b).
    const bool swap = !uses_lower_body(ia->second[0]->parts) && uses_lower_body(ib->second[0]->parts);
    usable.push_back(swap ? Usable{ib->second, ia->second} : Usable{ia->second, ib->second});
  }
  if (!why.empty()) log_message(SINC_LOG_WARN, "eval unseen: skipped pairs:" + why);
  check(!usable.empty(), "eval unseen: none of the " + std::to_string(p.unseen_pairs.size()) +
                             " content pairs can be built from the test split:" + why);
  return draw_pairs(p.unseen_count, rng, p, [&](int k, std::mt19937_64& r) {
    const Usable& u = usable[static_cast<size_t>(k) % usable.size()];
    return std::make_pair(pick_one(u.first, r), pick_one(u.second, r));
  });
}

}  // namespace

EvalSet eval_set_from_name(const std::string& name) {
  if (name == "single") return EVAL_SET_SINGLE;
  if (name == "pairs") return EVAL_SET_PAIRS;
  if (name == "unseen") return EVAL_SET_UNSEEN;
  throw Error("unknown evaluation set '" + name + "' (expected single, pairs or unseen)");
}

const char* eval_set_name(EvalSet set) {
  switch (set) {
    case EVAL_SET_SINGLE: return "single";
    case EVAL_SET_PAIRS: return "pairs";
    case EVAL_SET_UNSEEN: return "unseen";
  }
  return "?";
}

ContentPairs content_pairs_parse(const std::string& text, const std::string& where) {
  ContentPairs out;
  std::istringstream in(text);
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream ls(line);
    std::string a, b, extra;
    if (!(ls >> a)) continue;
    if (!(ls >> b) || (ls >> extra))
      throw Error(where + ":" + std::to_string(no) + ": expected two content labels");
    if (a == b) throw Error(where + ":" + std::to_string(no) + ": a pair needs two different labels, got '" + a + "' twice");
    out.emplace_back(a, b);
  }
  return out;
}

ContentPairs content_pairs_read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open content-pairs file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return content_pairs_parse(ss.str(), path);
}

EvalSetParams eval_set_params_default() { return EvalSetParams{}; }
EvalParams eval_params_default() { return EvalParams{}; }

std::vector<EvalItem> eval_set_build(const Dataset& data, EvalSet set, const EvalSetParams& p) {
  check(p.limit >= 0, "eval set: limit must be >= 0");
  check(p.pair_count > 0 && p.unseen_count > 0, "eval set: set sizes must be positive");
  check(std::isfinite(p.min_seconds) && std::isfinite(p.max_seconds) && p.min_seconds > 0 &&
            p.max_seconds >= p.min_seconds && p.max_seconds <= kMaxGenerateSeconds,
        "eval set: need 0 < min_seconds <= max_seconds <= " + std::to_string(static_cast<int>(kMaxGenerateSeconds)));
  const std::vector<const Clip*> clips = usable_test_clips(data, p);
  check(!clips.empty(), "eval set: the dataset has no usable test clip (split 'test', >= " +
                            std::to_string(p.min_seconds) + " s, with text and parts)");
  // One stream per set, so the sets do not depend on each other.
  std::mt19937_64 rng(p.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(set) + 1);
  std::vector<EvalItem> items = set == EVAL_SET_SINGLE ? build_single(clips, p, rng)
                                : set == EVAL_SET_PAIRS ? build_pairs(clips, p, rng)
                                                        : build_unseen(clips, p, rng);
  check(!items.empty(), std::string("eval set ") + eval_set_name(set) + ": no item could be drawn");
  if (p.limit > 0 && static_cast<int>(items.size()) > p.limit) items.resize(p.limit);
  return items;
}

AnimatorMetrics evaluate_reference_animator(const std::vector<EvalItem>& items) {
  std::vector<AnimatorMetrics> per;
  for (const auto& it : items) per.push_back(animator_metrics(joint_track_from_motion(it.reference)));
  return animator_metrics_mean(per);
}

EvalResult evaluate(const Model& model, const Model* evaluator, const std::vector<EvalItem>& items,
                    const EvalParams& p, const std::function<void(int, int)>& progress) {
  check(!items.empty(), "evaluate: no items");
  const auto start = std::chrono::steady_clock::now();
  const double fps = model.config().fps;
  const int n = static_cast<int>(items.size());
  std::vector<Motion> generated;
  for (int i = 0; i < n; ++i) {
    const EvalItem& it = items[i];
    const int frames = std::min(at_fps(it.reference, fps).frames(), model.config().max_frames);
    check(frames >= 2, "evaluate: item '" + it.id + "' is shorter than 2 frames");
    GenerateParams g = generate_params_default();
    g.seconds = frames / fps;
    g.samples = 1;
    g.mean = !p.sample;
    g.seed = p.seed + static_cast<uint64_t>(i);
    g.method = p.method;
    g.actions = p.method == GENERATE_SINC ? std::vector<std::string>{it.text} : it.actions;
    generated.push_back(model.generate(g).at(0));
    if (progress) progress(i + 1, n);
  }
  const char* method = p.method == GENERATE_SINC ? "sinc" : p.method == GENERATE_COMPOSE ? "compose" : "single";
  EvalResult r = evaluate_motions(evaluator, items, generated, p, method);
  if (p.keep_motions) r.motions = std::move(generated);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
// Retrieval: each generated motion (its evaluator mean in gen_mu) against its own text and 31
// texts of other contents, drawn with a fixed seed; every query gets the same number of
// candidates. Fills r.retrieval and each item's rank.
void score_retrieval(const Model& evaluator, const std::vector<EvalItem>& items, const std::vector<float>& gen_mu,
                     const EvalParams& p, EvalResult& r) {
  const int n = static_cast<int>(items.size());
  const int d = evaluator.config().latent_dim;
  std::vector<std::string> texts;
  std::vector<std::string> text_content;
  std::map<std::string, int> text_index;
  auto add_text = [&](const std::string& text, const std::string& content) {
    if (text_index.emplace(text, static_cast<int>(texts.size())).second) {
      texts.push_back(text);
      text_content.push_back(content);
    }
  };
  for (const auto& it : items) add_text(it.text, it.content);
  for (const auto& [text, content] : p.negative_pool) add_text(text, content);
  std::vector<std::vector<int>> pools(n);
  size_t smallest = texts.size();
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < static_cast<int>(texts.size()); ++k)
      if (text_content[k] != items[i].content) pools[i].push_back(k);
    smallest = std::min(smallest, pools[i].size());
  }
  const int negatives = std::min(p.retrieval_candidates - 1, static_cast<int>(smallest));
  check(negatives >= 1, "evaluate: retrieval needs texts of at least two different contents");
  if (negatives < p.retrieval_candidates - 1)
    log_message(SINC_LOG_WARN, "evaluate: only " + std::to_string(negatives) +
                                   " texts of other contents per query; retrieval uses " +
                                   std::to_string(negatives + 1) + " candidates");
  const std::vector<float> text_mu = evaluator.encode_text_mean(texts);
  std::mt19937_64 rng(p.seed ^ 0xA5A5A5A5ull);
  std::vector<std::vector<double>> sim(n);
  for (int i = 0; i < n; ++i) {
    std::vector<int>& pool = pools[i];
    std::shuffle(pool.begin(), pool.end(), rng);
    pool.resize(negatives);
    pool.insert(pool.begin(), text_index[items[i].text]);
    for (int k : pool) sim[i].push_back(cosine_similarity(gen_mu.data() + static_cast<size_t>(i) * d,
                                                          text_mu.data() + static_cast<size_t>(k) * d, d));
  }
  r.retrieval = retrieval_scores(sim);
  for (int i = 0; i < n; ++i) {
    int rank = 1;
    for (size_t k = 1; k < sim[i].size(); ++k) rank += sim[i][k] >= sim[i][0];
    r.per_item[i].retrieval_rank = rank;
  }
}
}  // namespace

EvalResult evaluate_motions(const Model* evaluator, const std::vector<EvalItem>& items,
                            const std::vector<Motion>& motions, const EvalParams& p, const std::string& method) {
  check(!items.empty(), "evaluate: no items");
  check(motions.size() == items.size(), "evaluate: " + std::to_string(motions.size()) + " motions for " +
                                            std::to_string(items.size()) + " items");
  check(p.retrieval_candidates >= 2, "evaluate: retrieval needs at least 2 candidates");
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(items.size());

  EvalResult r;
  r.method = method;
  r.items = n;
  r.evaluator_scored = evaluator != nullptr;
  std::vector<PositionalErrors> pos;
  std::vector<AnimatorMetrics> anim;
  std::vector<float> gen_mu;
  for (int i = 0; i < n; ++i) {
    const EvalItem& it = items[i];
    const Motion& gen = motions[i];
    gen.validate("evaluate: motion of item '" + it.id + "'");
    const Motion full_ref = at_fps(it.reference, gen.fps);
    const int frames = std::min(full_ref.frames(), gen.frames());
    check(frames >= 2, "evaluate: item '" + it.id + "' has fewer than 2 frames to compare");
    const Motion ref = full_ref.slice(0, frames);

    EvalItemResult ir;
    ir.id = it.id;
    ir.content = it.content;
    ir.text = it.text;
    ir.frames = frames;
    ir.positional = positional_errors(joint_track_from_motion(gen), joint_track_from_motion(ref),
                                      it.second_action_joints);
    ir.animator = animator_metrics(joint_track_from_motion(gen));
    pos.push_back(ir.positional);
    anim.push_back(ir.animator);
    if (evaluator) {
      // The evaluator sees both at its own rate.
      const double eval_fps = evaluator->config().fps;
      const int d = evaluator->config().latent_dim;
      const auto mu = evaluator->encode_motion_mean({at_fps(gen, eval_fps), at_fps(ref, eval_fps)});
      gen_mu.insert(gen_mu.end(), mu.begin(), mu.begin() + d);
      ir.temos_score = temos_score(mu.data(), mu.data() + d, d);
      r.temos_score += ir.temos_score;
      if (!it.second_action.trans.empty()) {
        // Each action on its own parts, inside its own real clip (see EvalResult::part_scored).
        const Motion a_real = at_fps(it.first_action, eval_fps), b_real = at_fps(it.second_action, eval_fps);
        const Motion g = at_fps(gen, eval_fps);
        const auto pm = evaluator->encode_motion_mean({with_parts_of(a_real, g, it.first_action_parts), a_real,
                                                       with_parts_of(b_real, g, it.second_action_parts), b_real});
        ir.part_score_first = temos_score(pm.data(), pm.data() + d, d);
        ir.part_score_second = temos_score(pm.data() + 2 * d, pm.data() + 3 * d, d);
        r.part_score_first += ir.part_score_first;
        r.part_score_second += ir.part_score_second;
        r.part_scored = true;
      }
    }
    r.per_item.push_back(std::move(ir));
  }
  r.temos_score /= n;
  r.part_score_first /= n;
  r.part_score_second /= n;
  r.positional = positional_errors_mean(pos);
  r.animator = animator_metrics_mean(anim);
  if (evaluator) score_retrieval(*evaluator, items, gen_mu, p, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace sinc
