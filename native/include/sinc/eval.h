// Evaluation of a text-to-motion model on fixed test sets (DESIGN §5, the paper's Tables 2-3).
//
// Usage:
//   sinc::Dataset data = sinc::dataset_load(path);
//   sinc::EvalSetParams sp = sinc::eval_set_params_default();
//   std::vector<sinc::EvalItem> items = sinc::eval_set_build(data, sinc::EVAL_SET_PAIRS, sp);
//   sinc::EvalResult r = sinc::evaluate(model, &evaluator, items, sinc::eval_params_default());
//
// Test sets, all drawn from the "test" split only, fixed by the seed:
//   single  (a) every test clip (references longer than max_seconds are centre-cropped);
//   pairs   (b) a clip A whose ground-truth parts use a leg or the global orientation with a
//               clip B that uses only torso/arms, disjoint parts; the reference is their
//               ground-truth composite (compose_motions, TRIM_CENTERED); the text joins A's and
//               B's plain sentences with the template ("A and B at the same time" by default);
//   unseen  (c) the same for content pairs of an exclusion list (the sinc-train
//               --exclude-pairs file: combinations the model never saw as synthetic pairs).
// A drawn set of N items is the first N of any larger draw with the same seed (--limit is a
// prefix), so limited runs compare like with like.
//
// The evaluator (DESIGN §5) is a model trained on real single actions only; its motion encoder's
// mean gives the TEMOS score, its text and motion encoders the retrieval ranks. Without one
// (evaluator == nullptr) those two are not computed; the positional and animator metrics are.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/metrics.h"
#include "sinc/model.h"
#include "sinc/parts.h"
#include "sinc/text.h"

namespace sinc {

enum EvalSet { EVAL_SET_SINGLE = 0, EVAL_SET_PAIRS = 1, EVAL_SET_UNSEEN = 2 };
EvalSet eval_set_from_name(const std::string& name);  // "single" | "pairs" | "unseen"
const char* eval_set_name(EvalSet set);

// Pairs of content labels. File format (shared with sinc-train --exclude-pairs): one pair per
// line, the two labels separated by spaces, tabs or a comma; '#' starts a comment; blank lines
// are skipped. Errors name the file and line.
using ContentPairs = std::vector<std::pair<std::string, std::string>>;
ContentPairs content_pairs_parse(const std::string& text, const std::string& where);
ContentPairs content_pairs_read(const std::string& path);

struct EvalSetParams {
  uint64_t seed = 0;                 // which clips and pairs are drawn, in which order
  int limit = 0;                     // > 0: at most this many items (a prefix of the full draw)
  int pair_count = 200;              // size of set (b)
  int unseen_count = 100;            // size of set (c), spread evenly over the listed pairs
  TextTemplate text_template = TEXT_AT_THE_SAME_TIME;  // reference code's evaluation template
  double min_seconds = 1.0;          // references shorter than this are skipped
  double max_seconds = 10.0;         // longer references are centre-cropped to this
  ContentPairs unseen_pairs;         // set (c); required for it
};
EvalSetParams eval_set_params_default();

struct EvalItem {
  std::string id;                    // clip id, or "idA + idB"
  std::string content;               // "walk" or "walk + wave-right-hand"
  std::vector<std::string> actions;  // action sentences, one per clip
  std::string text;                  // the model's input: actions joined with the template
  Motion reference;                  // ground truth (a composite for pairs), dataset fps
  Motion first_action;               // pairs: clip A alone on the reference's frames (a motion
                                     // that ignores B's action; baseline); single: empty
  std::vector<int> second_action_joints;  // pairs: the body joints of B's ground-truth parts
                                          // (scored as ape_part / ave_part); single: empty
  Motion second_action;              // pairs: clip B alone on the reference's frames; single: empty
  PartSet first_action_parts, second_action_parts;  // pairs: A's and B's ground-truth parts
};
// Throws sinc::Error when the split has nothing usable (or, for (c), no listed pair can be
// built; the message lists the pairs and why).
std::vector<EvalItem> eval_set_build(const Dataset& data, EvalSet set, const EvalSetParams& p);

struct EvalParams {
  GenerateMethod method = GENERATE_SINC;  // sinc: item.text; compose: the actions generated alone
                                          // and composited by the labeler's parts; single:
                                          // actions joined with "while" (model.h)
  bool sample = false;               // false: z = the text mean (deterministic); true: seeded draw
  uint64_t seed = 0;                 // sampling seed of item i is seed + i; retrieval negatives
  int retrieval_candidates = 32;     // 1 positive + 31 negatives (paper, after Guo et al.)
  // Negatives are texts of OTHER content (a paraphrase or another style of the same action is
  // no negative), drawn with the seed from the items' texts plus this extra pool of
  // (text, content), e.g. set (b)'s texts for set (c), which alone has only a few contents.
  std::vector<std::pair<std::string, std::string>> negative_pool;
  bool keep_motions = false;         // keep the generated motions in the result (for strips)
};
EvalParams eval_params_default();

struct EvalItemResult {
  std::string id, content, text;
  int frames = 0;                    // generated = reference length (model fps)
  PositionalErrors positional;
  double temos_score = 0;
  int retrieval_rank = 0;            // 1 = the positive text ranked first
  AnimatorMetrics animator;          // of the generated motion
  // Pairs with an evaluator: each action judged on its own parts against its own real clip
  // (part_scores below); 0 otherwise.
  double part_score_first = 0, part_score_second = 0;
};

struct EvalResult {
  std::string set_name;              // filled by the caller (the items do not know their set)
  std::string method;                // "sinc" | "compose" | "single"
  int items = 0;
  PositionalErrors positional;       // set mean (TEMOS weighting)
  bool evaluator_scored = false;     // temos_score and retrieval hold values (an evaluator was given)
  double temos_score = 0;            // mean over items
  // Pairs (b, c) with an evaluator, a composition test that does not score against a composite:
  // A's real clip with A's parts taken from the generated motion, its TEMOS score against A's
  // real clip (part_score_first), and the same for B (part_score_second). "Does the motion do
  // A's legs like A and B's arm like B", whatever the other parts do. Means over items.
  bool part_scored = false;
  double part_score_first = 0, part_score_second = 0;
  RetrievalScores retrieval;
  AnimatorMetrics animator;          // generated motions
  double seconds = 0;                // wall time
  std::vector<EvalItemResult> per_item;
  std::vector<Motion> motions;       // generated, when keep_motions
};

// Generates every item at its reference length, then scores it. progress(done, total) is
// called after each item (optional). Throws sinc::Error on an empty item list.
EvalResult evaluate(const Model& model, const Model* evaluator, const std::vector<EvalItem>& items,
                    const EvalParams& p, const std::function<void(int, int)>& progress = {});

// Scores one motion per item (any fps; generated, or a baseline such as the references
// themselves) with everything evaluate() reports; `method` names the motions' source.
EvalResult evaluate_motions(const Model* evaluator, const std::vector<EvalItem>& items,
                            const std::vector<Motion>& motions, const EvalParams& p, const std::string& method);

// Animator metrics of the references themselves (the "real motion" row).
AnimatorMetrics evaluate_reference_animator(const std::vector<EvalItem>& items);

}  // namespace sinc
