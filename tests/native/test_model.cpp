// Tests of the SINC VAE: overfitting a handful of clips, determinism (in process and across a
// fork), checkpoint identity and corruption handling, OOV text, argument checks, the exact
// inference speed-ups and the padding mask.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ATen/Parallel.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <nlohmann/json.hpp>

#include "model/model_impl.h"
#include "model/training_data.h"
#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/foot_contact.h"
#include "sinc/kinematics.h"
#include "sinc/locomotion_augment.h"
#include "sinc/model.h"
#include "sinc/resample.h"
#include "sinc/skeleton.h"
#include "tiny_model.h"

namespace {
using namespace sinc_test_tiny;

sinc::Model fresh_model(uint64_t seed = 0) {
  sinc::Model m(tiny_config(), tiny_vectors(), seed);
  sinc::Dataset d = tiny_dataset();
  std::vector<std::vector<float>> f;
  for (auto& c : d.clips) f.push_back(sinc::motion_to_features(c.motion));
  m.set_normalizer(sinc::Normalizer::fit(f));
  return m;
}

std::string temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("sinc-test-model-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

std::vector<double> flatten(const std::vector<sinc::Motion>& ms) {
  std::vector<double> out;
  for (auto& m : ms) {
    out.insert(out.end(), m.poses.begin(), m.poses.end());
    out.insert(out.end(), m.trans.begin(), m.trans.end());
  }
  return out;
}

sinc::GenerateParams params_for(const std::string& text, double seconds = 2.0, int samples = 2) {
  sinc::GenerateParams p = sinc::generate_params_default();
  p.actions = {text};
  p.seconds = seconds;
  p.samples = samples;
  return p;
}

class ModelTest : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }
};

TEST_F(ModelTest, OverfitsAHandfulOfClips) {
  sinc::Dataset data = tiny_dataset();
  sinc::ModelConfig config = tiny_config();
  config.dropout = 0.0;
  config.contact_outputs = 0;  // the reference objective alone (contacts share the tiny decoder)
  sinc::TrainParams tp = sinc::train_params_default();
  tp.out_dir = temp_dir("overfit");
  tp.single_only = true;
  tp.batch_size = 4;
  tp.epochs = 400;
  tp.min_crop_seconds = tp.max_crop_seconds = 2.0;  // whole clips
  tp.learning_rate = 1e-3;
  tp.log_every_steps = 0;
  tp.save_best = false;
  tp.checkpoint_minutes = 60;  // only the final save
  double first = -1, last = -1;
  sinc::Model model = sinc::train_model(data, config, tp, tiny_vectors(), [&](const sinc::TrainProgress& p) {
    if (p.epoch_end) {
      if (first < 0) first = p.loss.recons_text;
      last = p.loss.recons_text;
    }
    return true;
  });
  ASSERT_GT(first, 0);
  // Smooth-L1 on normalised features: ~0.23 after the first step, ~0.02 after 400.
  EXPECT_LT(last, 0.15 * first) << "first " << first << " last " << last;
  EXPECT_LT(last, 0.035);
  // Reconstruction from text (mean z) is close to the clip, in features and in rotations.
  for (int i = 0; i < 4; ++i) {
    const auto& clip = data.clips[i];
    sinc::GenerateParams p = params_for(clip.texts[0], 2.0, 1);
    p.mean = true;
    p.foot_lock = false;  // the model's own output is what is compared
    auto gen = model.generate(p);
    ASSERT_EQ(gen[0].frames(), 40);
    auto fg = sinc::motion_to_features(gen[0]);
    auto ft = sinc::motion_to_features(clip.motion);
    double err = 0;
    for (int t = 0; t < 40; ++t)
      for (int k = 3; k < sinc::kFeatureDim; ++k) err += std::abs(fg[t * sinc::kFeatureDim + k] - ft[t * sinc::kFeatureDim + k]);
    err /= 40.0 * (sinc::kFeatureDim - 3);
    EXPECT_LT(err, 0.03) << clip.texts[0];
    double height_err = 0;
    for (int t = 0; t < 40; ++t) height_err += std::abs(gen[0].trans[t * 3 + 2] - clip.motion.trans[t * 3 + 2]) / 40;
    EXPECT_LT(height_err, 0.02) << clip.texts[0];
  }
  std::filesystem::remove_all(tp.out_dir);
}

TEST_F(ModelTest, SameSeedSameOutputDifferentSeedDifferent) {
  sinc::Model model = fresh_model();
  auto a = flatten(model.generate(params_for("wave with the right hand")));
  auto b = flatten(model.generate(params_for("wave with the right hand")));
  EXPECT_EQ(a, b);
  auto p = params_for("wave with the right hand");
  p.seed = 1;
  EXPECT_NE(a, flatten(model.generate(p)));
  // Two models built with the same seed are identical.
  sinc::Model other = fresh_model();
  EXPECT_EQ(a, flatten(other.generate(params_for("wave with the right hand"))));
  // Mean mode: all samples equal.
  p.mean = true;
  auto ms = model.generate(p);
  EXPECT_EQ(ms[0].poses, ms[1].poses);
}

TEST_F(ModelTest, SameSeedSameOutputAcrossProcesses) {
  sinc::Model model = fresh_model();
  const std::string dir = temp_dir("fork");
  model.save(dir + "/m.sinc");
  auto here = flatten(model.generate(params_for("walk forward")));
  int fd[2];
  ASSERT_EQ(pipe(fd), 0);
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: a fresh load in another process
    close(fd[0]);
    int rc = 0;
    try {
      sinc::Model m = sinc::Model::load(dir + "/m.sinc", tiny_vectors());
      auto v = flatten(m.generate(params_for("walk forward")));
      if (write(fd[1], v.data(), v.size() * sizeof(double)) != static_cast<ssize_t>(v.size() * sizeof(double))) rc = 2;
    } catch (...) { rc = 3; }
    close(fd[1]);
    _exit(rc);
  }
  close(fd[1]);
  std::vector<double> there(here.size());
  size_t got = 0;
  while (got < there.size() * sizeof(double)) {
    ssize_t r = read(fd[0], reinterpret_cast<char*>(there.data()) + got, there.size() * sizeof(double) - got);
    if (r <= 0) break;
    got += static_cast<size_t>(r);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  ASSERT_EQ(got, here.size() * sizeof(double));
  EXPECT_EQ(here, there);
  std::filesystem::remove_all(dir);
}

TEST_F(ModelTest, CheckpointSaveLoadIsIdentity) {
  sinc::Model model = fresh_model(3);
  const std::string dir = temp_dir("ckpt");
  model.save(dir + "/m.sinc");
  sinc::Model loaded = sinc::Model::load(dir + "/m.sinc", tiny_vectors());
  EXPECT_EQ(sinc::model_config_to_text(model.config()), sinc::model_config_to_text(loaded.config()));
  EXPECT_EQ(model.normalizer().mean, loaded.normalizer().mean);
  EXPECT_EQ(model.normalizer().std, loaded.normalizer().std);
  EXPECT_EQ(model.parameter_count(), loaded.parameter_count());
  auto pa = model.impl().vae->named_parameters(), pb = loaded.impl().vae->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
  EXPECT_EQ(flatten(model.generate(params_for("raise the left arm"))),
            flatten(loaded.generate(params_for("raise the left arm"))));
  // Saving the loaded model gives the same bytes.
  loaded.save(dir + "/m2.sinc");
  std::ifstream f1(dir + "/m.sinc", std::ios::binary), f2(dir + "/m2.sinc", std::ios::binary);
  std::string b1((std::istreambuf_iterator<char>(f1)), {}), b2((std::istreambuf_iterator<char>(f2)), {});
  EXPECT_EQ(b1, b2);
  std::filesystem::remove_all(dir);
}

