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
#include "../tool_cli.h"

namespace fs = std::filesystem;

namespace {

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

int cmd_build(sinc::DatasetBuildParams p, const std::string& shared, const std::string& cache, std::string out,
              bool quiet) {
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

int cmd_summary(const std::string& path, bool labels) {
  sinc::Dataset d = sinc::dataset_load(path);
  std::cout << sinc::format_summary(sinc::summarize_dataset(d), labels);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Unpacks the mocap archives and builds the training dataset.", "sinc-data"};
  app.require_subcommand(1);
  sinc::DatasetBuildParams p = sinc::dataset_build_default_params();
  std::string shared = "../shared/data", out, summary_path, datasets;
  const char* env_cache = std::getenv("SINC_DATA_CACHE");
  std::string cache = env_cache && *env_cache ? env_cache : "build/data-cache";
  bool quiet = false, labels = false;
  for (const std::string& d : p.datasets) datasets += (datasets.empty() ? "" : ",") + d;
  CLI::App* build = app.add_subcommand("build", "build the dataset file from the archives");
  build->add_option("--shared", shared, "DIR of the archives (read-only)")->capture_default_str();
  build->add_option("--cache", cache, "DIR where archives are unpacked ($SINC_DATA_CACHE)")->capture_default_str();
  build->add_option("--out", out, "FILE (default: <cache>/dataset-<fps>fps.bin)");
  build->add_option("--fps", p.fps, "frame rate of the clips")->capture_default_str();
  build->add_option("--limit", p.limit_per_dataset, "N takes per dataset (0: all)");
  build->add_option("--min-seconds", p.min_seconds, "shortest clip")->capture_default_str();
  build->add_option("--max-seconds", p.max_seconds, "longest clip")->capture_default_str();
  build->add_option("--threads", p.threads, "loader threads")->capture_default_str();
  build->add_option("--datasets", datasets, "NAME,... of the archives to read")->capture_default_str();
  build->add_option("--seed", p.seed, "split seed")->capture_default_str();
  build->add_flag("--quiet", quiet, "no progress");
  CLI::App* summary = app.add_subcommand("summary", "clips, minutes and splits of a dataset file");
  summary->add_option("file", summary_path, "FILE")->required();
  summary->add_flag("--labels", labels, "list the labels too");
  if (const int code = sinc_tools::parse(app, argc, argv); code >= 0) return code;
  return sinc_tools::run("sinc-data", [&]() {
    if (*summary) return cmd_summary(summary_path, labels);
    p.datasets = sinc_tools::split_commas(datasets);
    return cmd_build(p, shared, cache, out, quiet);
  });
}
