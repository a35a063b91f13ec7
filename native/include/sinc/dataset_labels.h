// Raw dataset labels -> natural sentences and ground-truth body parts (our own tables).
//
// Each dataset speaks its own label language:
//   Bandai-Namco: content ("wave-right-hand") + style ("exhausted") per take;
//   HDM05:        class in the file name ("HDM_bd_kickLFront1Reps_003_120.amc");
//   CMU:          a free-form take description ("playground - climb, sit") and, for a few
//                 takes, KIT-ML sentences.
// The sentences are several phrasings of the same action (texts[0] is the canonical one,
// with the style when there is one; texts[1] the canonical one without it). The part sets
// are what the action needs, in the SINC sense (parts a composition must take from this
// motion); they are the ground truth the labeler is evaluated against.
#pragma once
#include <string>
#include <vector>

#include "sinc/parts.h"

namespace sinc {

struct ActionLabels {
  std::string content;             // normalised raw label, e.g. "wave-right-hand", "squat1Reps", "walk"
  std::string style;               // raw style label or ""
  std::vector<std::string> texts;  // >= 1 sentences
  PartSet parts;                   // ground-truth body parts
};

// --- Bandai-Namco (sets 1 and 2) ---
// Label files list "dataset-2_walk"; the prefix is dropped ("walk").
std::string bandai_strip_prefix(const std::string& label);
// Throws sinc::Error naming the label when it is not in our table.
ActionLabels bandai_labels(const std::string& content, const std::string& style);
// Every content / style label our tables know (for tests and docs).
std::vector<std::string> bandai_known_contents();
std::vector<std::string> bandai_known_styles();

// --- HDM05 ---
// "HDM_bd_kickLFront1Reps_003_120.amc" -> "kickLFront1Reps"; throws when the name does not
// follow HDM_<actor>_<class>_<number>_<fps>.amc.
std::string hdm05_class_from_filename(const std::string& filename);
// "HDM_bd_kickLFront1Reps_003_120.amc" -> "bd".
std::string hdm05_actor_from_filename(const std::string& filename);
ActionLabels hdm05_labels(const std::string& hdm05_class);
std::vector<std::string> hdm05_known_classes();

// --- CMU ---
// description: the cmu-index.csv text; kit_sentences: KIT-ML sentences of the take (may be
// empty). The content label is the first keyword found ("walk", "run", "dance", ...), the
// parts the union over every keyword found; unknown descriptions get content "other" and
// every part (nothing can be composed with them, which is the safe choice).
ActionLabels cmu_labels(const std::string& description, const std::vector<std::string>& kit_sentences);

// --- CMU extra (Semi-Motion-Style-Transfer content clips): the file stem is the label ---
// "jumping-jack" -> content "jumping-jack"; throws naming the stem when our table lacks it.
ActionLabels cmu_extra_labels(const std::string& stem);
std::vector<std::string> cmu_extra_known_stems();

// Every sentence the label tables give any clip (all datasets' contents, styles as adverbs) and
// the CMU subset's contents: the actions the data shows, for sinc::Repertoire.
std::vector<std::string> dataset_action_phrases();

// --- DeepMimic: humanoid3d_<stem>.txt, the stem names the action ("spinkick") ---
ActionLabels deepmimic_labels(const std::string& stem);
std::vector<std::string> deepmimic_known_stems();

// --- Quaternius Universal Animation Library (glTF): one clip per animation name ---
// Throws for names our table lacks; `quaternius_included` is false for the T-pose and for
// locomotion loops played in place (a walk that does not travel would teach the model to glide).
ActionLabels quaternius_labels(const std::string& animation);
bool quaternius_included(const std::string& animation);

// --- ReActIdle: every take is a person standing idle ("acted" or "genuine" is the style) ---
ActionLabels reactidle_labels(const std::string& style);

}  // namespace sinc
