// Spatial composition of two motions by body parts (DESIGN §2, the reference algorithm).
#pragma once
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "sinc/motion.h"
#include "sinc/parts.h"

namespace sinc {

enum TrimMode { TRIM_FROM_START = 0, TRIM_CENTERED = 1 };

struct ComposeResult {
  Motion motion;                 // canonicalised composite
  std::vector<int> joint_source; // per body joint: 0 = from A (base), 1 = from B (overlay) after ordering
  bool swapped = false;          // true when A and B were swapped so the overlay has fewer parts
  PartSet base_parts, overlay_parts;
};

// Composes A and B (both resampled to A's fps first if needed).
ComposeResult compose_motions(const Motion& a, PartSet parts_a, const Motion& b, PartSet parts_b,
                              TrimMode trim = TRIM_FROM_START);
// `base` with the joints of `parts` taken from `donor` (with PART_GLOBAL also the root's
// rotation and path), both canonicalised, the donor resampled to the base's fps, on their common
// frames: one action's parts judged inside its own real clip (eval's part scores).
Motion with_parts_of(const Motion& base, const Motion& donor, PartSet parts);
// Training-data compatibility: disjoint, non-empty part sets.
bool parts_compatible(PartSet a, PartSet b);

// Synthetic-pair sampler for training: a partner j != i drawn uniformly among the clips whose
// parts are compatible with parts[i] and that `exclude(i, j)` (optional; e.g. same content
// label) does not rule out. Returns -1 when there is none. Deterministic for a given rng state.
int sample_compatible_partner(const std::vector<PartSet>& parts, int i, std::mt19937_64& rng,
                              const std::function<bool(int, int)>& exclude = nullptr);

}  // namespace sinc
