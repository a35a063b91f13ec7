// Training samples: real clips, random crops, on-the-fly synthetic pairs (DESIGN §2 training
// mix) and their texts (DESIGN §3 templates). Everything drawn from a caller's RNG, so a fixed
// seed gives the same samples.
#pragma once
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "model_impl.h"
#include "sinc/labeler.h"

namespace sinc {
namespace detail {

struct SampleSettings {
  double fps = 20.0;
  int min_crop_frames = 20, max_crop_frames = 120;
  double p_synthetic = 0.5;
  bool random_compose = false;
  bool crop_from_start = false;  // crops begin at the clip's first frame (see TrainParams)
  RootVelocityFrame root_velocity = RootVelocityFrame::World;  // the model's feature frame
  std::vector<std::pair<std::string, std::string>> exclude_pairs;  // content labels, unordered
  double time_warp = 1.0;                       // TrainParams::time_warp (1 = off)
  std::vector<std::string> time_warp_contents;  // empty: every clip; "content:R" its own reach R
  double amplitude = 1.0;                       // TrainParams::amplitude (1 = off)
  std::vector<std::string> amplitude_contents;  // empty: every clip
  double delay_start_seconds = 0.0;             // TrainParams::delay_start_seconds (0 = off)
  std::vector<std::string> delay_start_contents;  // empty: every clip
  double hold_end_seconds = 0.0;                // TrainParams::hold_end_seconds (0 = off)
  std::vector<std::string> hold_end_contents;   // empty: every clip
};

class SampleMaker {
 public:
  // clips: the split to draw from (motions resampled to settings.fps here). labeler gives the
  // parts used for pairing (never the ground-truth Clip::parts).
  SampleMaker(const std::vector<const Clip*>& clips, const SampleSettings& settings, const Labeler& labeler);
  int size() const { return static_cast<int>(motions_.size()); }
  // Real clip `index`, with probability p paired with a compatible partner. Features are
  // normalised with `norm` when it is valid. crop_frames > 0: crops are that long (clips
  // shorter stay whole), so a batch sharing one length needs no padding; 0: random length.
  Sample make(int index, std::mt19937_64& rng, const Normalizer& norm, int crop_frames = 0) const;
  // A batch's shared crop length, uniform in [min_crop_frames, max_crop_frames].
  int draw_crop_frames(std::mt19937_64& rng) const;
  const std::vector<PartSet>& parts() const { return parts_; }
  int clips_with_partners() const;

 private:
  Motion random_crop(int index, std::mt19937_64& rng, int crop_frames) const;
  Motion random_speed(int index, std::mt19937_64& rng) const;
  Motion random_amplitude(const Motion& m, std::mt19937_64& rng) const;
  std::vector<const Clip*> clips_;
  std::vector<Motion> motions_;                 // at settings.fps
  std::vector<PartSet> parts_;                  // labeler parts of texts[0]
  std::vector<std::vector<int>> partners_;      // compatible, not excluded
  std::vector<double> warp_;                    // each clip's time-warp reach (1: not warped)
  std::vector<char> amplified_;                 // clips whose views are amplitude-scaled
  std::vector<char> delayed_;                   // clips whose views may start late
  std::vector<char> held_;                      // clips whose views may hold their last pose
  SampleSettings settings_;
};

// The clips a training draws from: `clips`, plus (augment) the walks backwards / in a circle
// made from its walks, plus (loop_seconds > 0) its short runs and walks extended to loop_seconds by their
// own gait cycle, plus (straight_jogs) its circling jogs straightened (and looped too), owned
// by `storage` (which must outlive the result).
std::vector<const Clip*> with_locomotion_augmentations(std::vector<const Clip*> clips, bool augment,
                                                        double loop_seconds, bool straight_jogs, uint64_t seed,
                                                        std::vector<Clip>& storage);
// `clips` plus (mirror) a left-right mirrored copy of each (sinc/mirror.h), owned by `storage`.
std::vector<const Clip*> with_mirrored(std::vector<const Clip*> clips, bool mirror, std::vector<Clip>& storage);
// The held-out content pairs plus (mirror) each pair's mirror ("kickLFront1Reps" with
// "raise-up-right-hand" also holds out "kickRFront1Reps" with "raise-up-left-hand"): a mirrored
// copy of a held-out combination is that combination done with the other side.
std::vector<std::pair<std::string, std::string>> with_mirrored_pairs(std::vector<std::pair<std::string, std::string>> pairs,
                                                                     bool mirror);
// The --focus entries plus (mirror) each sided content's mirror at the same count
// ("kickLFront1Reps:100" adds "kickRFront1Reps:100" unless it has its own entry), so mirrored
// clips are oversampled as their originals are.
std::vector<std::string> with_mirrored_focus(std::vector<std::string> focus, bool mirror);

// Copies the delayed start and the held end of a TrainParams or PriorParams into `settings`, each
// list with its sided contents' mirrors (as the focus), for both trainers alike.
template <class Params>
void set_pose_holds(SampleSettings& settings, const Params& p) {
  settings.delay_start_seconds = p.delay_start_seconds;
  settings.delay_start_contents = with_mirrored_focus(p.delay_start_contents, p.mirror);
  settings.hold_end_seconds = p.hold_end_seconds;
  settings.hold_end_contents = with_mirrored_focus(p.hold_end_contents, p.mirror);
}

// The time-warp reach of a clip of `content`: 1 (none) unless `contents` is empty or lists it,
// then the entry's own R for "content:R" (1 < R <= 3) and `reach` for a bare "content". A
// malformed entry throws SincError naming it.
double time_warp_reach(const std::vector<std::string>& contents, const std::string& content, double reach);

// One epoch's clip indices: a clip whose content is in `focus` appears `repeat` times, or K
// times for an entry written "content:K" (1 <= K <= 100); every other clip once. Then every
// content seen fewer than `content_floor` times is raised to it: each of its n clips appears
// ceil(floor / n) times (at most 100), so rare actions get a share of the batches without the
// common ones losing theirs. A malformed entry throws SincError naming it.
std::vector<int> focus_epoch_order(const std::vector<const Clip*>& clips, const std::vector<std::string>& focus,
                                   int repeat, int content_floor = 0);

}  // namespace detail
}  // namespace sinc
