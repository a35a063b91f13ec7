// Benchmarks: labeler per phrase (lexicon path and word-vector path), store load, compositor
// per 300-frame pair, synthetic-partner sampling over a dataset-sized part list.
//   build/sinc-bench-labeler-compose [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "sinc/compose.h"
#include "sinc/labeler.h"
#include "sinc/word_vectors.h"

namespace {

const std::vector<std::string>& phrases() {
  static const std::vector<std::string> p = {
      "wave with the right hand", "walk forward", "a person sits down on a chair", "kick with the left foot",
      "turn around and walk back", "raise both arms above the head", "look to the left", "do a cartwheel",
      "hop on one leg", "put the hands on the hips"};
  return p;
}

sinc::Motion random_motion(int frames, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-0.8, 0.8);
  sinc::Motion m(frames, 30.0, 22);
  for (double& v : m.poses) v = angle(rng);
  for (int t = 0; t < frames; ++t) m.set_translation(t, sinc::Vec3(0.01 * t, 0.02 * t, 0.9));
  return m;
}

void BM_LabelerLexiconPhrase(benchmark::State& state) {
  const sinc::Labeler& labeler = sinc::default_labeler();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(labeler.score(phrases()[i++ % phrases().size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LabelerLexiconPhrase);

// Unknown verb: nearest labelled neighbours in word-vector space (the slow path).
void BM_LabelerUnknownVerb(benchmark::State& state) {
  const sinc::Labeler& labeler = sinc::default_labeler();
  for (auto _ : state) benchmark::DoNotOptimize(labeler.score("trudge slowly uphill"));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LabelerUnknownVerb);

void BM_WordVectorsLoad(benchmark::State& state) {
  const std::string path = sinc::WordVectors::default_path();
  for (auto _ : state) benchmark::DoNotOptimize(sinc::WordVectors::load(path));
}
BENCHMARK(BM_WordVectorsLoad)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Compose300(benchmark::State& state) {
  const sinc::Motion a = random_motion(300, 1), b = random_motion(300, 2);
  sinc::PartSet walk, wave;
  walk.set(sinc::PART_GLOBAL);
  walk.set(sinc::PART_LEFT_LEG);
  walk.set(sinc::PART_RIGHT_LEG);
  wave.set(sinc::PART_RIGHT_ARM);
  const auto mode = static_cast<sinc::TrimMode>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(sinc::compose_motions(a, walk, b, wave, mode));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Compose300)->Arg(sinc::TRIM_FROM_START)->Arg(sinc::TRIM_CENTERED)->Unit(benchmark::kMicrosecond);

void BM_SamplePartner(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::vector<sinc::PartSet> parts(static_cast<size_t>(state.range(0)));
  for (auto& p : parts) p.bits = static_cast<uint8_t>(1 + rng() % 63);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sinc::sample_compatible_partner(parts, i++ % parts.size(), rng));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SamplePartner)->Arg(3336);

}  // namespace

BENCHMARK_MAIN();
