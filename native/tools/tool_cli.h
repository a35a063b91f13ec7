// Command lines of the sinc-* tools: options are CLI11 declarations, so --help is generated
// from them and numbers are checked (an integer option refuses "2.7", a range names its
// bounds). One exit-code convention: 0 done or --help, 1 the work failed, 2 a bad command line.
#pragma once
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace sinc_tools {

// Parses argv into app's bound variables. Returns -1 to go on, else the exit code (0 after
// --help, which prints the generated help on stdout; 2 after a bad command line, whose reason
// goes to stderr).
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return 2;
  }
}

// Runs a tool's work: an exception becomes "<tool>: error: <what>" on stderr and exit code 1.
template <typename Body>
int run(const std::string& tool, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n%s: error: %s\n", tool.c_str(), e.what());
    return 1;
  }
}

// "a,b,,c" -> {"a", "b", "c"} (empty items dropped), for the options that take a list.
inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  for (char c : s + ",") {
    if (c != ',') { item += c; continue; }
    if (!item.empty()) out.push_back(item);
    item.clear();
  }
  return out;
}

// A list option written "a,b,c": stored in `into` (the items, empty ones dropped).
inline CLI::Option* add_list(CLI::App& app, const std::string& name, std::vector<std::string>& into,
                             const std::string& help) {
  return app.add_option_function<std::string>(name, [&into](const std::string& v) { into = split_commas(v); }, help);
}

// Data-parallel ranks (sinc/parallel.h): each flag falls back to torchrun's environment variable,
// so torchrun and srun start the tool unchanged.
template <typename Parallel>
void add_parallel_options(CLI::App& app, Parallel& p) {
  app.add_option("--world-size", p.world_size, "N data-parallel ranks")->envname("WORLD_SIZE")->capture_default_str();
  app.add_option("--rank", p.rank, "R: this process's rank, 0..N-1 (rank 0 writes)")->envname("RANK");
  app.add_option("--local-rank", p.local_rank, "this process's rank on its machine")->envname("LOCAL_RANK");
  app.add_option("--master-addr", p.master_addr, "HOST of rank 0 (rendezvous)")->envname("MASTER_ADDR")
      ->capture_default_str();
  app.add_option("--master-port", p.master_port, "PORT of the rendezvous")->envname("MASTER_PORT")
      ->capture_default_str();
  app.add_option("--parallel-timeout", p.timeout_s, "S: a rank waiting longer for the others fails")
      ->envname("SINC_PARALLEL_TIMEOUT")->capture_default_str();
}

// The options sinc-train and sinc-train-prior share (TrainParams and PriorTrainParams name these
// fields alike): what an epoch shows and how often, its crops, its time and seed.
template <typename Params>
void add_epoch_options(CLI::App& app, Params& p, std::string& exclude_pairs_file) {
  app.add_option("--p-synthetic", p.p_synthetic, "share of synthetic pairs in a batch")->capture_default_str();
  app.add_flag("--random-compose", p.random_compose, "synthetic pairs composed with random part sets");
  app.add_option("--exclude-pairs", exclude_pairs_file, "FILE of content pairs kept out of training");
  add_list(app, "--focus", p.focus_contents, "LABEL[:K],... oversample these labels K times per epoch");
  app.add_option("--focus-repeat", p.focus_repeat, "K for --focus entries without one")->capture_default_str();
  app.add_option("--content-floor", p.content_floor, "N: every content appears >= N times per epoch");
  app.add_flag("--augment-locomotion", p.augment_locomotion, "+ walks backwards / in a circle made from the walks");
  app.add_flag("--mirror", p.mirror, "+ a left-right mirrored copy of every clip (texts, content, parts too)");
  app.add_option("--loop-gaits", p.loop_gaits_seconds, "SECONDS: + short runs extended by their own gait cycle");
  app.add_flag("--straight-jogs", p.straight_jogs, "+ HDM05's circling jogs straightened (content 'jog')");
  app.add_option("--max-crop-seconds", p.max_crop_seconds, "S: longest crop")->capture_default_str();
  app.add_option("--delay-start", p.delay_start_seconds,
                 "S: a view shorter than its crop holds its first pose up to S seconds first (0: off)")
      ->capture_default_str();
  add_list(app, "--delay-start-contents", p.delay_start_contents, "LABEL,... the clips --delay-start applies to (all)");
  app.add_option("--hold-end", p.hold_end_seconds,
                 "S: a view shorter than its crop holds its last pose up to S seconds after, in the slack the delay left (0: off)")
      ->capture_default_str();
  add_list(app, "--hold-end-contents", p.hold_end_contents, "LABEL,... the clips --hold-end applies to (all)");
  app.add_option("--max-minutes", p.max_minutes, "M (0: no limit)");
  app.add_option("--seed", p.seed, "S")->capture_default_str();
  add_parallel_options(app, p.parallel);
}

}  // namespace sinc_tools
