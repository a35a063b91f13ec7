// The compact training dataset written by `sinc data build` and read by training/evaluation.
#pragma once
#include <string>
#include <vector>

#include "sinc/motion.h"
#include "sinc/parts.h"

namespace sinc {

struct Clip {
  std::string id;            // unique, e.g. "bandai2/dataset-2_walk_active_001"
  std::string dataset;       // "bandai1", "bandai2", "hdm05", "cmu"
  std::string source;        // path of the source file relative to the archive root
  std::string split;         // "train", "val" or "test"
  std::string content;       // raw content/class label, e.g. "wave-right-hand"
  std::string style;         // raw style label or ""
  std::vector<std::string> texts;  // natural sentences (several phrasings), >= 1
  PartSet parts;             // ground-truth body parts (our table per content label)
  Motion motion;             // SMPL-22 at the dataset fps
};

struct Dataset {
  double fps = 20.0;
  std::vector<Clip> clips;
  std::vector<const Clip*> split(const std::string& name) const;
};

// Binary file, versioned ("SINCDATA" magic); throws sinc::Error on a corrupt/truncated file.
void dataset_save(const Dataset& d, const std::string& path);
Dataset dataset_load(const std::string& path);

}  // namespace sinc
