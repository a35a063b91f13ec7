// Builds the training dataset from the unpacked archives of ../shared/data.
//
// Usage:
//   DatasetBuildParams p = dataset_build_default_params();
//   p.cache_dir = "/path/to/data-cache";   // holds bandai-namco-1/, bandai-namco-2/, hdm05-subset/, cmu-subset/, cmu-extra/, reactidle/
//   DatasetSummary summary;
//   Dataset d = build_dataset(p, &summary);
//   dataset_save(d, "dataset-20fps.bin");
//   std::string table = format_summary(summary);
//
// Every take is loaded and retargeted to SMPL-22 at p.fps, cut into clips of at most
// p.max_seconds (consecutive chunks "<id>#<k>" of one take share its split), labelled
// (dataset_labels.h) and assigned a split: fixed seed, by take, stratified by
// (dataset, content), ~80/10/10. HDM05's own test folder (actors mm, tr) stays test.
// Files that fail to load are skipped with a logged warning and counted in the summary.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/dataset_labels.h"

namespace sinc {

// One take found in the archive tree, before loading.
struct TakeRef {
  std::string dataset;        // "bandai1", "bandai2", "hdm05", "cmu"
  std::string id;             // "bandai2/dataset-2_walk_active_001"
  std::string path;           // motion file (.bvh or .amc)
  std::string skeleton_path;  // .asf for HDM05, else ""
  std::string source;         // path relative to the dataset's cache folder
  std::string forced_split;   // "" or "test" (HDM05 test folder)
  ActionLabels labels;        // content, style, sentences, parts (dataset_labels.h)
};

// Loads a take as an SMPL motion at `fps` (the default uses the BVH/ASF-AMC retargeting
// loaders; tests inject synthetic motions).
using TakeLoader = std::function<Motion(const TakeRef& take, double fps)>;

struct DatasetBuildParams {
  std::string cache_dir;                 // folder with the unpacked archives (required)
  // The repertoire check (dataset_action_phrases) follows this set.
  std::vector<std::string> datasets = {"bandai1", "bandai2", "hdm05", "cmu", "cmuextra", "reactidle", "deepmimic", "quaternius"};
  double fps = 20.0;                     // model frame rate
  double min_seconds = 0.5;              // shorter takes are dropped (the reference's 15 frames at 30 fps;
                                         // 1 s would drop most one-repetition HDM05 hops and arm circles)
  double max_seconds = 10.0;             // longer takes are cut into consecutive chunks
  double train_fraction = 0.8;           // per (dataset, content) group, by take
  double val_fraction = 0.1;             // the rest is test
  uint64_t seed = 2023;                  // split shuffle
  int threads = 2;                       // loader threads (parsing dominates the build)
  int limit_per_dataset = 0;             // > 0: only the first N takes of each dataset (quick builds)
  TakeLoader loader;                     // empty: the real loaders
  // Called after each take, from whichever thread finished it (serialised); return false to cancel.
  std::function<bool(int done, int total)> progress;
};
DatasetBuildParams dataset_build_default_params();

struct DatasetGroupStats {
  int takes = 0;
  int clips = 0;
  double seconds = 0.0;
};

struct DatasetSummary {
  double fps = 0.0;
  std::map<std::string, DatasetGroupStats> per_dataset;               // "bandai2"
  std::map<std::string, DatasetGroupStats> per_dataset_split;         // "bandai2/train"
  std::map<std::string, DatasetGroupStats> per_split;                 // "train"
  std::map<std::string, DatasetGroupStats> per_label;                 // "bandai2/wave-right-hand"
  DatasetGroupStats total;
  int skipped_files = 0;
  std::vector<std::string> skipped;      // "path: reason"
  int dropped_short = 0;                 // takes or tails shorter than min_seconds
  double build_seconds = 0.0;
};

// Finds and labels the takes of the selected datasets under cache_dir (sorted, deterministic).
// Takes whose labels cannot be read are left out and reported in `skipped` ("path: reason").
// Throws sinc::Error when a selected dataset's folder is missing or unknown.
std::vector<TakeRef> find_takes(const DatasetBuildParams& params, std::vector<std::string>* skipped = nullptr);
// The archive (file stem in ../shared/data) and cache folder name of a dataset:
// "bandai1" -> "bandai-namco-1", "hdm05" -> "hdm05-subset", "cmu" -> "cmu-subset".
std::string dataset_archive_name(const std::string& dataset);
Dataset build_dataset(const DatasetBuildParams& params, DatasetSummary* summary = nullptr);
// Split assignment alone (exposed for tests): take index -> "train"/"val"/"test".
std::vector<std::string> assign_splits(const std::vector<std::string>& group_of_take,
                                       const std::vector<std::string>& forced_split, double train_fraction,
                                       double val_fraction, uint64_t seed);
// Counts of an existing dataset (per dataset, split, label).
DatasetSummary summarize_dataset(const Dataset& d);
// Plain-text tables of a summary (what `sinc-data` prints).
std::string format_summary(const DatasetSummary& s, bool per_label = true);

}  // namespace sinc
