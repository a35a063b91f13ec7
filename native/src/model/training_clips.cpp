// Which clips a training sees, and how often (training_data.h); shared by the VAE and prior trainings.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sinc/error.h"
#include "sinc/locomotion_augment.h"
#include "sinc/log.h"
#include "sinc/mirror.h"
#include "training_data.h"

namespace sinc {
namespace detail {

std::vector<const Clip*> with_locomotion_augmentations(std::vector<const Clip*> clips, bool augment,
                                                        double loop_seconds, bool straight_jogs, uint64_t seed,
                                                        std::vector<Clip>& storage) {
  storage = augment ? locomotion_augmentations(clips, seed) : std::vector<Clip>{};
  std::vector<Clip> jogs = straight_jogs ? straightened_jogs(clips) : std::vector<Clip>{};
  if (loop_seconds > 0) {
    std::vector<const Clip*> loopable = clips;  // the straightened jogs are looped too
    for (const Clip& j : jogs) loopable.push_back(&j);
    std::vector<Clip> looped = looped_gaits(loopable, loop_seconds);
    log_message(SINC_LOG_INFO, "training clips: " + std::to_string(looped.size()) + " short runs and walks looped to " +
                                   std::to_string(loop_seconds) + " s");
    for (Clip& l : looped) storage.push_back(std::move(l));
  }
  for (Clip& j : jogs) storage.push_back(std::move(j));
  for (const Clip& c : storage) clips.push_back(&c);
  return clips;
}

std::vector<const Clip*> with_mirrored(std::vector<const Clip*> clips, bool mirror, std::vector<Clip>& storage) {
  storage = mirror ? mirrored_clips(clips) : std::vector<Clip>{};
  if (mirror) log_message(SINC_LOG_INFO, "training clips: + " + std::to_string(storage.size()) + " mirrored");
  for (const Clip& c : storage) clips.push_back(&c);
  return clips;
}

std::vector<std::pair<std::string, std::string>> with_mirrored_pairs(std::vector<std::pair<std::string, std::string>> pairs,
                                                                     bool mirror) {
  if (!mirror) return pairs;
  const size_t n = pairs.size();
  for (size_t i = 0; i < n; ++i) {
    std::pair<std::string, std::string> m{mirrored_content(pairs[i].first), mirrored_content(pairs[i].second)};
    if (std::find(pairs.begin(), pairs.end(), m) == pairs.end()) pairs.push_back(std::move(m));
  }
  return pairs;
}

std::vector<std::string> with_mirrored_focus(std::vector<std::string> focus, bool mirror) {
  if (!mirror) return focus;
  auto label_of = [](const std::string& entry) { return entry.substr(0, entry.rfind(':')); };
  const size_t n = focus.size();
  for (size_t i = 0; i < n; ++i) {
    const std::string label = label_of(focus[i]), other = mirrored_content(label);
    const bool listed = std::any_of(focus.begin(), focus.end(), [&](const std::string& e) { return label_of(e) == other; });
    if (other != label && !listed) focus.push_back(other + focus[i].substr(label.size()));
  }
  return focus;
}

namespace {
// "LABEL" -> (LABEL, fallback); "LABEL:N" -> (LABEL, N), split at the last colon, N read whole
// (an integer when `integer`) and inside `valid`; anything else an Error naming the entry.
template <class Valid>
std::pair<std::string, double> label_and_number(const std::string& entry, double fallback, bool integer, Valid valid,
                                                const std::string& what, const std::string& expected) {
  const size_t colon = entry.rfind(':');
  if (colon == std::string::npos) return {entry, fallback};
  const std::string value = entry.substr(colon + 1);
  char* end = nullptr;
  const double n = integer ? static_cast<double>(std::strtol(value.c_str(), &end, 10)) : std::strtod(value.c_str(), &end);
  check(colon > 0 && !value.empty() && *end == '\0' && valid(n), what + " entry '" + entry + "': expected " + expected);
  return {entry.substr(0, colon), n};
}
}  // namespace

double time_warp_reach(const std::vector<std::string>& contents, const std::string& content, double reach) {
  if (contents.empty()) return reach;
  double found = 1.0;
  for (const std::string& entry : contents) {  // every entry is checked, not just the one that matches
    const auto [label, r] = label_and_number(
        entry, reach, false, [](double v) { return v > 1.0 && v <= 3.0; }, "time-warp",
        "CONTENT or CONTENT:R with R a number in (1, 3]");
    if (found == 1.0 && label == content) found = r;
  }
  return found;
}

namespace {

// (content, times per epoch) of each focus entry: "content" -> repeat, "content:K" -> K.
std::vector<std::pair<std::string, int>> parse_focus(const std::vector<std::string>& focus, int repeat) {
  std::vector<std::pair<std::string, int>> out;
  for (const std::string& entry : focus) {
    const auto [label, k] = label_and_number(
        entry, repeat, true, [](double v) { return v >= 1 && v <= 100; }, "focus",
        "CONTENT or CONTENT:K with K an integer in [1, 100]");
    out.emplace_back(label, static_cast<int>(k));
  }
  return out;
}

}  // namespace

std::vector<int> focus_epoch_order(const std::vector<const Clip*>& clips, const std::vector<std::string>& focus,
                                   int repeat, int content_floor) {
  check(repeat >= 1 && repeat <= 100, "focus_repeat must be in [1, 100], got " + std::to_string(repeat));
  check(content_floor >= 0 && content_floor <= 100000,
        "content_floor must be in [0, 100000], got " + std::to_string(content_floor));
  const auto times = parse_focus(focus, repeat);
  std::vector<int> repeats(clips.size(), 1);
  std::map<std::string, std::pair<int, int>> per_content;  // content -> (clips, appearances)
  for (size_t i = 0; i < clips.size(); ++i) {
    for (const auto& [content, n] : times)
      if (content == clips[i]->content) {
        repeats[i] = n;
        break;
      }
    auto& [count, seen] = per_content[clips[i]->content];
    ++count;
    seen += repeats[i];
  }
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto& [count, seen] = per_content[clips[i]->content];
    if (seen >= content_floor) continue;
    const int raised = std::min(100, (content_floor + count - 1) / count);
    repeats[i] = std::max(repeats[i], raised);
  }
  std::vector<int> order;
  for (size_t i = 0; i < clips.size(); ++i)
    for (int k = repeats[i]; k > 0; --k) order.push_back(static_cast<int>(i));
  return order;
}

}  // namespace detail
}  // namespace sinc