void expect_load_error(const std::string& path, const std::string& needle) {
  try {
    sinc::Model::load(path, tiny_vectors());
    ADD_FAILURE() << "no error loading " << path;
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(ModelTest, BadCheckpointsFailClearly) {
  sinc::Model model = fresh_model();
  const std::string dir = temp_dir("bad");
  model.save(dir + "/m.sinc");
  std::ifstream f(dir + "/m.sinc", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream o(dir + "/" + name, std::ios::binary);
    o << content;
    return dir + "/" + name;
  };
  for (size_t cut : {size_t(0), size_t(5), size_t(30), bytes.size() / 2, bytes.size() - 1})
    expect_load_error(write("cut.sinc", bytes.substr(0, cut)), cut < 8 ? "not a SINC model" : "truncated");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  expect_load_error(write("flip.sinc", flipped), "checksum");
  expect_load_error(write("foreign.sinc", "PK\x03\x04 this is a zip, not a model"), "not a SINC model");
  std::string version = bytes;
  version[8] = 99;
  expect_load_error(write("version.sinc", version), "version 99");
  expect_load_error(dir + "/missing.sinc", "cannot open");
  // A different word-vector store is refused.
  auto other = std::make_shared<const sinc::WordVectors>(std::vector<std::string>{"walk"},
                                                         std::vector<float>(sinc::WordVectors::kDim, 0.5f));
  EXPECT_THROW(sinc::Model::load(dir + "/m.sinc", other), sinc::Error);
  // A well-formed file whose tensor shape disagrees with its config.
  auto data = sinc::detail::checkpoint_read(dir + "/m.sinc");
  data.tensors[0].second = torch::zeros({3, 3});
  sinc::detail::checkpoint_write(dir + "/shape.sinc", data);
  expect_load_error(dir + "/shape.sinc", "has shape");
  std::filesystem::remove_all(dir);
}

TEST_F(ModelTest, OutOfVocabularyAndBadArguments) {
  sinc::Model model = fresh_model();
  auto all_unknown = params_for("xyzzy qwertyuiop");  // no known word: <unk> when allowed
  all_unknown.allow_unknown = true;
  auto oov = model.generate(all_unknown);
  ASSERT_EQ(oov.size(), 2u);
  EXPECT_EQ(oov[0].frames(), 40);
  auto mixed = model.generate(params_for("walk zorbly forward"));  // unknown word skipped
  EXPECT_EQ(flatten(mixed), flatten(model.generate(params_for("walk forward"))));
  EXPECT_THROW(model.generate(params_for("")), sinc::Error);
  EXPECT_THROW(model.generate(params_for("   ")), sinc::Error);
  sinc::GenerateParams none = params_for("walk");
  none.actions.clear();
  EXPECT_THROW(model.generate(none), sinc::Error);
  for (double s : {0.0, -1.0, 1000.0, std::nan("")}) EXPECT_THROW(model.generate(params_for("walk", s)), sinc::Error) << s;
  EXPECT_THROW(model.generate(params_for("walk", 2.0, 0)), sinc::Error);
  EXPECT_THROW(model.generate(params_for("walk", 2.0, 100000)), sinc::Error);
}

TEST_F(ModelTest, ComposeAndSingleMethods) {
  if (!std::filesystem::exists(sinc::WordVectors::default_path()))
    GTEST_SKIP() << "default word-vector store absent (" << sinc::WordVectors::default_path() << ")";
  sinc::Model model = fresh_model();
  sinc::GenerateParams p = params_for("walk forward", 2.0, 2);
  p.actions = {"walk forward", "wave with the right hand"};
  auto sinc_out = model.generate(p);
  p.method = sinc::GENERATE_SINGLE;
  auto single = model.generate(p);
  p.method = sinc::GENERATE_COMPOSE;
  auto composed = model.generate(p);
  ASSERT_EQ(composed.size(), 2u);
  EXPECT_EQ(composed[0].frames(), 40);
  EXPECT_EQ(single[0].frames(), 40);
  // Different texts ("... at the same time" vs "... while ...") give different motions.
  EXPECT_NE(flatten(sinc_out), flatten(single));
  EXPECT_THROW(sinc::generate_method_from_name("gpt"), sinc::Error);
}

TEST_F(ModelTest, FastDecodingEqualsReference) {
  sinc::Model model = fresh_model(5);
  std::vector<float> z(3 * 64);
  std::mt19937_64 rng(1);
  std::normal_distribution<float> n;
  for (auto& x : z) x = n(rng);
  auto fast = flatten(model.decode(z, 37, true));
  auto slow = flatten(model.decode(z, 37, false));
  auto again = flatten(model.decode(z, 37, true));  // served from the cache
  ASSERT_EQ(fast.size(), slow.size());
  double worst = 0;
  for (size_t i = 0; i < fast.size(); ++i) worst = std::max(worst, std::abs(fast[i] - slow[i]));
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(fast, again);
}

// One epoch of sinc-train --init-from `start` (saved to DIR/start.sinc) with `config`.
sinc::Model train_one_epoch_from(const sinc::Model& start, const sinc::ModelConfig& config, const sinc::Dataset& data,
                                 const std::string& dir, const std::vector<std::string>& frozen = {}) {
  start.save(dir + "/start.sinc");
  sinc::TrainParams tp = sinc::train_params_default();
  tp.out_dir = dir + "/run";
  tp.init_from = dir + "/start.sinc";
  tp.epochs = 1;
  tp.batch_size = 4;
  tp.log_every_steps = 0;
  tp.save_best = false;
  tp.frozen = frozen;
  return sinc::train_model(data, config, tp, tiny_vectors());
}

// Widening the feed-forward blocks keeps what the model computes (encodings and decodings alike),
// adds parameters, and trains from there; a narrower width is refused.
TEST_F(ModelTest, WidenedFeedForwardComputesTheSameAndTrains) {
  sinc::Model model = fresh_model(6);
  sinc::Dataset data = tiny_dataset();
  const int ff = model.config().ff_size;
  sinc::Model wide = sinc::grow_model(model, 2 * ff, model.config().memory_tokens, 1);
  EXPECT_EQ(wide.config().ff_size, 2 * ff);
  EXPECT_GT(wide.parameter_count(), model.parameter_count());
  std::vector<sinc::Motion> clips = {data.clips[0].motion, data.clips[1].motion};
  auto close = [](const std::vector<float>& a, const std::vector<float>& b) {
    EXPECT_EQ(a.size(), b.size());
    double worst = 0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
    return worst;
  };
  EXPECT_LT(close(model.encode_motion_mean(clips), wide.encode_motion_mean(clips)), 1e-5);
  EXPECT_LT(close(model.encode_text_mean({data.clips[0].texts[0]}), wide.encode_text_mean({data.clips[0].texts[0]})), 1e-5);
  std::vector<float> z(2 * model.config().latent_dim);
  std::mt19937_64 rng(2);
  std::normal_distribution<float> n;
  for (auto& x : z) x = n(rng);
  const auto a = flatten(model.decode(z, 30)), b = flatten(wide.decode(z, 30));
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 1e-4);
  EXPECT_THROW(sinc::grow_model(model, ff - 1, model.config().memory_tokens), sinc::Error);
  // sinc-train --init-from a narrower checkpoint with a wider --config: grown, then trained
  sinc::ModelConfig config = tiny_config();
  config.ff_size = 2 * ff;
  sinc::Model trained = train_one_epoch_from(model, config, data, temp_dir("widen"));
  EXPECT_EQ(trained.config().ff_size, 2 * ff);
  EXPECT_EQ(trained.parameter_count(), wide.parameter_count());
}

// TrainParams::frozen: the named parts keep their weights bit for bit while the others train;
// unknown parts and freezing everything are refused.
TEST_F(ModelTest, FrozenPartsKeepTheirWeightsWhileTheOthersTrain) {
  sinc::Model model = fresh_model(6);
  sinc::Dataset data = tiny_dataset();
  sinc::Model trained = train_one_epoch_from(model, tiny_config(), data, temp_dir("frozen"), {"decoder"});
  auto weights = [](sinc::Model& m, const std::string& prefix) {
    std::vector<torch::Tensor> out;
    for (const auto& p : m.impl().vae->named_parameters())
      if (p.key().rfind(prefix, 0) == 0) out.push_back(p.value().detach().clone());
    return out;
  };
  for (const std::string part : {"decoder", "motion_encoder", "text_encoder"}) {
    const auto before = weights(model, part), after = weights(trained, part);
    ASSERT_EQ(before.size(), after.size());
    ASSERT_FALSE(before.empty()) << part;
    bool same = true;
    for (size_t i = 0; i < before.size(); ++i) same = same && torch::equal(before[i], after[i]);
    EXPECT_EQ(same, part == "decoder") << part;
  }
  sinc::TrainParams tp = sinc::train_params_default();
  tp.frozen = {"encoder"};
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  tp.frozen = {"decoder", "motion_encoder", "text_encoder"};
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
}

// Decoder memory tokens (ModelConfig::memory_tokens): a one-token model grown to K tokens starts
// near what it computed, the cached inference path agrees with the reference one, a K-token
// checkpoint round-trips, and --init-from grows a one-token checkpoint.
TEST_F(ModelTest, MemoryTokensStartNearTheOneTokenDecoderAndTrain) {
  sinc::Model model = fresh_model(6);
  sinc::Dataset data = tiny_dataset();
  const int ff = model.config().ff_size;
  sinc::Model grown = sinc::grow_model(model, ff, 4, 1);
  EXPECT_EQ(grown.config().memory_tokens, 4);
  EXPECT_GT(grown.parameter_count(), model.parameter_count());
  std::vector<float> z(2 * model.config().latent_dim);
  std::mt19937_64 rng(2);
  std::normal_distribution<float> n;
  for (auto& x : z) x = n(rng);
  const auto one = flatten(model.decode(z, 30)), cached = flatten(grown.decode(z, 30)),
             reference = flatten(grown.decode(z, 30, false));
  ASSERT_EQ(one.size(), cached.size());
  ASSERT_EQ(cached.size(), reference.size());
  double from_one = 0, paths = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    from_one = std::max(from_one, static_cast<double>(std::abs(one[i] - cached[i])));
    paths = std::max(paths, static_cast<double>(std::abs(cached[i] - reference[i])));
  }
  EXPECT_GT(from_one, 0.0);   // the tokens' maps are there...
  EXPECT_LT(from_one, 0.05);  // ...and small: the decoder starts near the one-token one
  EXPECT_LT(paths, 1e-4);
  // The config text names the tokens; a checkpoint round-trips them.
  EXPECT_NE(sinc::model_config_to_text(grown.config()).find("memory_tokens 4"), std::string::npos);
  const std::string dir = temp_dir("memory-tokens");
  grown.save(dir + "/grown.sinc");
  sinc::Model back = sinc::Model::load(dir + "/grown.sinc", tiny_vectors());
  EXPECT_EQ(back.config().memory_tokens, 4);
  const auto again = flatten(back.decode(z, 30));
  for (size_t i = 0; i < again.size(); ++i) ASSERT_NEAR(again[i], cached[i], 1e-6);
  EXPECT_THROW(sinc::grow_model(grown, ff, 2), sinc::Error);  // from one token only
  EXPECT_THROW(sinc::model_config_from_text("memory_tokens 0\n", "x"), sinc::Error);
  // sinc-train --init-from a one-token checkpoint with a K-token --config: grown, then trained
  sinc::ModelConfig config = tiny_config();
  config.memory_tokens = 4;
  sinc::Model trained = train_one_epoch_from(model, config, data, dir);
  EXPECT_EQ(trained.config().memory_tokens, 4);
  EXPECT_EQ(trained.parameter_count(), grown.parameter_count());
}

TEST_F(ModelTest, PaddingDoesNotChangeTheTextEncoding) {
  sinc::Model model = fresh_model();
  auto alone = model.encode_text_mean({"wave"});
  auto batched = model.encode_text_mean({"wave", "walk forward while waving with the right hand"});
  for (int k = 0; k < 64; ++k) EXPECT_NEAR(alone[k], batched[k], 1e-5);
}

