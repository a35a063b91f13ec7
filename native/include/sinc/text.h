// Text for several simultaneous actions (DESIGN §3): the five templates and the gerund step.
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace sinc {

enum TextTemplate {
  TEXT_WHILE = 0,          // "A while B-ing"
  TEXT_SIMULTANEOUSLY = 1, // "simultaneously A and B"
  TEXT_COMMA = 2,          // "A, B"
  TEXT_AT_THE_SAME_TIME = 3, // "A and B at the same time"  (evaluation default, as the reference code)
  TEXT_DURING = 4,         // "A during B-ing"
};
constexpr int kNumTextTemplates = 5;

// "wave with the right hand" -> "waving with the right hand" (first verb to -ing, proper spelling).
std::string gerund_phrase(const std::string& phrase);
std::string gerund(const std::string& verb);
// Clause as used inside a template: trimmed, no final full stop, first letter lower-case, and a
// leading subject dropped with the verb back in its base form ("A person walks." -> "walk").
std::string imperative_phrase(const std::string& phrase);
// Joins actions with one template (in the given order).
std::string join_actions(const std::vector<std::string>& actions, TextTemplate tmpl);
// Training augmentation: shuffles the order and draws a template uniformly.
std::string join_actions_random(std::vector<std::string> actions, std::mt19937_64& rng);

}  // namespace sinc
