// Archive tree -> labelled, split, fixed-fps clips (see dataset_builder.h).
#include "sinc/dataset_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "sinc/error.h"
#include "sinc/io_gltf.h"
#include "sinc/load.h"
#include "sinc/log.h"

namespace fs = std::filesystem;

namespace sinc {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check(in.good(), "cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::stringstream ss(read_text(path));
  std::string line;
  while (std::getline(ss, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::vector<fs::path> sorted_files(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> sorted_dirs(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The folder holding cfg/content_label.txt (the archive nests it one or two levels down).
fs::path find_bandai_root(const fs::path& dir) {
  if (fs::exists(dir / "cfg" / "content_label.txt")) return dir;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() == "content_label.txt" && e.path().parent_path().filename() == "cfg")
      return e.path().parent_path().parent_path();
  throw Error("Bandai-Namco: no cfg/content_label.txt under '" + dir.string() + "'");
}

nlohmann::ordered_json json_parse_file(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception& e) {
    throw Error(path + ": not valid JSON (" + e.what() + ")");
  }
}

int json_index(const nlohmann::ordered_json& v, const char* key, const std::string& path, size_t count) {
  check(v.is_object() && v.contains(key) && v[key].is_number(), path + ": field '" + key + "' missing or not a number");
  const double x = v[key].get<double>();
  check(x >= 0 && x < static_cast<double>(count) && x == std::floor(x),
        path + ": field '" + key + "' = " + std::to_string(x) + " is not a label index (0.." +
            std::to_string(count - 1) + ")");
  return static_cast<int>(x);
}

void find_bandai(const std::string& dataset, const fs::path& dir, std::vector<TakeRef>& out,
                 std::vector<std::string>& skipped) {
  const fs::path root = find_bandai_root(dir);
  const std::vector<std::string> contents = read_lines((root / "cfg" / "content_label.txt").string());
  const std::vector<std::string> styles = read_lines((root / "cfg" / "style_label.txt").string());
  check(!contents.empty() && !styles.empty(), "Bandai-Namco: empty label files in '" + (root / "cfg").string() + "'");
  for (const fs::path& bvh : sorted_files(root / "data", ".bvh")) {
    fs::path json = bvh;
    json.replace_extension(".json");
    try {
      const nlohmann::ordered_json j = json_parse_file(json.string());
      const std::string content = contents[json_index(j, "content", json.string(), contents.size())];
      const std::string style = styles[json_index(j, "style", json.string(), styles.size())];
      TakeRef t;
      t.dataset = dataset;
      t.id = dataset + "/" + bvh.stem().string();
      t.path = bvh.string();
      t.source = fs::relative(bvh, dir).string();
      t.labels = bandai_labels(content, style);
      out.push_back(std::move(t));
    } catch (const Error& e) {
      skipped.push_back(bvh.string() + ": " + e.what());
    }
  }
}

void find_hdm05(const fs::path& dir, std::vector<TakeRef>& out, std::vector<std::string>& skipped) {
  fs::path root = fs::exists(dir / "hdm05") ? dir / "hdm05" : dir;
  check(fs::is_directory(root / "train") || fs::is_directory(root / "test"),
        "HDM05: no train/ or test/ folder under '" + root.string() + "'");
  for (const char* folder : {"train", "test"}) {
    for (const fs::path& class_dir : sorted_dirs(root / folder)) {
      for (const fs::path& amc : sorted_files(class_dir, ".amc")) {
        try {
          const std::string name = amc.filename().string();
          const std::string actor = hdm05_actor_from_filename(name);
          fs::path asf = class_dir / ("HDM_" + actor + ".asf");
          check(fs::exists(asf), amc.string() + ": skeleton '" + asf.filename().string() + "' not found beside it");
          TakeRef t;
          t.dataset = "hdm05";
          t.id = "hdm05/" + amc.stem().string();
          t.path = amc.string();
          t.skeleton_path = asf.string();
          t.source = fs::relative(amc, dir).string();
          t.forced_split = std::string(folder) == "test" ? "test" : "";
          t.labels = hdm05_labels(hdm05_class_from_filename(name));
          out.push_back(std::move(t));
        } catch (const Error& e) {
          skipped.push_back(amc.string() + ": " + e.what());
        }
      }
    }
  }
}

// One CSV line with quoted fields ("a, b" stays one field; "" is a quote).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string take_key(int subject, int trial) { return std::to_string(subject) + "_" + std::to_string(trial); }

void find_cmu(const fs::path& dir, std::vector<TakeRef>& out, std::vector<std::string>& skipped) {
  fs::path root = fs::exists(dir / "cmu") ? dir / "cmu" : dir;
  const fs::path index_path = root / "cmu-index.csv";
  std::map<std::string, std::string> descriptions;
  {
    std::vector<std::string> lines = read_lines(index_path.string());
    for (size_t i = 1; i < lines.size(); ++i) {  // line 0 is the header
      std::vector<std::string> f = csv_fields(lines[i]);
      if (f.size() < 3) continue;
      try {
        descriptions[take_key(std::stoi(f[0]), std::stoi(f[1]))] = f[2];
      } catch (const std::exception&) {
        log_message(SINC_LOG_WARN, index_path.string() + ":" + std::to_string(i + 1) + ": bad subject/trial, line ignored");
      }
    }
  }
  std::map<std::string, std::vector<std::string>> kit;
  const fs::path kit_path = root / "kitml-sentences-cmu-subjects-1-7.json";
  if (fs::exists(kit_path)) {
    const nlohmann::ordered_json j = json_parse_file(kit_path.string());
    check(j.is_object(), kit_path.string() + ": expected an object of takes");
    for (const auto& [id, entry] : j.items()) {
      if (!id.empty() && id[0] == 'M') continue;  // "M..." = mirrored copies
      if (!entry.is_object() || !entry.contains("path") || !entry["path"].is_string() || !entry.contains("annotations") ||
          !entry["annotations"].is_array())
        continue;
      // "CMU/07/07_03_poses" -> 7, 3
      const std::string p = entry["path"].get<std::string>();
      size_t us = p.rfind('_');
      size_t slash = p.rfind('/');
      if (us == std::string::npos || slash == std::string::npos || us < slash) continue;
      std::string take = p.substr(slash + 1, us - slash - 1);  // "07_03"
      size_t mid = take.find('_');
      if (mid == std::string::npos) continue;
      try {
        std::string key = take_key(std::stoi(take.substr(0, mid)), std::stoi(take.substr(mid + 1)));
        for (const auto& a : entry["annotations"])
          if (a.is_object() && a.contains("text") && a["text"].is_string()) kit[key].push_back(a["text"].get<std::string>());
      } catch (const std::exception&) {
        continue;
      }
    }
  }
  for (const fs::path& subject_dir : sorted_dirs(root / "subjects")) {
    for (const fs::path& bvh : sorted_files(subject_dir, ".bvh")) {
      try {
        const std::string stem = bvh.stem().string();  // "007_03"
        size_t us = stem.find('_');
        check(us != std::string::npos, bvh.string() + ": name is not <subject>_<trial>.bvh");
        const std::string key = take_key(std::stoi(stem.substr(0, us)), std::stoi(stem.substr(us + 1)));
        auto d = descriptions.find(key);
        check(d != descriptions.end(), bvh.string() + ": no description in " + index_path.filename().string());
        TakeRef t;
        t.dataset = "cmu";
        t.id = "cmu/" + stem;
        t.path = bvh.string();
        t.source = fs::relative(bvh, dir).string();
        auto k = kit.find(key);
        t.labels = cmu_labels(d->second, k != kit.end() ? k->second : std::vector<std::string>{});
        out.push_back(std::move(t));
      } catch (const std::exception& e) {
        skipped.push_back(bvh.string() + ": " + e.what());
      }
    }
  }
}

// The first folder named `name` at or below dir (archives nest their tree one level down).
fs::path find_folder(const fs::path& dir, const std::string& name, const std::string& dataset) {
  if (dir.filename() == name) return dir;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_directory() && e.path().filename() == name) return e.path();
  throw Error(dataset + ": no '" + name + "' folder under '" + dir.string() + "'");
}

// cmu-extra: m21_data/content/<label>.bvh, the file stem naming the action.
void find_cmu_extra(const fs::path& dir, std::vector<TakeRef>& out, std::vector<std::string>& skipped) {
  const fs::path content = find_folder(dir, "content", "cmu-extra");
  for (const fs::path& bvh : sorted_files(content, ".bvh")) {
    const std::string stem = bvh.stem().string();
    if (stem == "jump") continue;  // the same take as hop.bvh (the archive's README)
    try {
      TakeRef t;
      t.dataset = "cmuextra";
      t.id = "cmuextra/" + stem;
      t.path = bvh.string();
      t.source = fs::relative(bvh, dir).string();
      t.labels = cmu_extra_labels(stem);
      out.push_back(std::move(t));
    } catch (const Error& e) {
      skipped.push_back(bvh.string() + ": " + e.what());
    }
  }
}

// ReActIdle: acted/NNN_acted.bvh and genuine/NNN_genuine.bvh, NNN the performer. Performers
// 000-002 are the sealed test split, both of their takes, so no test idle shows a person seen in
// training; the others split train/val as usual.
void find_reactidle(const fs::path& dir, std::vector<TakeRef>& out) {
  for (const char* kind : {"acted", "genuine"}) {
    const fs::path folder = find_folder(dir, kind, "ReActIdle");
    for (const fs::path& bvh : sorted_files(folder, ".bvh")) {
      TakeRef t;
      t.dataset = "reactidle";
      t.id = "reactidle/" + bvh.stem().string();
      t.path = bvh.string();
      t.source = fs::relative(bvh, dir).string();
      t.labels = reactidle_labels(kind);
      const std::string performer = bvh.stem().string().substr(0, 3);
      if (performer == "000" || performer == "001" || performer == "002") t.forced_split = "test";
      out.push_back(std::move(t));
    }
  }
}

// DeepMimic: data/motions/humanoid3d_<stem>.txt on data/characters/humanoid3d.txt.
void find_deepmimic(const fs::path& dir, std::vector<TakeRef>& out, std::vector<std::string>& skipped) {
  const fs::path motions = find_folder(dir, "motions", "DeepMimic");
  const fs::path character = motions.parent_path() / "characters" / "humanoid3d.txt";
  check(fs::exists(character), "DeepMimic: character file '" + character.string() + "' not found");
  for (const fs::path& txt : sorted_files(motions, ".txt")) {
    const std::string stem = txt.stem().string();
    const std::string prefix = "humanoid3d_";
    if (stem.rfind(prefix, 0) != 0) continue;
    try {
      TakeRef t;
      t.dataset = "deepmimic";
      t.id = "deepmimic/" + stem.substr(prefix.size());
      t.path = txt.string();
      t.skeleton_path = character.string();
      t.source = fs::relative(txt, dir).string();
      t.labels = deepmimic_labels(stem.substr(prefix.size()));
      out.push_back(std::move(t));
    } catch (const Error& e) {
      skipped.push_back(txt.string() + ": " + e.what());
    }
  }
}

// Quaternius: glTF/<file>.gltf, one take per animation our table includes.
void find_quaternius(const fs::path& dir, std::vector<TakeRef>& out, std::vector<std::string>& skipped) {
  const fs::path folder = find_folder(dir, "glTF", "Quaternius");
  for (const fs::path& gltf : sorted_files(folder, ".gltf")) {
    for (const std::string& anim : gltf_animation_names(gltf.string())) {
      try {
        if (!quaternius_included(anim)) {
          (void)quaternius_labels(anim);  // unknown names are reported, not silently dropped
          continue;
        }
        TakeRef t;
        t.dataset = "quaternius";
        t.id = "quaternius/" + anim;
        t.path = gltf.string();
        t.source = fs::relative(gltf, dir).string() + "#" + anim;
        t.labels = quaternius_labels(anim);
        out.push_back(std::move(t));
      } catch (const Error& e) {
        skipped.push_back(gltf.string() + "#" + anim + ": " + e.what());
      }
    }
  }
}

// FNV-1a: a hash that is the same on every platform (std::hash is not).
uint64_t stable_hash(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

Motion load_take_default(const TakeRef& take, double fps) {
  if (take.dataset == "deepmimic") return load_deepmimic_smpl(take.path, take.skeleton_path, fps);
  if (take.dataset == "quaternius") return load_gltf_smpl(take.path, take.id.substr(take.id.find('/') + 1), fps);
  if (take.skeleton_path.empty()) return load_bvh_smpl(take.path, fps);
  // HDM_<actor>_<class>_<n>_<fps>.amc carries its rate in the name.
  double source_fps = 120.0;
  const std::string stem = fs::path(take.path).stem().string();
  const size_t us = stem.rfind('_');
  if (us != std::string::npos) {
    try {
      source_fps = std::stod(stem.substr(us + 1));
    } catch (const std::exception&) {
      source_fps = 120.0;
    }
  }
  return load_amc_smpl(take.skeleton_path, take.path, fps, source_fps);
}

void add(DatasetGroupStats& g, int takes, int clips, double seconds) {
  g.takes += takes;
  g.clips += clips;
  g.seconds += seconds;
}

}  // namespace

std::string dataset_archive_name(const std::string& dataset) {
  if (dataset == "bandai1") return "bandai-namco-1";
  if (dataset == "bandai2") return "bandai-namco-2";
  if (dataset == "hdm05") return "hdm05-subset";
  if (dataset == "cmu") return "cmu-subset";
  if (dataset == "cmuextra") return "cmu-extra";
  if (dataset == "reactidle") return "reactidle";
  if (dataset == "deepmimic") return "deepmimic";
  if (dataset == "quaternius") return "quaternius-ual";
  throw Error("unknown dataset '" + dataset +
              "' (known: bandai1, bandai2, hdm05, cmu, cmuextra, reactidle, deepmimic, quaternius)");
}

DatasetBuildParams dataset_build_default_params() { return DatasetBuildParams(); }

std::vector<TakeRef> find_takes(const DatasetBuildParams& params, std::vector<std::string>* skipped_out) {
  check(!params.cache_dir.empty(), "find_takes: cache_dir is not set");
  std::vector<TakeRef> all;
  std::vector<std::string> skipped;
  for (const std::string& dataset : params.datasets) {
    const fs::path dir = fs::path(params.cache_dir) / dataset_archive_name(dataset);
    check(fs::is_directory(dir), "dataset '" + dataset + "': folder '" + dir.string() +
                                     "' not found (unpack " + dataset_archive_name(dataset) + ".tar.xz there)");
    std::vector<TakeRef> takes;
    if (dataset == "bandai1" || dataset == "bandai2") find_bandai(dataset, dir, takes, skipped);
    else if (dataset == "hdm05") find_hdm05(dir, takes, skipped);
    else if (dataset == "cmuextra") find_cmu_extra(dir, takes, skipped);
    else if (dataset == "reactidle") find_reactidle(dir, takes);
    else if (dataset == "deepmimic") find_deepmimic(dir, takes, skipped);
    else if (dataset == "quaternius") find_quaternius(dir, takes, skipped);
    else find_cmu(dir, takes, skipped);
    if (params.limit_per_dataset > 0 && static_cast<int>(takes.size()) > params.limit_per_dataset) {
      // Evenly spaced takes, so a quick build still sees every content (files sort by content).
      std::vector<TakeRef> picked;
      const size_t n = takes.size(), k = static_cast<size_t>(params.limit_per_dataset);
      for (size_t i = 0; i < k; ++i) picked.push_back(std::move(takes[i * n / k]));
      takes = std::move(picked);
    }
    for (auto& t : takes) all.push_back(std::move(t));
  }
  if (skipped_out) *skipped_out = skipped;
  return all;
}

std::vector<std::string> assign_splits(const std::vector<std::string>& group_of_take,
                                       const std::vector<std::string>& forced_split, double train_fraction,
                                       double val_fraction, uint64_t seed) {
  check(group_of_take.size() == forced_split.size(), "assign_splits: size mismatch");
  check(train_fraction > 0 && val_fraction >= 0 && train_fraction + val_fraction <= 1.0,
        "assign_splits: fractions must satisfy 0 < train, 0 <= val, train + val <= 1");
  std::vector<std::string> split(group_of_take.size());
  std::map<std::string, std::vector<size_t>> free_takes;  // group -> takes not forced
  std::set<std::string> groups_with_forced_test;
  for (size_t i = 0; i < group_of_take.size(); ++i) {
    if (!forced_split[i].empty()) {
      split[i] = forced_split[i];
      if (forced_split[i] == "test") groups_with_forced_test.insert(group_of_take[i]);
    } else {
      free_takes[group_of_take[i]].push_back(i);
    }
  }
  for (auto& kv : free_takes) {
    std::vector<size_t>& takes = kv.second;
    std::mt19937_64 rng(seed ^ stable_hash(kv.first));
    for (size_t i = takes.size(); i > 1; --i) std::swap(takes[i - 1], takes[static_cast<size_t>(rng() % i)]);
    const size_t n = takes.size();
    const bool has_test = groups_with_forced_test.count(kv.first) > 0;
    // With a forced test set the free takes split train/val in the same proportion.
    double val_share = has_test ? val_fraction / (train_fraction + val_fraction) : val_fraction;
    double test_share = has_test ? 0.0 : 1.0 - train_fraction - val_fraction;
    size_t n_val = static_cast<size_t>(std::lround(n * val_share));
    size_t n_test = static_cast<size_t>(std::lround(n * test_share));
    // Small groups still get one evaluation take each, train keeps the majority.
    if (n >= 3 && val_share > 0 && n_val == 0) n_val = 1;
    if (n >= 3 && test_share > 0 && n_test == 0) n_test = 1;
    if (n == 2 && test_share > 0) n_test = 1;
    while (n_val + n_test >= n && n > 0) (n_val > n_test ? n_val : n_test) -= 1;
    for (size_t k = 0; k < n; ++k)
      split[takes[k]] = k < n_test ? "test" : (k < n_test + n_val ? "val" : "train");
  }
  return split;
}

Dataset build_dataset(const DatasetBuildParams& params, DatasetSummary* summary) {
  const auto t0 = std::chrono::steady_clock::now();
  check(params.fps > 0 && params.fps <= 240, "build_dataset: fps must be in (0, 240], got " + std::to_string(params.fps));
  check(params.min_seconds > 0 && params.max_seconds >= 2 * params.min_seconds,
        "build_dataset: need 0 < min_seconds and max_seconds >= 2 * min_seconds");
  std::vector<std::string> skipped;
  std::vector<TakeRef> takes = find_takes(params, &skipped);
  for (const std::string& s : skipped) log_message(SINC_LOG_WARN, "skipped " + s);

  // Load in parallel; results land by take index so the output order never depends on timing.
  const TakeLoader loader = params.loader ? params.loader : TakeLoader(load_take_default);
  std::vector<Motion> motions(takes.size());
  std::vector<std::string> errors(takes.size());
  std::atomic<size_t> next{0};
  std::atomic<bool> cancelled{false};
  std::mutex progress_mutex;
  int done = 0;
  auto worker = [&]() {
    while (!cancelled) {
      size_t i = next++;
      if (i >= takes.size()) break;
      try {
        motions[i] = loader(takes[i], params.fps);
        motions[i].validate(takes[i].path);
      } catch (const std::exception& e) {
        errors[i] = e.what();
        motions[i] = Motion();
      }
      if (params.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!params.progress(++done, static_cast<int>(takes.size()))) cancelled = true;
      }
    }
  };
  const int threads = std::max(1, std::min(params.threads, 64));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  check(!cancelled, "build_dataset: cancelled");

  // Split by take, stratified by (dataset, content); failed takes take no part.
  std::vector<size_t> loaded;
  std::vector<std::string> groups, forced;
  for (size_t i = 0; i < takes.size(); ++i) {
    if (!errors[i].empty()) {
      skipped.push_back(takes[i].path + ": " + errors[i]);
      log_message(SINC_LOG_WARN, "skipped " + takes[i].path + ": " + errors[i]);
      continue;
    }
    loaded.push_back(i);
    groups.push_back(takes[i].dataset + "/" + takes[i].labels.content);
    forced.push_back(takes[i].forced_split);
  }
  std::vector<std::string> splits = assign_splits(groups, forced, params.train_fraction, params.val_fraction, params.seed);

  Dataset d;
  d.fps = params.fps;
  const int min_frames = static_cast<int>(std::ceil(params.min_seconds * params.fps - 1e-9));
  const int max_frames = static_cast<int>(std::floor(params.max_seconds * params.fps + 1e-9));
  int dropped_short = 0;
  for (size_t k = 0; k < loaded.size(); ++k) {
    const TakeRef& take = takes[loaded[k]];
    Motion& m = motions[loaded[k]];
    const int frames = m.frames();
    if (frames < min_frames) {
      ++dropped_short;
      continue;
    }
    // Equal consecutive chunks, each within [min, max] frames (max >= 2 min guarantees it).
    const int chunks = (frames + max_frames - 1) / max_frames;
    for (int c = 0; c < chunks; ++c) {
      const int begin = static_cast<int>(static_cast<long long>(frames) * c / chunks);
      const int end = static_cast<int>(static_cast<long long>(frames) * (c + 1) / chunks);
      Clip clip;
      clip.id = chunks == 1 ? take.id : take.id + "#" + std::to_string(c);
      clip.dataset = take.dataset;
      clip.source = take.source;
      clip.split = splits[k];
      clip.content = take.labels.content;
      clip.style = take.labels.style;
      clip.texts = take.labels.texts;
      clip.parts = take.labels.parts;
      clip.motion = chunks == 1 ? std::move(m) : m.slice(begin, end);
      d.clips.push_back(std::move(clip));
    }
    m = Motion();  // free the take as soon as it is cut
  }

  if (summary) {
    *summary = summarize_dataset(d);
    summary->skipped_files = static_cast<int>(skipped.size());
    summary->skipped = skipped;
    summary->dropped_short = dropped_short;
    summary->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return d;
}

DatasetSummary summarize_dataset(const Dataset& d) {
  DatasetSummary s;
  s.fps = d.fps;
  // A take is the clip id without its "#k" chunk suffix.
  std::set<std::string> seen_takes;
  for (const Clip& c : d.clips) {
    const std::string take = c.id.substr(0, c.id.find('#'));
    const int new_take = seen_takes.insert(take).second ? 1 : 0;
    const double sec = c.motion.seconds();
    add(s.per_dataset[c.dataset], new_take, 1, sec);
    add(s.per_dataset_split[c.dataset + "/" + c.split], new_take, 1, sec);
    add(s.per_split[c.split], new_take, 1, sec);
    add(s.per_label[c.dataset + "/" + c.content], new_take, 1, sec);
    add(s.total, new_take, 1, sec);
  }
  return s;
}

std::string format_summary(const DatasetSummary& s, bool per_label) {
  std::ostringstream o;
  auto row = [&o](const std::string& name, const DatasetGroupStats& g) {
    o << "  " << std::left << std::setw(44) << name << std::right << std::setw(7) << g.takes << std::setw(8) << g.clips
      << std::setw(10) << std::fixed << std::setprecision(3) << g.seconds / 3600.0 << std::setw(10) << std::setprecision(1)
      << g.seconds / 60.0 << "\n";
  };
  auto header = [&o](const std::string& title) {
    o << title << "\n  " << std::left << std::setw(44) << "" << std::right << std::setw(7) << "takes" << std::setw(8)
      << "clips" << std::setw(10) << "hours" << std::setw(10) << "minutes" << "\n";
  };
  o << "dataset at " << s.fps << " fps\n";
  header("per dataset");
  for (const auto& kv : s.per_dataset) row(kv.first, kv.second);
  row("total", s.total);
  header("per split");
  for (const auto& kv : s.per_split) row(kv.first, kv.second);
  header("per dataset and split");
  for (const auto& kv : s.per_dataset_split) row(kv.first, kv.second);
  if (per_label) {
    header("per label");
    for (const auto& kv : s.per_label) row(kv.first, kv.second);
  }
  if (s.skipped_files > 0 || s.dropped_short > 0 || s.build_seconds > 0) {
    o << "skipped files: " << s.skipped_files << ", takes shorter than the minimum: " << s.dropped_short << "\n";
    const size_t shown = std::min<size_t>(s.skipped.size(), 10);
    for (size_t i = 0; i < shown; ++i) o << "  skipped " << s.skipped[i] << "\n";
    if (s.skipped.size() > shown) o << "  ... and " << s.skipped.size() - shown << " more\n";
  }
  if (s.build_seconds > 0) o << "build time: " << std::fixed << std::setprecision(1) << s.build_seconds << " s\n";
  return o.str();
}

}  // namespace sinc