// The text encoder's inference path multiplies by transposed copies of its weights; it must give
// the plain products' result, never serve a copy of weights that changed since, and leave the
// training path (with gradients) on the weights themselves.
TEST_F(ModelTest, TransposedWeightCopiesMatchAndFollowTheWeights) {
  sinc::Model model = fresh_model();
  auto& encoder = *model.impl().vae->text_encoder;
  const auto fast = model.encode_text_mean({"walk forward while waving"});
  ASSERT_FALSE(encoder.transposed.empty());  // eval + no grad: the copies were made
  // The plain path: grad mode on (as in training), so no copy is made or used.
  auto batch = sinc::detail::collate_texts({"walk forward while waving"}, *model.impl().vectors, torch::kCPU);
  auto mu = encoder.forward(batch.words, batch.word_valid).mu.detach().contiguous();
  const std::vector<float> plain(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
  ASSERT_EQ(fast.size(), plain.size());
  for (size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(fast[k], plain[k], 1e-5);
  // An in-place change of a weight (what an optimiser step or a load does) bumps its version:
  // the stale copy is not used and the next inference call remakes it.
  {
    torch::NoGradGuard no_grad;
    encoder.projection->weight.mul_(2.0);
  }
  const auto changed = model.encode_text_mean({"walk forward while waving"});
  double moved = 0;
  for (size_t k = 0; k < fast.size(); ++k) moved = std::max(moved, double(std::abs(changed[k] - fast[k])));
  EXPECT_GT(moved, 1e-3);
  const auto& copy = encoder.transposed.at(encoder.projection->weight.unsafeGetTensorImpl());
  EXPECT_EQ(copy.version, static_cast<int64_t>(encoder.projection->weight._version()));
  EXPECT_TRUE(copy.weight_t.equal(encoder.projection->weight.t()));
}

// Quick training settings for the resume tests: batch 2, no step log.
TEST_F(ModelTest, ResumeContinuesExactly) {
  sinc::Dataset data = tiny_dataset();
  sinc::TrainParams tp = quick_train_params(temp_dir("straight"), 4);
  sinc::Model straight = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  tp.out_dir = temp_dir("resumed");
  tp.epochs = 2;
  sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  tp.epochs = 4;
  tp.resume = true;
  sinc::Model resumed = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  auto pa = straight.impl().vae->named_parameters(), pb = resumed.impl().vae->named_parameters();
  for (auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
}

TEST_F(ModelTest, ResumeTakesTheNewLearningRate) {
  // A resume with a near-zero rate must leave the checkpoint's weights (almost) as they were:
  // the rate saved in the optimiser state does not win over the one asked for.
  sinc::Dataset data = tiny_dataset();
  sinc::TrainParams tp = quick_train_params(temp_dir("lr"), 2);
  sinc::Model at_two = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  tp.epochs = 4;
  tp.resume = true;
  tp.learning_rate = 1e-12;
  sinc::Model frozen = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  auto pa = at_two.impl().vae->named_parameters(), pb = frozen.impl().vae->named_parameters();
  for (auto& p : pa) EXPECT_LT((p.value() - pb[p.key()]).abs().max().item<float>(), 1e-6) << p.key();
}

TEST_F(ModelTest, InitFromStartsAtTheCheckpointsWeights) {
  // Fresh optimiser, step 0, but the checkpoint's weights and normaliser: with a near-zero
  // rate the result is the checkpoint; a different architecture is refused by name.
  sinc::Dataset data = tiny_dataset();
  sinc::TrainParams tp = quick_train_params(temp_dir("init-src"), 2);
  sinc::Model source = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  sinc::TrainParams ft = quick_train_params(temp_dir("init-dst"), 1);
  ft.init_from = tp.out_dir + "/model.sinc";
  ft.learning_rate = 1e-12;
  ft.seed = 5;  // a fresh model with this seed would differ from the source
  sinc::Model tuned = sinc::train_model(data, tiny_config(), ft, tiny_vectors());
  auto pa = source.impl().vae->named_parameters(), pb = tuned.impl().vae->named_parameters();
  for (auto& p : pa) EXPECT_LT((p.value() - pb[p.key()]).abs().max().item<float>(), 1e-6) << p.key();
  EXPECT_EQ(source.normalizer().mean, tuned.normalizer().mean);
  // The text-side positional encoding has no weights: the same checkpoint seeds a model with
  // it switched on (the ablation rows share one first stage), and the result carries it.
  sinc::ModelConfig with_pe = tiny_config();
  with_pe.name = "tiny-text-pe";
  with_pe.text_positional_encoding = !with_pe.text_positional_encoding;
  ft.out_dir = temp_dir("init-pe");
  sinc::Model pe = sinc::train_model(data, with_pe, ft, tiny_vectors());
  EXPECT_EQ(pe.config().text_positional_encoding, with_pe.text_positional_encoding);
  EXPECT_EQ(pe.config().name, "tiny-text-pe");
  EXPECT_EQ(sinc::Model::load(ft.out_dir + "/model.sinc", tiny_vectors()).config().text_positional_encoding,
            with_pe.text_positional_encoding);
  // A new root-velocity frame: the weights carry over, the normaliser refits the velocity's two
  // channels only, and the result (saved and loaded) decodes in the new frame.
  sinc::ModelConfig heading = tiny_config();
  heading.root_velocity = sinc::RootVelocityFrame::Heading;
  ft.out_dir = temp_dir("init-heading");
  sinc::Model turned = sinc::train_model(data, heading, ft, tiny_vectors());
  const auto loaded = sinc::Model::load(ft.out_dir + "/model.sinc", tiny_vectors());
  EXPECT_EQ(loaded.config().root_velocity, sinc::RootVelocityFrame::Heading);
  // config.txt beside the checkpoint says so too; a resume that names the world-frame config
  // continues the heading-frame model, and config.txt stays the model's.
  auto config_file = [&] {
    std::ifstream f(ft.out_dir + "/config.txt");
    return sinc::model_config_from_text(std::string(std::istreambuf_iterator<char>(f), {}), "config.txt");
  };
  EXPECT_EQ(config_file().root_velocity, sinc::RootVelocityFrame::Heading);
  ft.resume = true;
  ft.epochs = 2;
  sinc::train_model(data, tiny_config(), ft, tiny_vectors());
  EXPECT_EQ(config_file().root_velocity, sinc::RootVelocityFrame::Heading);
  ft.resume = false;
  for (int k = 0; k < sinc::kFeatureDim; ++k)
    if (k != 1 && k != 2) EXPECT_EQ(source.normalizer().mean[k], turned.normalizer().mean[k]) << k;
  EXPECT_NE(source.normalizer().mean[1], turned.normalizer().mean[1]);
  // Another depth, or a narrower feed-forward, is refused (a wider one is grown: see
  // WidenedFeedForwardComputesTheSameAndTrains).
  sinc::ModelConfig deeper = tiny_config(), narrower = tiny_config();
  deeper.name = "tiny-deep";
  deeper.decoder_layers += 1;
  narrower.name = "tiny-narrow";
  narrower.ff_size /= 2;
  for (const sinc::ModelConfig& other : {deeper, narrower}) {
    ft.out_dir = temp_dir("init-bad-" + other.name);
    try {
      sinc::train_model(data, other, ft, tiny_vectors());
      ADD_FAILURE() << "a config mismatch must be refused: " << other.name;
    } catch (const sinc::Error& e) {
      EXPECT_NE(std::string(e.what()).find("differs from the config"), std::string::npos) << e.what();
    }
  }
}

TEST_F(ModelTest, ConfigTextRoundTripAndErrors) {
  auto ref = sinc::model_config_reference();
  auto back = sinc::model_config_from_text(sinc::model_config_to_text(ref), "ref");
  EXPECT_EQ(sinc::model_config_to_text(ref), sinc::model_config_to_text(back));
  EXPECT_THROW(sinc::model_config_from_text("latent_dim 100\nnum_heads 3\n", "x"), sinc::Error);
  EXPECT_THROW(sinc::model_config_from_text("bogus 1\n", "x"), sinc::Error);
  EXPECT_THROW(sinc::model_config_from_text("fps abc\n", "x"), sinc::Error);
  // The root velocity's frame: absent = world (every older checkpoint), written only when heading.
  EXPECT_EQ(back.root_velocity, sinc::RootVelocityFrame::World);
  EXPECT_EQ(sinc::model_config_to_text(ref).find("root_velocity"), std::string::npos);
  auto heading = ref;
  heading.root_velocity = sinc::RootVelocityFrame::Heading;
  EXPECT_EQ(sinc::model_config_from_text(sinc::model_config_to_text(heading), "h").root_velocity,
            sinc::RootVelocityFrame::Heading);
  try {
    sinc::model_config_from_text("root_velocity local\n", "cfg");
    FAIL() << "an unknown frame must be refused";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'world' or 'heading'"), std::string::npos) << e.what();
  }
  // Reference size is about 16M parameters (SPEC §4).
  sinc::Model big(ref, tiny_vectors());
  EXPECT_GT(big.parameter_count(), 12000000);
  EXPECT_LT(big.parameter_count(), 20000000);
}

}  // namespace

// Crops: random start by default; --crop-from-start anchors every crop at frame 0.
TEST_F(ModelTest, CropsStartAtFrameZeroOnlyWhenAsked) {
  sinc::Dataset data = tiny_dataset();
  std::vector<const sinc::Clip*> clips = {&data.clips[0]};
  sinc::Labeler labeler(tiny_vectors());
  const sinc::Normalizer none;  // invalid: features stay unnormalised
  const auto from_start = sinc::motion_to_features(data.clips[0].motion.slice(0, 25));
  for (bool anchored : {false, true}) {
    sinc::detail::SampleSettings s;
    s.p_synthetic = 0.0;
    s.crop_from_start = anchored;
    sinc::detail::SampleMaker maker(clips, s, labeler);
    int at_start = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) {
      std::mt19937_64 rng(seed);
      auto sample = maker.make(0, rng, none, 25);
      ASSERT_EQ(sample.frames, 25);
      at_start += sample.features == from_start ? 1 : 0;
    }
    if (anchored) EXPECT_EQ(at_start, 20);
    else EXPECT_LT(at_start, 5);  // 16 possible starts: a few draws may hit frame 0
  }
}

TEST_F(ModelTest, FocusEntriesSetHowOftenTheirClipsAppear) {
  sinc::Clip walk, run, wave;
  walk.content = "walk";
  run.content = "run";
  wave.content = "wave";
  const std::vector<const sinc::Clip*> clips = {&walk, &run, &wave};
  auto times = [&](const std::vector<std::string>& focus, int repeat) {
    std::vector<int> n(clips.size(), 0);
    for (int i : sinc::detail::focus_epoch_order(clips, focus, repeat)) ++n[i];
    return n;
  };
  EXPECT_EQ(times({}, 3), (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(times({"walk", "run"}, 2), (std::vector<int>{2, 2, 1}));
  EXPECT_EQ(times({"walk", "run:5"}, 2), (std::vector<int>{2, 5, 1}));
  EXPECT_EQ(times({"wave:1", "walk:100"}, 7), (std::vector<int>{100, 1, 1}));
  for (const char* bad : {"run:", "run:0", "run:101", "run:2x", ":3"}) {
    try {
      sinc::detail::focus_epoch_order(clips, {bad}, 2);
      FAIL() << bad;
    } catch (const sinc::Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  sinc::TrainParams tp = sinc::train_params_default();
  tp.focus_contents = {"run:0"};
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);  // before any data is read
}

TEST_F(ModelTest, ContentFloorRaisesRareContentsWithoutLoweringFocusedOnes) {
  // 6 walks (focused x3 = 18 appearances), 4 kicks, 1 lie-down.
  std::vector<sinc::Clip> storage(11);
  for (int i = 0; i < 6; ++i) storage[i].content = "walk";
  for (int i = 6; i < 10; ++i) storage[i].content = "kick";
  storage[10].content = "lie";
  std::vector<const sinc::Clip*> clips;
  for (const auto& c : storage) clips.push_back(&c);
  auto per_content = [&](int floor) {
    std::map<std::string, int> n;
    for (int i : sinc::detail::focus_epoch_order(clips, {"walk:3"}, 1, floor)) ++n[clips[i]->content];
    return n;
  };
  EXPECT_EQ(per_content(0), (std::map<std::string, int>{{"walk", 18}, {"kick", 4}, {"lie", 1}}));
  // floor 10: kicks 4 -> 3 each (12), the lie-down 10; walks already above it keep 18.
  EXPECT_EQ(per_content(10), (std::map<std::string, int>{{"walk", 18}, {"kick", 12}, {"lie", 10}}));
  // a floor above 100 views of one clip is capped at 100 repeats
  EXPECT_EQ(per_content(500)["lie"], 100);
  EXPECT_EQ(per_content(500)["walk"], 504);
  EXPECT_THROW(sinc::detail::focus_epoch_order(clips, {}, 1, -1), sinc::Error);
  sinc::TrainParams tp = sinc::train_params_default();
  tp.content_floor = -3;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
}

// Two tiny clips of different contents and settings under which each view of a clip is the whole
// clip from its first frame, unpaired: what an augmentation changes in a view is then all that
// differs from the plain view.
class AugmentationTest : public ModelTest {
 protected:
  void SetUp() override {
    ModelTest::SetUp();
    ASSERT_GE(data.clips.size(), 2u);
    ASSERT_NE(data.clips[0].content, data.clips[1].content);
    clips = {&data.clips[0], &data.clips[1]};
    plain.p_synthetic = 0.0;
    plain.crop_from_start = true;
    plain.max_crop_frames = 1000;
  }
  sinc::Dataset data = tiny_dataset();
  std::vector<const sinc::Clip*> clips;
  sinc::Labeler labeler{tiny_vectors()};
  const sinc::Normalizer none;
  sinc::detail::SampleSettings plain;
};

// --time-warp: a listed content's views play at speeds in [1/R, R] (the same motion over fewer or
// more frames); other clips and a run without the warp come out as before, draw for draw.
TEST_F(AugmentationTest, TimeWarpPlaysListedClipsFasterOrSlowerAndLeavesTheOthers) {
  sinc::detail::SampleSettings warp = plain;
  warp.time_warp = 1.5;
  warp.time_warp_contents = {data.clips[0].content};
  sinc::detail::SampleMaker plain_maker(clips, plain, labeler), warp_maker(clips, warp, labeler);
  const int frames = data.clips[0].motion.frames();
  int shorter = 0, longer = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 a(seed);
    const auto warped = warp_maker.make(0, a, none, 1000);
    EXPECT_GE(warped.frames, static_cast<int>(std::floor((frames - 1) / 1.5)) + 1);
    EXPECT_LE(warped.frames, static_cast<int>(std::floor((frames - 1) * 1.5)) + 1);
    shorter += warped.frames < frames - 1;
    longer += warped.frames > frames + 1;
    std::mt19937_64 c(seed), d(seed);
    const auto other = warp_maker.make(1, c, none, 1000), same = plain_maker.make(1, d, none, 1000);
    EXPECT_EQ(other.features, same.features);  // an unlisted clip draws no speed
  }
  EXPECT_GT(shorter, 5);
  EXPECT_GT(longer, 5);
  // A warped view is the clip at another speed from the same start: its first frame is the clip's.
  sinc::detail::SampleSettings all = warp;
  all.time_warp_contents.clear();
  sinc::detail::SampleMaker all_maker({&data.clips[0]}, all, labeler);
  std::mt19937_64 rng(3);
  const auto view = all_maker.make(0, rng, none, 1000);
  const auto full = sinc::motion_to_features(data.clips[0].motion);
  const int channels = static_cast<int>(full.size()) / frames;
  ASSERT_EQ(channels, sinc::kFeatureDim);
  for (int k = 0; k < channels; ++k)
    EXPECT_NEAR(view.features[k], full[k], 1e-6);  // frame 0
  sinc::TrainParams tp = sinc::train_params_default();
  tp.time_warp = 0.5;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  tp.time_warp = 1.3;
  EXPECT_NO_THROW(sinc::train_params_validate(tp));
}

// "content:R" gives one content its own reach: its views stretch up to R even with --time-warp
// off, a bare entry takes --time-warp, an unlisted content none; a malformed reach is refused.
TEST_F(AugmentationTest, TimeWarpEntryWithItsOwnReachWarpsThatContentAsFar) {
  using sinc::detail::time_warp_reach;
  EXPECT_EQ(time_warp_reach({"bow:2", "kick"}, "bow", 1.3), 2.0);
  EXPECT_EQ(time_warp_reach({"bow:2", "kick"}, "kick", 1.3), 1.3);
  EXPECT_EQ(time_warp_reach({"bow:2", "kick"}, "walk", 1.3), 1.0);
  EXPECT_EQ(time_warp_reach({}, "walk", 1.3), 1.3);
  for (const char* bad : {"bow:1", "bow:4", "bow:x", "bow:", ":2"})
    EXPECT_THROW(time_warp_reach({"kick", bad}, "kick", 1.3), sinc::Error) << bad;
  sinc::detail::SampleSettings own = plain;  // time_warp stays 1 (off)
  own.time_warp_contents = {data.clips[0].content + ":2.5"};
  sinc::detail::SampleMaker maker(clips, own, labeler);
  const int frames = data.clips[0].motion.frames();
  int beyond_one_and_a_half = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const auto view = maker.make(0, rng, none, 1000);
    EXPECT_GE(view.frames, static_cast<int>(std::floor((frames - 1) / 2.5)) + 1);
    EXPECT_LE(view.frames, static_cast<int>(std::floor((frames - 1) * 2.5)) + 1);
    beyond_one_and_a_half += view.frames > (frames - 1) * 1.5 + 1 || view.frames < (frames - 1) / 1.5;
  }
  EXPECT_GT(beyond_one_and_a_half, 5);
}

// The amplitude augmentation changes the views of listed clips only (same length, another
// swing), and a run without it draws as before.
TEST_F(AugmentationTest, AmplitudeScalesListedClipsAndLeavesTheOthers) {
  sinc::detail::SampleSettings scaled = plain;
  scaled.amplitude = 1.5;
  scaled.amplitude_contents = {data.clips[0].content};
  sinc::detail::SampleMaker plain_maker(clips, plain, labeler), scaled_maker(clips, scaled, labeler);
  int changed = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    const auto view = scaled_maker.make(0, a, none, 1000), original = plain_maker.make(0, b, none, 1000);
    EXPECT_EQ(view.frames, original.frames);
    changed += view.features != original.features;
    std::mt19937_64 c(seed), d(seed);
    EXPECT_EQ(scaled_maker.make(1, c, none, 1000).features, plain_maker.make(1, d, none, 1000).features);
  }
  EXPECT_EQ(changed, 10);
  sinc::TrainParams tp = sinc::train_params_default();
  tp.amplitude = 0.8;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  tp.amplitude = 1.3;
  EXPECT_NO_THROW(sinc::train_params_validate(tp));
}

// A delayed start lengthens a listed clip's view only within its crop's slack: the clip's own
// frames follow the held first pose whole, and a crop no longer than the clip is as before.
TEST_F(AugmentationTest, DelayedStartHoldsTheFirstPoseWithinTheCropsSlack) {
  sinc::detail::SampleSettings late = plain;
  late.delay_start_seconds = 1.0;
  late.delay_start_contents = {data.clips[0].content};
  sinc::detail::SampleMaker plain_maker(clips, plain, labeler), late_maker(clips, late, labeler);
  const int frames = sinc::at_fps(data.clips[0].motion, late.fps).frames();
  const int crop = frames + 10;  // 10 frames of slack, less than the 20 frames of --delay-start
  const auto original = sinc::motion_to_features(sinc::at_fps(data.clips[0].motion, late.fps));
  const size_t channels = sinc::kFeatureDim;
  int delayed = 0;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    std::mt19937_64 a(seed);
    const auto view = late_maker.make(0, a, none, crop);
    ASSERT_GE(view.frames, frames);
    ASSERT_LE(view.frames, crop);
    const int hold = view.frames - frames;
    delayed += hold > 0;
    // After the hold the clip plays as it is (features past the first frame: velocities differ
    // only where the hold meets the motion).
    for (size_t k = 2 * channels; k < original.size(); ++k)
      ASSERT_NEAR(view.features[hold * channels + k], original[k], 1e-5) << seed;
    std::mt19937_64 b(seed), c(seed);
    EXPECT_EQ(late_maker.make(0, b, none, frames).features, plain_maker.make(0, c, none, frames).features);
    std::mt19937_64 d(seed), e(seed);
    EXPECT_EQ(late_maker.make(1, d, none, 1000).features, plain_maker.make(1, e, none, 1000).features);
  }
  EXPECT_GT(delayed, 20);
  sinc::TrainParams tp = sinc::train_params_default();
  tp.delay_start_seconds = -1;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
}

