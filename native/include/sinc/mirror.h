// Left-right mirrored training clips: every clip done with the other side of the body.
//
// HDM05 gives 8-16 train clips of a kick, a throw or a reach from a few actors, and the
// autoencoder keeps their signature on 15/16 train kicks but 6/11 test kicks (other actors):
// a mirrored copy of each clip (a left kick becomes a right kick, "left" becomes "right" in its
// sentences) doubles the shapes it sees, as HumanML3D's mirrored half does.
//
// The mirror reflects the world's X (SMPL's left-right axis at rest) and the body's sagittal
// plane: each joint's rotation R becomes M R M (M = diag(-1, 1, 1)), i.e. axis-angle
// (x, y, z) -> (x, -y, -z), left and right joints swap, and the root translation's X flips.
#pragma once
#include <string>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/motion.h"
#include "sinc/parts.h"

namespace sinc {

// The motion done with the other side (22 or 24 joints: the hands swap too). Mirroring twice
// gives the motion back.
Motion mirrored(const Motion& m);

// The sentence with "left" and "right" swapped as whole words ("Left" -> "Right", "leftwards"
// -> "rightwards"); other words are kept as they are.
std::string mirrored_text(const std::string& text);

// The content label of the mirrored action: "wave-left-hand" -> "wave-right-hand",
// "jogLeftCircle4StepsRstart" -> "jogRightCircle4StepsLstart", HDM05's side letters
// ("kickLFront1Reps" -> "kickRFront1Reps", "grabHighR" -> "grabHighL"); a label with no side
// is its own mirror. Keeps the held-out content pairs (--exclude-pairs) held out.
std::string mirrored_content(const std::string& content);

// Left and right arm, left and right leg swapped.
PartSet mirrored_parts(PartSet parts);

// One mirrored copy of each clip: id + "#mirror", mirrored motion, texts, content and parts;
// dataset, source, split and style kept.
std::vector<Clip> mirrored_clips(const std::vector<const Clip*>& clips);

}  // namespace sinc
