// How the labeler joins its rules and its learned stage (part_classifier.h), private to the text
// layer and the label tool. Per part: where the two agree on involved / not involved, the learned
// probability is the score; where they disagree, the learned stage overrules the rules only when
// its probability is at least that part's margin from 0.5, else the rules' score stands. The
// margins come with the weights (sinc-label --train-classifier picks them across the styles of
// its training sets), so the stage cannot overrule the rules on phrasing it is unsure of.
#pragma once
#include <array>

#include "sinc/parts.h"

namespace sinc {

using PartMargins = std::array<float, kNumParts>;
PartScores join_rules_and_learned(const PartScores& rules, const PartScores& learned, const PartMargins& margins);

// The margins generated with the shipped weights (part_classifier_weights.inc).
const PartMargins& shipped_override_margins();

}  // namespace sinc