// A held end follows a listed clip's own frames with its last pose, within the slack the delayed
// start left: the view never outgrows its crop, and the clip plays whole before the hold.
TEST_F(AugmentationTest, HeldEndHoldsTheLastPoseInTheSlackTheDelayedStartLeft) {
  sinc::detail::SampleSettings held = plain;
  held.hold_end_seconds = 1.0;
  held.hold_end_contents = {data.clips[0].content};
  sinc::detail::SampleSettings both = held;
  both.delay_start_seconds = 1.0;
  both.delay_start_contents = held.hold_end_contents;
  sinc::detail::SampleMaker plain_maker(clips, plain, labeler), held_maker(clips, held, labeler),
      both_maker(clips, both, labeler);
  const int frames = sinc::at_fps(data.clips[0].motion, held.fps).frames();
  const int crop = frames + 15;  // 15 frames of slack, less than 20 frames of either
  const auto original = sinc::motion_to_features(sinc::at_fps(data.clips[0].motion, held.fps));
  const size_t channels = sinc::kFeatureDim;
  int lengthened = 0, both_lengthened = 0;
  for (uint64_t seed = 0; seed < 30; ++seed) {
    std::mt19937_64 a(seed);
    const auto view = held_maker.make(0, a, none, crop);
    ASSERT_GE(view.frames, frames);
    ASSERT_LE(view.frames, crop);
    lengthened += view.frames > frames;
    // The clip's own frames come first, as they are (but the last, whose velocities may meet the hold).
    for (size_t k = 0; k + channels < original.size(); ++k) ASSERT_NEAR(view.features[k], original[k], 1e-5) << seed;
    std::mt19937_64 b(seed);
    const auto view2 = both_maker.make(0, b, none, crop);
    ASSERT_GE(view2.frames, frames);
    ASSERT_LE(view2.frames, crop);
    both_lengthened += view2.frames > frames;
    std::mt19937_64 c(seed), d(seed);
    EXPECT_EQ(held_maker.make(0, c, none, frames).features, plain_maker.make(0, d, none, frames).features);
    std::mt19937_64 e(seed), f(seed);
    EXPECT_EQ(held_maker.make(1, e, none, 1000).features, plain_maker.make(1, f, none, 1000).features);
  }
  EXPECT_GT(lengthened, 20);
  EXPECT_GT(both_lengthened, 20);
  sinc::TrainParams tp = sinc::train_params_default();
  tp.hold_end_seconds = -1;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
}

