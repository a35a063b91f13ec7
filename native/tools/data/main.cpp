// sinc-data: unpack the mocap archives and build the training dataset.
//
//   sinc-data build [--shared DIR] [--cache DIR] [--out FILE] [--fps 20] [--limit N]
//                   [--min-seconds 0.5] [--max-seconds 10] [--threads 2] [--datasets bandai1,bandai2,hdm05,cmu,cmuextra,reactidle,deepmimic,quaternius] [--seed 2023] [--quiet]
//   sinc-data summary FILE [--labels]
//
// Defaults: --shared ../shared/data, --cache $SINC_DATA_CACHE (else build/data-cache),
// --out <cache>/dataset-<fps>fps.bin. Archives already unpacked in the cache are reused;
// ../shared stays read-only (we unpack into <cache>/<name>.partial, then rename).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/dataset_builder.h"
#include "sinc/error.h"
#include "sinc/log.h"
#include "../tool_args.h"

namespace fs = std::filesystem;

namespace {

int usage() {
  std::cerr << "usage:\n"
               "  sinc-data build [--shared DIR] [--cache DIR] [--out FILE] [--fps 20] [--limit N]\n"
               "                  [--min-seconds 0.5] [--max-seconds 10] [--threads 2] [--datasets bandai1,bandai2,hdm05,cmu,cmuextra,reactidle,deepmimic,quaternius] [--seed 2023] [--quiet]\n"
               "  sinc-data summary FILE [--labels]\n";
  return 2;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}


// Unpacks <shared>/<name>.tar.xz into <cache>/<name>/ unless that folder exists.
void ensure_unpacked(const std::string& shared, const std::string& cache, const std::string& name, bool quiet) {
  const fs::path target = fs::path(cache) / name;
  if (fs::is_directory(target)) return;
  const fs::path archive = fs::path(shared) / (name + ".tar.xz");
  sinc::check(fs::exists(archive), "archive '" + archive.string() + "' not found and '" + target.string() +
                                       "' is not unpacked yet (use --shared DIR)");
  const fs::path partial = fs::path(cache) / (name + ".partial");
  fs::remove_all(partial);
  fs::create_directories(partial);
  if (!quiet) std::cerr << "unpacking " << archive.string() << " -> " << target.string() << "\n";
  const std::string cmd = "tar -xJf " + shell_quote(archive.string()) + " -C " + shell_quote(partial.string());
  int rc = std::system(cmd.c_str());
  if (rc != 0) {
    fs::remove_all(partial);
    throw sinc::Error("unpacking '" + archive.string() + "' failed (tar exit status " +
                      std::to_string(WIFEXITED(rc) ? WEXITSTATUS(rc) : rc) + ")");
  }
  fs::rename(partial, target);
}

int cmd_build(const std::vector<std::string>& args) {
  sinc::DatasetBuildParams p = sinc::dataset_build_default_params();
  std::string shared = "../shared/data";
  const char* env_cache = std::getenv("SINC_DATA_CACHE");
  std::string cache = env_cache && *env_cache ? env_cache : "build/data-cache";
  std::string out;
  bool quiet = false;
  for (sinc_tools::Args flags(args); flags.next();) {
    const std::string a = flags.flag();
    if (a == "--shared") shared = flags.value();
    else if (a == "--cache") cache = flags.value();
    else if (a == "--out") out = flags.value();
    else if (a == "--fps") p.fps = flags.number();
    else if (a == "--min-seconds") p.min_seconds = flags.number();
    else if (a == "--max-seconds") p.max_seconds = flags.number();
    else if (a == "--limit") p.limit_per_dataset = static_cast<int>(flags.number());
    else if (a == "--threads") p.threads = static_cast<int>(flags.number());
    else if (a == "--seed") p.seed = static_cast<uint64_t>(flags.number());
    else if (a == "--datasets") p.datasets = sinc_tools::split_commas(flags.value());
    else if (a == "--quiet") quiet = true;
    else throw sinc::Error("unknown option '" + a + "'");
  }
  sinc::check(p.fps > 0 && p.fps <= 240, "--fps must be in (0, 240]");
  sinc::check(p.threads >= 1 && p.threads <= 64, "--threads must be in 1..64");
  sinc::check(!p.datasets.empty(), "--datasets: empty list");
  if (out.empty()) {
    std::ostringstream name;
    name << "dataset-" << p.fps << "fps.bin";
    out = (fs::path(cache) / name.str()).string();
  }
  fs::create_directories(cache);
  for (const std::string& d : p.datasets) ensure_unpacked(shared, cache, sinc::dataset_archive_name(d), quiet);
  p.cache_dir = cache;
  if (!quiet)
    p.progress = [](int done, int total) {
      if (done % 200 == 0 || done == total) std::cerr << "  loaded " << done << "/" << total << " takes\n";
      return true;
    };
  sinc::DatasetSummary summary;
  sinc::Dataset d = sinc::build_dataset(p, &summary);
  sinc::check(!d.clips.empty(), "no clips were built (every take failed or was too short)");
  sinc::dataset_save(d, out);
  std::cout << sinc::format_summary(summary) << "wrote " << out << " (" << fs::file_size(out) / (1024.0 * 1024.0)
            << " MiB)\n";
  return 0;
}

int cmd_summary(const std::vector<std::string>& args) {
  if (args.empty()) return usage();
  bool labels = false;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--labels") labels = true;
    else throw sinc::Error("unknown option '" + args[i] + "'");
  }
  sinc::Dataset d = sinc::dataset_load(args[0]);
  std::cout << sinc::format_summary(sinc::summarize_dataset(d), labels);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string command = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "build") return cmd_build(args);
    if (command == "summary") return cmd_summary(args);
    if (command == "-h" || command == "--help") {
      usage();
      return 0;
    }
    std::cerr << "sinc-data: unknown command '" << command << "'\n";
    return usage();
  } catch (const std::exception& e) {
    std::cerr << "sinc-data: error: " << e.what() << "\n";
    return 1;
  }
}