TEST(TrainingClips, MirroringAddsACopyOfEveryClipAndHoldsOutTheMirroredPairs) {
  std::vector<sinc::Clip> storage(2);
  storage[0].content = "kickLFront1Reps";
  storage[0].texts = {"kick with the left leg"};
  storage[1].content = "walk";
  storage[1].texts = {"walk"};
  for (auto& c : storage) c.motion = sinc::Motion(3, 20.0);
  std::vector<const sinc::Clip*> clips = {&storage[0], &storage[1]};
  std::vector<sinc::Clip> mirrored;
  const auto all = sinc::detail::with_mirrored(clips, true, mirrored);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[2]->content, "kickRFront1Reps");
  EXPECT_EQ(all[2]->texts[0], "kick with the right leg");
  EXPECT_EQ(sinc::detail::with_mirrored(clips, false, mirrored).size(), 2u);
  const std::vector<std::pair<std::string, std::string>> pairs = {{"kickLFront1Reps", "raise-up-right-hand"},
                                                                  {"walk", "rotateArmsBothBackward1Reps"}};
  const auto held_out = sinc::detail::with_mirrored_pairs(pairs, true);
  ASSERT_EQ(held_out.size(), 3u);  // the symmetric pair is its own mirror
  EXPECT_EQ(held_out[2], (std::pair<std::string, std::string>{"kickRFront1Reps", "raise-up-left-hand"}));
  EXPECT_EQ(sinc::detail::with_mirrored_pairs(pairs, false), pairs);
  // Mirrored clips are oversampled as their originals: a sided focus entry gets its mirror.
  EXPECT_EQ(sinc::detail::with_mirrored_focus({"kickLFront1Reps:100", "walk:8", "grabHighR", "grabHighL:3"}, true),
            (std::vector<std::string>{"kickLFront1Reps:100", "walk:8", "grabHighR", "grabHighL:3", "kickRFront1Reps:100"}));
  EXPECT_EQ(sinc::detail::with_mirrored_focus({"kickLFront1Reps:100"}, false), std::vector<std::string>{"kickLFront1Reps:100"});
}

namespace {
// One collated batch of the tiny clips (normalised with the model's statistics).
sinc::detail::Batch tiny_batch(const sinc::Model& model, const sinc::Dataset& data) {
  std::vector<const sinc::Clip*> clips;
  for (const auto& c : data.clips) clips.push_back(&c);
  sinc::detail::SampleSettings s;
  s.p_synthetic = 0.0;
  s.crop_from_start = true;
  sinc::Labeler labeler(tiny_vectors());
  sinc::detail::SampleMaker maker(clips, s, labeler);
  std::vector<sinc::detail::Sample> samples;
  std::mt19937_64 rng(3);
  for (int i = 0; i < maker.size(); ++i) samples.push_back(maker.make(i, rng, model.normalizer(), 30));
  return sinc::detail::collate(samples, *tiny_vectors(), torch::kCPU);
}

// A tiny model without dropout (deterministic forward passes), normalised on the tiny clips.
sinc::Model deterministic_model(uint64_t seed) {
  sinc::ModelConfig c = tiny_config();
  c.dropout = 0.0;
  sinc::Model model(c, tiny_vectors(), seed);
  std::vector<std::vector<float>> f;
  for (auto& clip : tiny_dataset().clips) f.push_back(sinc::motion_to_features(clip.motion));
  model.set_normalizer(sinc::Normalizer::fit(f));
  return model;
}

std::map<std::string, torch::Tensor> decoder_gradients(sinc::Model& model, const sinc::detail::Batch& batch,
                                                       const sinc::detail::LossSettings& settings) {
  auto& vae = *model.impl().vae;
  vae.train();
  vae.zero_grad();
  at::Generator gen = at::detail::createCPUGenerator(11);
  sinc::detail::compute_loss(vae, batch, gen, settings).total.backward();
  std::map<std::string, torch::Tensor> out;
  for (auto& p : vae.decoder->named_parameters()) out[p.key()] = p.value().grad().clone();
  return out;
}
}  // namespace

// text_recon "encoder": the text branch's reconstruction reaches the text encoder, never the
// decoder, so the decoder's gradient is exactly the motion branch's ("off").
TEST_F(ModelTest, TextObjectivesReachOnlyTheModulesTheyName) {
  sinc::Model model = deterministic_model(2);
  const auto batch = tiny_batch(model, tiny_dataset());
  sinc::detail::LossSettings encoder_only{sinc::detail::TextRecon::EncoderOnly, true};
  sinc::detail::LossSettings off{sinc::detail::TextRecon::Off, true};
  sinc::detail::LossSettings full{sinc::detail::TextRecon::Full, true};
  auto g_encoder = decoder_gradients(model, batch, encoder_only);
  auto g_off = decoder_gradients(model, batch, off);
  auto g_full = decoder_gradients(model, batch, full);
  double differs_from_full = 0;
  for (auto& [name, g] : g_off) {
    EXPECT_LT((g_encoder[name] - g).abs().max().item<float>(), 1e-6) << name;
    differs_from_full = std::max(differs_from_full, (g_full[name] - g).abs().max().item<double>());
  }
  EXPECT_GT(differs_from_full, 1e-4);  // the reference objective does train the decoder from text
  // The text encoder still learns in "encoder" mode and not at all in "off" mode.
  auto& vae = *model.impl().vae;
  vae.zero_grad();
  sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(11), encoder_only).total.backward();
  EXPECT_GT(vae.text_encoder->projection->weight.grad().abs().sum().item<float>(), 0.f);
  vae.zero_grad();
  sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(11), off).total.backward();
  auto g = vae.text_encoder->projection->weight.grad();
  EXPECT_TRUE(!g.defined() || g.abs().sum().item<float>() == 0.f);
  // The decoder's parameters are trainable again afterwards.
  for (auto& p : vae.decoder->parameters()) EXPECT_TRUE(p.requires_grad());
  // "latent": the text fits the motion means; neither the decoder nor the motion encoder hears it.
  sinc::detail::LossSettings latent{sinc::detail::TextRecon::Latent, true};
  auto g_latent = decoder_gradients(model, batch, latent);
  for (auto& [name, g] : g_off) EXPECT_LT((g_latent[name] - g).abs().max().item<float>(), 1e-6) << name;
  vae.zero_grad();
  auto out = sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(11), latent);
  EXPECT_GT(out.terms.text_latent, 0.0);
  EXPECT_EQ(out.terms.recons_text, 0.0);
  out.total.backward();
  EXPECT_GT(vae.text_encoder->projection->weight.grad().abs().sum().item<float>(), 0.f);
  vae.zero_grad();
  sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(11), off).total.backward();
  auto motion_off = vae.motion_encoder->embedding->weight.grad().clone();
  vae.zero_grad();
  sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(11), latent).total.backward();
  EXPECT_LT((vae.motion_encoder->embedding->weight.grad() - motion_off).abs().max().item<float>(), 1e-6);
}

// Hard-clip weighting (TrainParams::hard_clip_gamma) moves the loss's weight towards the clips
// fit worst: the weighted reconstruction is at least the plain one (weights rise with the
// error), a lone clip weighs 1 whatever gamma, and gamma 0 is the plain objective bit for bit.
TEST_F(ModelTest, HardClipWeightingShiftsTheLossTowardsTheWorstFitClips) {
  sinc::Model model = deterministic_model(4);
  const auto batch = tiny_batch(model, tiny_dataset());
  ASSERT_GE(batch.features.size(0), 2);
  const auto geometry = sinc::detail::geometry_make(model.normalizer(), 20.0, torch::kCPU);
  auto settings = [&](double gamma) {
    sinc::detail::LossSettings s{sinc::detail::TextRecon::Off, true};
    s.geometric_weight = 1.0;
    s.geometry = &geometry;
    s.hard_clip_gamma = gamma;
    return s;
  };
  auto& vae = *model.impl().vae;
  vae.eval();
  auto loss = [&](const sinc::detail::Batch& b, double gamma) {
    return sinc::detail::compute_loss(vae, b, at::detail::createCPUGenerator(5), settings(gamma)).terms;
  };
  const auto plain = loss(batch, 0.0), weighted = loss(batch, 1.0), steep = loss(batch, 3.0);
  EXPECT_GT(weighted.recons_motion, plain.recons_motion);
  EXPECT_GT(steep.recons_motion, weighted.recons_motion);
  EXPECT_NE(weighted.geometric, plain.geometric);
  sinc::detail::LossSettings reference{sinc::detail::TextRecon::Off, true};
  reference.geometric_weight = 1.0;
  reference.geometry = &geometry;
  EXPECT_EQ(plain.total, sinc::detail::compute_loss(vae, batch, at::detail::createCPUGenerator(5), reference).terms.total);
  sinc::detail::Batch one{batch.features.narrow(0, 0, 1), batch.valid.narrow(0, 0, 1), batch.words.narrow(0, 0, 1),
                          batch.word_valid.narrow(0, 0, 1), batch.contacts.narrow(0, 0, 1)};
  EXPECT_NEAR(loss(one, 2.0).recons_motion, loss(one, 0.0).recons_motion, 1e-6);
  EXPECT_NEAR(loss(one, 2.0).geometric, loss(one, 0.0).geometric, 1e-6);
  sinc::TrainParams bad = sinc::train_params_default();
  bad.hard_clip_gamma = -1;
  EXPECT_THROW(sinc::train_params_validate(bad), sinc::Error);
}

TEST_F(ModelTest, HardFrameWeightingShiftsEachClipsLossTowardsItsWorstFitFrames) {
  sinc::Model model = deterministic_model(4);
  const auto batch = tiny_batch(model, tiny_dataset());
  const auto geometry = sinc::detail::geometry_make(model.normalizer(), 20.0, torch::kCPU);
  auto& vae = *model.impl().vae;
  vae.eval();
  auto loss = [&](const sinc::detail::Batch& b, double clip_gamma, double frame_gamma) {
    sinc::detail::LossSettings s{sinc::detail::TextRecon::Off, true};
    s.geometric_weight = 1.0;
    s.geometry = &geometry;
    s.hard_clip_gamma = clip_gamma;
    s.hard_frame_gamma = frame_gamma;
    return sinc::detail::compute_loss(vae, b, at::detail::createCPUGenerator(5), s).terms;
  };
  // Frames far from the fit weigh more, so the weighted mean error rises with gamma, even for
  // one clip alone (where clip weights change nothing).
  sinc::detail::Batch one{batch.features.narrow(0, 0, 1), batch.valid.narrow(0, 0, 1), batch.words.narrow(0, 0, 1),
                          batch.word_valid.narrow(0, 0, 1), batch.contacts.narrow(0, 0, 1)};
  const auto plain = loss(one, 0, 0), weighted = loss(one, 0, 1), steep = loss(one, 0, 3);
  EXPECT_GT(weighted.recons_motion, plain.recons_motion);
  EXPECT_GT(steep.recons_motion, weighted.recons_motion);
  EXPECT_NE(weighted.geometric, plain.geometric);
  EXPECT_NEAR(loss(one, 2, 0).recons_motion, plain.recons_motion, 1e-6);
  // With both, the clip's and the frame's factors multiply (differs from either alone).
  const auto both = loss(batch, 1, 1);
  EXPECT_NE(both.recons_motion, loss(batch, 1, 0).recons_motion);
  EXPECT_NE(both.recons_motion, loss(batch, 0, 1).recons_motion);
  sinc::TrainParams bad = sinc::train_params_default();
  bad.hard_frame_gamma = 5;
  EXPECT_THROW(sinc::train_params_validate(bad), sinc::Error);
}

TEST_F(ModelTest, ContactOutputsAreTrainedAndDecoded) {
  sinc::Model model = fresh_model();
  ASSERT_EQ(model.config().contact_outputs, 4);
  const auto batch = tiny_batch(model, tiny_dataset());
  EXPECT_EQ(batch.contacts.size(2), sinc::kNumContacts);
  auto out = sinc::detail::compute_loss(*model.impl().vae, batch, at::detail::createCPUGenerator(1));
  EXPECT_GT(out.terms.contacts, 0.0);  // BCE of random logits
  std::vector<float> z(2 * 64, 0.1f);
  std::vector<std::vector<float>> contacts;
  auto motions = model.decode(z, 25, true, &contacts);
  ASSERT_EQ(contacts.size(), 2u);
  ASSERT_EQ(contacts[0].size(), 25u * sinc::kNumContacts);
  for (float p : contacts[0]) EXPECT_TRUE(p >= 0.f && p <= 1.f);
  // Foot lock is on by default and can be turned off; both are deterministic.
  auto params = params_for("walk forward");
  auto locked = flatten(model.generate(params));
  params.foot_lock = false;
  auto raw = flatten(model.generate(params));
  EXPECT_EQ(raw, flatten(model.generate(params)));
  EXPECT_EQ(locked.size(), raw.size());
  // A config text written before contact outputs existed means 0 (old checkpoints load).
  auto old = sinc::model_config_from_text("name old\nlatent_dim 64\n", "old");
  EXPECT_EQ(old.contact_outputs, 0);
  EXPECT_THROW(sinc::model_config_from_text("contact_outputs 3\n", "x"), sinc::Error);
}

TEST_F(ModelTest, TrainingOptionsAreChecked) {
  sinc::TrainParams tp = sinc::train_params_default();
  sinc::train_params_validate(tp);
  tp.text_recon = "decoder";
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  tp = sinc::train_params_default();
  tp.motion_latent = "median";
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  tp = sinc::train_params_default();
  tp.focus_repeat = 0;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
  // --contents naming no clip is an error that names the labels.
  tp = quick_train_params(temp_dir("contents"), 1);
  tp.train_contents = {"moonwalk"};
  try {
    sinc::train_model(tiny_dataset(), tiny_config(), tp, tiny_vectors());
    FAIL() << "no clip with the label";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("moonwalk"), std::string::npos) << e.what();
  }
}

TEST_F(ModelTest, HealthLinesGoToTheTrainingLog) {
  sinc::TrainParams tp = quick_train_params(temp_dir("health"), 1);
  tp.health_every_steps = 1;
  tp.text_recon = "encoder";
  tp.motion_latent = "mean";
  sinc::train_model(tiny_dataset(), tiny_config(), tp, tiny_vectors());
  std::ifstream log(tp.out_dir + "/train.jsonl");
  std::string line;
  int health = 0;
  bool config_names_options = false;
  while (std::getline(log, line)) {
    if (line.find("\"type\":\"config\"") != std::string::npos)
      config_names_options = line.find("\"text_recon\":\"encoder\"") != std::string::npos &&
                             line.find("\"motion_latent\":\"mean\"") != std::string::npos;
    if (line.find("\"type\":\"health\"") == std::string::npos) continue;
    ++health;
    EXPECT_NE(line.find("\"walk forward\":{\"thigh_swing_deg\":"), std::string::npos) << line;
    EXPECT_NE(line.find("\"cadence\":"), std::string::npos) << line;
    // With walk probes, their circle-bent crops' turn, real and reconstructed.
    if (line.find("\"reconstructed\":") != std::string::npos)
      EXPECT_NE(line.find("\"circle\":{\"real_turn_deg\":"), std::string::npos) << line;
  }
  EXPECT_TRUE(config_names_options);
  EXPECT_EQ(health, 2);  // 4 train clips at batch 2: two steps
}

TEST_F(ModelTest, TrainingLogLinesAreJsonEvenWithQuotesAndBackslashes) {
  sinc::TrainParams tp = quick_train_params(temp_dir("json log"), 1);
  const std::string odd = "wa\"lk\\ \t\u00e9";  // a quote, a backslash, a tab, non-ASCII
  tp.focus_contents = {odd};
  sinc::train_model(tiny_dataset(), tiny_config(), tp, tiny_vectors());
  std::ifstream log(tp.out_dir + "/train.jsonl");
  int lines = 0;
  bool config_seen = false;
  for (std::string line; std::getline(log, line); ++lines) {
    const auto j = nlohmann::json::parse(line);  // throws on a malformed line
    if (j["type"] == "config") {
      config_seen = true;
      EXPECT_EQ(j["focus_contents"][0].get<std::string>(), odd);
    }
  }
  EXPECT_TRUE(config_seen);
  EXPECT_GE(lines, 2);
}

// The geometric loss's forward kinematics agrees with the core's (sinc/kinematics.h), and the
// loss is zero for a perfect reconstruction and positive otherwise.
TEST_F(ModelTest, GeometricLossUsesTheCoresForwardKinematics) {
  sinc::Dataset data = tiny_dataset();
  const sinc::Motion& m = data.clips[0].motion;
  auto f = sinc::motion_to_features(m);
  auto features = torch::from_blob(f.data(), {1, m.frames(), sinc::kFeatureDim}, torch::kFloat32).clone();
  sinc::Normalizer identity;
  identity.mean.assign(sinc::kFeatureDim, 0.f);
  identity.std.assign(sinc::kFeatureDim, 1.f - sinc::Normalizer::kEps);  // scale exactly 1
  const auto g = sinc::detail::geometry_make(identity, 20.0, torch::kCPU);
  auto p = sinc::detail::local_joints(features, g);
  const auto fk = sinc::forward_kinematics(sinc::canonicalize(m));
  for (int t = 0; t < m.frames(); t += 7)
    for (int j = 0; j < 22; ++j) {
      const sinc::Vec3 want = fk[t * 22 + j] - fk[t * 22 + 0];
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[0][t][j][k].item<float>(), want[k], 1e-4) << "t " << t << " j " << j;
    }
  auto valid = torch::ones({1, m.frames()}, torch::kBool);
  auto contacts = torch::zeros({1, m.frames(), sinc::kNumContacts});
  EXPECT_NEAR(sinc::detail::geometric_loss(features, features, contacts, valid, g).item<float>(), 0.f, 1e-6);
  auto off = features.clone();
  off.narrow(-1, 3 + 6 * 4, 6).add_(0.3);  // the left knee's rotation
  const float all = sinc::detail::geometric_loss(off, features, contacts, valid, g).item<float>();
  EXPECT_GT(all, 1e-3);
  // Position weight 0 leaves the velocity and planted-foot terms (the moved knee moves the
  // planted feet): smaller, not zero; the position term scales linearly with its weight.
  contacts.fill_(1.0f);
  const float with_feet = sinc::detail::geometric_loss(off, features, contacts, valid, g).item<float>();
  auto weights = [](double position, double foot, double height = 0.0, double root_acceleration = 0.0) {
    return sinc::detail::GeometricWeights{position, foot, height, root_acceleration};
  };
  const float no_position = sinc::detail::geometric_loss(off, features, contacts, valid, g, weights(0.0, 0.1)).item<float>();
  EXPECT_GT(no_position, 0.f);
  EXPECT_LT(no_position, with_feet);
  EXPECT_NEAR(sinc::detail::geometric_loss(off, features, contacts, valid, g, weights(2.0, 0.1)).item<float>() - with_feet,
              with_feet - no_position, 1e-4);
  // So does the planted-foot term with its own weight (0.1 by default).
  const float no_feet = sinc::detail::geometric_loss(off, features, contacts, valid, g, weights(1.0, 0.0)).item<float>();
  const float feet_x10 = sinc::detail::geometric_loss(off, features, contacts, valid, g, weights(1.0, 1.0)).item<float>();
  EXPECT_LT(no_feet, with_feet);
  EXPECT_NEAR(feet_x10 - no_feet, 10.0 * (with_feet - no_feet), 1e-3);
  // A pelvis held 0.2 m too high over the whole clip (a squat that bends its knees but leaves its
  // feet in the air) costs nothing root-relative; the height term charges every joint 0.2 m.
  auto high = features.clone();
  high.narrow(-1, 0, 1).add_(0.2);
  contacts.fill_(0.0f);
  EXPECT_NEAR(sinc::detail::geometric_loss(high, features, contacts, valid, g).item<float>(), 0.f, 1e-5);
  EXPECT_NEAR(sinc::detail::geometric_loss(high, features, contacts, valid, g, weights(1.0, 0.1, 1.0)).item<float>(), 0.2f,
              1e-4);
  // The bent knee lowers the foot in the root's frame: the height term sees that too, as the
  // position term does, so off's cost rises with it.
  EXPECT_GT(sinc::detail::geometric_loss(off, features, contacts, valid, g, weights(1.0, 0.1, 1.0)).item<float>(), all);
  // The root-acceleration term: the pelvis that drops 0.1 m in one frame (mid-clip) and stays
  // there has a 2 m/s one-frame velocity spike, +-40 m/s^2 on two frames (and 0 elsewhere); a
  // constant 0.2 m offset accelerates as the real one does and costs nothing.
  const int64_t T = features.size(1);
  auto lurch = features.clone();
  lurch.narrow(1, T / 2, T - T / 2).narrow(-1, 0, 1).sub_(0.1);
  auto accel_cost = [&](const torch::Tensor& x) {
    return sinc::detail::geometric_loss(x, features, contacts, valid, g, weights(1.0, 0.1, 0.0, 1.0)).item<float>() -
           sinc::detail::geometric_loss(x, features, contacts, valid, g, weights(1.0, 0.1)).item<float>();
  };
  EXPECT_NEAR(accel_cost(high), 0.f, 1e-5);
  // Per-frame L1 over x, y, z (mean of 3) of 40 m/s^2 on 2 of T - 2 frames, at 0.01 per m/s^2.
  EXPECT_NEAR(accel_cost(lurch), 0.01f * (2.0f * 40.0f / 3.0f) / static_cast<float>(T - 2), 1e-4);
  // The root-path term: a root 1 cm per frame behind along x falls k cm behind by pair k; its
  // cost is the mean over the T - 1 pairs of that lag's L1 over x and y (mean of 2), and a pelvis
  // too high (no ground displacement) costs nothing on it.
  auto path_weights = weights(1.0, 0.1);
  path_weights.root_path = 1.0;
  auto path_cost = [&](const torch::Tensor& x) {
    return sinc::detail::geometric_loss(x, features, contacts, valid, g, path_weights).item<float>() -
           sinc::detail::geometric_loss(x, features, contacts, valid, g, weights(1.0, 0.1)).item<float>();
  };
  auto slow = features.clone();
  slow.narrow(-1, 1, 1).sub_(0.01);
  double want = 0;
  for (int64_t k = 1; k < T; ++k) want += 0.01 * static_cast<double>(k) / 2.0;
  EXPECT_NEAR(path_cost(slow), want / static_cast<double>(T - 1), 1e-3);
  EXPECT_NEAR(path_cost(high), 0.f, 1e-5);
}

// Heading-relative root velocity features turn back into the world-frame ones inside the loss,
// so the geometric terms see the same world motion in either frame.
TEST_F(ModelTest, GeometricLossTurnsHeadingFrameVelocityToTheWorld) {
  sinc::Dataset data = tiny_dataset();
  const sinc::Motion m = sinc::bent_onto_circle(data.clips[0].motion, 80.0);
  auto as_tensor = [&](std::vector<float> f) {
    return torch::from_blob(f.data(), {1, m.frames(), sinc::kFeatureDim}, torch::kFloat32).clone();
  };
  const auto world = as_tensor(sinc::motion_to_features(m));
  const auto heading = as_tensor(sinc::motion_to_features(m, sinc::RootVelocityFrame::Heading));
  sinc::Normalizer identity;
  identity.mean.assign(sinc::kFeatureDim, 0.f);
  identity.std.assign(sinc::kFeatureDim, 1.f - sinc::Normalizer::kEps);
  const auto gw = sinc::detail::geometry_make(identity, 20.0, torch::kCPU);
  const auto gh = sinc::detail::geometry_make(identity, 20.0, torch::kCPU, sinc::RootVelocityFrame::Heading);
  EXPECT_GT((heading.narrow(-1, 1, 2) - world.narrow(-1, 1, 2)).abs().max().item<float>(), 0.01f);
  EXPECT_LT((sinc::detail::root_ground_displacement(heading, gh) - world.narrow(-1, 1, 2)).abs().max().item<float>(),
            1e-5f);
  auto valid = torch::ones({1, m.frames()}, torch::kBool);
  auto contacts = torch::zeros({1, m.frames(), sinc::kNumContacts});  // the foot term charges speed, not error
  auto off = [](torch::Tensor f) {
    f.narrow(-1, 1, 1).add_(0.02);  // the root drifting 0.4 m/s along one axis
    return f;
  };
  EXPECT_NEAR(sinc::detail::geometric_loss(heading, heading, contacts, valid, gh).item<float>(), 0.f, 1e-6);
  EXPECT_GT(sinc::detail::geometric_loss(off(heading.clone()), heading, contacts, valid, gh).item<float>(), 1e-3f);
  // The same bent knee costs the same in either frame (the loss sees one world motion).
  auto bent_knee = [](torch::Tensor f) {
    f.narrow(-1, 3 + 6 * 4, 6).add_(0.3);
    return f;
  };
  contacts.fill_(1.0f);  // the planted-foot term too: world foot speeds
  EXPECT_NEAR(sinc::detail::geometric_loss(bent_knee(heading.clone()), heading, contacts, valid, gh).item<float>(),
              sinc::detail::geometric_loss(bent_knee(world.clone()), world, contacts, valid, gw).item<float>(), 1e-5);
}

// Un-normalised heading-frame features of a motion [1,T,D], and the geometry of an identity
// normaliser at 20 fps: geometric_loss then reads the features as they are.
torch::Tensor heading_features(const sinc::Motion& m) {
  std::vector<float> f = sinc::motion_to_features(m, sinc::RootVelocityFrame::Heading);
  return torch::from_blob(f.data(), {1, m.frames(), sinc::kFeatureDim}, torch::kFloat32).clone();
}
sinc::detail::Geometry identity_heading_geometry() {
  sinc::Normalizer identity;
  identity.mean.assign(sinc::kFeatureDim, 0.f);
  identity.std.assign(sinc::kFeatureDim, 1.f - sinc::Normalizer::kEps);
  return sinc::detail::geometry_make(identity, 20.0, torch::kCPU, sinc::RootVelocityFrame::Heading);
}
// geometric_loss of `pred` against `real` (heading features [1,T,D]) with these weights: every
// frame valid, no foot in contact, the identity normaliser.
double heading_geometric_loss(const torch::Tensor& pred, const torch::Tensor& real,
                              const sinc::detail::GeometricWeights& w) {
  const int64_t T = real.size(1);
  return sinc::detail::geometric_loss(pred, real, torch::zeros({1, T, sinc::kNumContacts}),
                                      torch::ones({1, T}, torch::kBool), identity_heading_geometry(), w)
      .item<double>();
}

// The root-heading term costs the angle between the decoded and the real forward axes: a
// circle decoded straight pays its turn in radians (the 6D channels alone barely tell).
TEST_F(ModelTest, GeometricRootHeadingTermChargesATurnNotMade) {
  sinc::Dataset data = tiny_dataset();
  const sinc::Motion circle = sinc::bent_onto_circle(data.clips[0].motion, 80.0);  // the walking clip
  const auto turning = heading_features(circle), straight = heading_features(data.clips[0].motion);
  sinc::detail::GeometricWeights without, with;
  with.root_heading = 1.0;
  auto loss = [&](const sinc::detail::GeometricWeights& w, const torch::Tensor& pred) {
    return heading_geometric_loss(pred, turning, w);
  };
  EXPECT_NEAR(loss(with, turning), 0.0, 1e-6);
  // 80 deg/s over the clip: the mean heading error of the straight walk, in radians.
  const double T = circle.frames() / 20.0;
  const double mean_turn = 0.5 * 80.0 * M_PI / 180.0 * (circle.frames() - 1) / 20.0;
  const double added = loss(with, straight) - loss(without, straight);
  EXPECT_NEAR(added, mean_turn, 0.1 * mean_turn) << T;
}

// The root-tilt term costs the angle between the decoded and the real pelvis' up axes: a pelvis
// decoded upright where the real one tilts 30 deg forward pays 30 deg in radians per frame.
TEST_F(ModelTest, GeometricRootTiltTermChargesATiltNotMade) {
  sinc::Dataset data = tiny_dataset();
  const sinc::Motion& upright = data.clips[0].motion;
  sinc::Motion tilted = upright;
  const double tilt = 30.0 * M_PI / 180.0;
  for (int t = 0; t < tilted.frames(); ++t)  // about the world's X axis: up moves off +Z, heading kept
    tilted.set_rotation(t, 0, sinc::axis_rotation('X', tilt) * upright.rotation(t, 0));
  const auto real = heading_features(tilted), decoded = heading_features(upright);
  sinc::detail::GeometricWeights without, with;
  with.root_tilt = 1.0;
  auto loss = [&](const sinc::detail::GeometricWeights& w, const torch::Tensor& pred) {
    return heading_geometric_loss(pred, real, w);
  };
  EXPECT_NEAR(loss(with, real), 0.0, 1e-5);
  EXPECT_NEAR(loss(with, decoded) - loss(without, decoded), tilt, 0.05 * tilt);
  EXPECT_DOUBLE_EQ(sinc::TrainParams().geometric_root_tilt_weight, 0.0);  // off unless asked
}

// The velocity term's weight scales what a limb moving at the wrong speed costs: a knee that
// flicks for one frame (a kick made too slow, seen the other way round) pays in proportion.
TEST_F(ModelTest, GeometricVelocityWeightScalesTheVelocityTerm) {
  sinc::Dataset data = tiny_dataset();
  const sinc::Motion& m = data.clips[0].motion;
  const auto real = heading_features(m);
  auto flicked = real.clone();
  flicked.select(1, m.frames() / 2).narrow(-1, 3 + 6 * 4, 6).add_(0.5);  // one frame's knee
  auto loss = [&](double velocity_weight) {
    sinc::detail::GeometricWeights w;
    w.velocity = velocity_weight;
    return heading_geometric_loss(flicked, real, w);
  };
  const double base = loss(0.0), default_cost = loss(0.1) - base, tripled = loss(0.3) - base;
  EXPECT_GT(default_cost, 1e-4);
  EXPECT_NEAR(tripled, 3.0 * default_cost, 1e-3 * tripled);
  EXPECT_DOUBLE_EQ(sinc::TrainParams().geometric_velocity_weight, 0.1);  // the objective so far
}

// --- latent diffusion prior ---

sinc::PriorTrainParams tiny_prior_params() {
  sinc::PriorTrainParams p;
  p.hidden = 64;
  p.blocks = 2;
  p.passes = 16;
  p.steps = 600;
  p.batch_size = 64;
  p.learning_rate = 3e-3;
  p.p_synthetic = 0.0;                          // each train clip is one latent
  p.min_crop_seconds = p.max_crop_seconds = 2.0;  // whole clips
  p.sample_steps = 16;
  return p;
}

TEST_F(ModelTest, PriorSamplesLandOnTheLatentsOfTheirText) {
  // Four clips, four texts: the pool holds four latents. A sample for a text must lie nearer
  // to that text's clip latent than to any other clip's (the Gaussian of an untrained text
  // encoder says nothing of the sort: only the prior's training can).
  sinc::Dataset data = tiny_dataset();
  sinc::Model model = fresh_model(4);
  sinc::train_latent_prior(model, data, tiny_prior_params());
  ASSERT_TRUE(model.has_latent_prior());
  EXPECT_EQ(model.config().sample_temperature, 1.0);
  const int64_t d = model.config().latent_dim;
  std::vector<sinc::Motion> clips;
  for (int i = 0; i < 4; ++i) clips.push_back(data.clips[i].motion);
  const std::vector<float> targets = model.encode_motion_mean(clips);
  int right = 0, total = 0;
  for (int i = 0; i < 4; ++i) {
    const std::vector<float> z = model.sample_latents(data.clips[i].texts[0], 40, 8, 11, false);
    for (int s = 0; s < 8; ++s) {
      int best = -1;
      double best_d = 1e30;
      for (int j = 0; j < 4; ++j) {
        double dist = 0;
        for (int64_t k = 0; k < d; ++k) dist += std::pow(z[s * d + k] - targets[j * d + k], 2);
        if (dist < best_d) { best_d = dist; best = j; }
      }
      right += best == i;
      ++total;
    }
  }
  EXPECT_GE(right, total * 7 / 8) << right << " of " << total;

  // Generation samples through the Eigen copy of the prior: the same DDIM pass as the LibTorch
  // reference, for 1 and 8 steps and with guidance, and remade after the weights change.
  auto& prior = *model.impl().prior;
  torch::NoGradGuard no_grad;
  auto noise = torch::randn({3, d}, at::detail::createCPUGenerator(5));
  auto text = torch::randn({3, 2 * d}, at::detail::createCPUGenerator(6));
  auto length = sinc::detail::prior_length_feature(40, model.config().fps, 3);
  for (const auto& [steps, guidance] : std::vector<std::pair<int, double>>{{1, 2.0}, {8, 2.0}, {8, 0.0}}) {
    auto reference = prior.sample(noise, text, length, steps, guidance);
    auto fast = prior.sample_fast(noise, text, length, steps, guidance);
    EXPECT_LT((reference - fast).abs().max().item<float>(), 1e-3) << steps << " steps";
    EXPECT_GT(reference.abs().max().item<float>(), 0.1f);
  }
  prior.output->bias.add_(0.5);
  auto reference = prior.sample(noise, text, length, 8, 2.0);
  EXPECT_LT((reference - prior.sample_fast(noise, text, length, 8, 2.0)).abs().max().item<float>(), 1e-3);
  EXPECT_THROW(prior.sample_fast(noise, text, length, 0, 2.0), sinc::Error);
}

TEST_F(ModelTest, PriorIsSavedSeededAndDroppedForVaeTraining) {
  sinc::Dataset data = tiny_dataset();
  sinc::Model model = fresh_model(5);
  const std::string vae_only = sinc::model_config_to_text(model.config());
  const int64_t vae_parameters = model.parameter_count();
  sinc::PriorTrainParams pp = tiny_prior_params();
  pp.steps = 20;
  sinc::train_latent_prior(model, data, pp);
  EXPECT_GT(model.parameter_count(), vae_parameters);
  EXPECT_NE(sinc::model_config_to_text(model.config()).find("prior_hidden 64"), std::string::npos);
  const std::string dir = temp_dir("prior");
  model.save(dir + "/m.sinc");
  sinc::Model loaded = sinc::Model::load(dir + "/m.sinc", tiny_vectors());
  ASSERT_TRUE(loaded.has_latent_prior());
  auto p = params_for("wave with the right hand", 2.0, 3);
  EXPECT_EQ(flatten(model.generate(p)), flatten(loaded.generate(p)));  // same file, same seed, same motion
  auto q = p;
  q.seed = 1;
  EXPECT_NE(flatten(model.generate(p)), flatten(model.generate(q)));
  auto m = p;
  m.mean = true;
  auto means = model.generate(m);
  EXPECT_EQ(flatten({means[0]}), flatten({means[2]}));
  // Training the VAE again starts from its weights without the prior (it fits the old VAE).
  sinc::TrainParams tp = quick_train_params(temp_dir("prior-init"), 1);
  tp.init_from = dir + "/m.sinc";
  sinc::Model retrained = sinc::train_model(data, tiny_config(), tp, tiny_vectors());
  EXPECT_FALSE(retrained.has_latent_prior());
  EXPECT_EQ(sinc::model_config_to_text(retrained.config()), vae_only);
  loaded.drop_latent_prior();
  EXPECT_EQ(loaded.parameter_count(), vae_parameters);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(tp.out_dir);
}

TEST_F(ModelTest, UnknownTextIsAnErrorUnlessAllowed) {
  sinc::Model model = fresh_model();
  EXPECT_EQ(model.unknown_words("walk qqq forward qqq"), std::vector<std::string>({"qqq"}));
  auto p = params_for("qqq zzz", 1.0, 1);
  try {
    model.generate(p);
    FAIL() << "no known word must be an error";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no word is known to the model (qqq, zzz)"), std::string::npos) << e.what();
  }
  p.allow_unknown = true;
  EXPECT_EQ(model.generate(p).size(), 1u);
  EXPECT_EQ(model.generate(params_for("walk qqq", 1.0, 1)).size(), 1u);  // partly known: fine
}
