// Data-parallel training (sinc/parallel.h) over c10d/Gloo on loopback, ranks as threads of this
// process: N ranks with batch B follow one process with batch N x B (same data, same noise),
// a run resumes with another rank count, and bad setups fail with errors naming them.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <ATen/Parallel.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "sinc/error.h"
#include "model/model_impl.h"
#include "sinc/model.h"
#include "test_support.h"
#include "tiny_model.h"

namespace {
using namespace sinc_test_tiny;

// A fresh folder per test (sinc_test::scratch_dir: per process).
std::string temp_dir(const std::string& name) { return sinc_test::scratch_dir("parallel_" + name).string(); }

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

// Eight train clips (the tiny ones and four more), so a global batch of four has two steps an epoch.
sinc::Dataset eight_clips() {
  sinc::Dataset d = tiny_dataset();
  d.clips.push_back(synthetic_clip("walk-fast", "walk forward", 4, 1.6, true));
  d.clips.push_back(synthetic_clip("wave-left", "wave with the left hand", 16, 2.2, false));
  d.clips.push_back(synthetic_clip("raise-right", "raise the right arm", 17, 0.7, false));
  d.clips.push_back(synthetic_clip("kick-left", "kick with the left leg", 4, 1.2, false));
  return d;
}

// The objective with every batch-wide statistic in play: geometric terms, hard clip and frame
// weights, synthetic pairs, dropout (the tiny config's 0.1) and posterior noise.
sinc::TrainParams params_for(const std::string& out, const std::string& init, int batch, int epochs) {
  sinc::TrainParams tp = quick_train_params(out, epochs);
  tp.batch_size = batch;
  tp.init_from = init;
  tp.geometric_weight = 0.25;
  tp.hard_clip_gamma = 1;
  tp.hard_frame_gamma = 1;
  tp.checkpoint_minutes = 0;
  tp.log_every_steps = 1;
  return tp;
}

// The same starting weights for every run (a fresh model's initialisation draws from the global
// generator, which threads would share).
std::string starting_checkpoint(const std::string& dir) {
  sinc::Model m(tiny_config(), tiny_vectors(), 3);
  const sinc::Dataset d = eight_clips();
  std::vector<std::vector<float>> f;
  for (auto& c : d.clips) f.push_back(sinc::motion_to_features(c.motion));
  m.set_normalizer(sinc::Normalizer::fit(f));
  m.save(dir + "/init.sinc");
  return dir + "/init.sinc";
}

// Runs `world` ranks as threads; returns each rank's model (or rethrows the first rank's error).
std::vector<sinc::Model> train_ranks(int world, const std::function<sinc::TrainParams(int)>& params_of_rank,
                                     std::vector<std::string>* errors = nullptr,
                                     const sinc::Dataset& data = eight_clips()) {
  const int port = free_port();
  std::vector<std::unique_ptr<sinc::Model>> models(world);
  std::vector<std::string> failures(world);
  std::vector<std::thread> threads;
  for (int r = 0; r < world; ++r)
    threads.emplace_back([&, r] {
      at::set_num_threads(1);
      sinc::TrainParams tp = params_of_rank(r);
      tp.parallel.world_size = world;
      tp.parallel.rank = r;
      tp.parallel.master_port = port;
      if (tp.parallel.timeout_s == sinc::ParallelParams().timeout_s) tp.parallel.timeout_s = 30;
      try {
        models[r] = std::make_unique<sinc::Model>(sinc::train_model(data, tiny_config(), tp, tiny_vectors()));
      } catch (const std::exception& e) {
        failures[r] = e.what();
      }
    });
  for (auto& t : threads) t.join();
  if (errors) *errors = failures;
  std::vector<sinc::Model> out;
  for (int r = 0; r < world; ++r) {
    if (!failures[r].empty()) {
      if (errors) return {};
      throw sinc::Error("rank " + std::to_string(r) + ": " + failures[r]);
    }
    out.push_back(std::move(*models[r]));
  }
  return out;
}

// Largest relative difference ||a - b|| / ||a|| over the models' tensors, and its name. The key
// bias (the middle third of an attention's in_proj_bias) is left out: softmax ignores a constant
// added to every key's score, so its gradient is zero in exact arithmetic, and AdamW turns the
// round-off it gets into steps of full size (it random-walks in any two runs that round
// differently, one process or several).
std::pair<double, std::string> largest_difference(const sinc::Model& a, const sinc::Model& b) {
  auto pa = a.impl().vae->named_parameters(), pb = b.impl().vae->named_parameters();
  std::pair<double, std::string> worst{0.0, ""};
  for (auto& p : pa) {
    torch::Tensor x = p.value().detach(), y = pb[p.key()].detach();
    if (p.key().size() >= 12 && p.key().compare(p.key().size() - 12, 12, "in_proj_bias") == 0) {
      const int64_t d = x.size(0) / 3;
      x = torch::cat({x.narrow(0, 0, d), x.narrow(0, 2 * d, d)});
      y = torch::cat({y.narrow(0, 0, d), y.narrow(0, 2 * d, d)});
    }
    const double scale = std::max(1e-12, x.norm().item<double>());
    const double diff = (x - y).norm().item<double>() / scale;
    if (diff > worst.first) worst = {diff, p.key()};
  }
  return worst;
}

class ParallelTest : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }
};

TEST_F(ParallelTest, TwoRanksFollowOneProcessWithTheDoubledBatch) {
  const std::string dir = temp_dir("equivalence");
  const std::string init = starting_checkpoint(dir);
  sinc::Model single = sinc::train_model(eight_clips(), tiny_config(), params_for(dir + "/one", init, 4, 3),
                                         tiny_vectors());
  auto ranks = train_ranks(2, [&](int r) { return params_for(dir + "/two-" + std::to_string(r), init, 2, 3); });
  const auto [difference, name] = largest_difference(single, ranks[0]);
  EXPECT_LT(difference, 1e-5) << name;
  EXPECT_EQ(largest_difference(ranks[0], ranks[1]).first, 0.0);  // the ranks hold the same weights
  // Training moved the weights far more than the ranks differ from the one process.
  EXPECT_GT(largest_difference(sinc::Model::load(init, tiny_vectors()), single).first, 1e-3);
  // Rank 0 writes; the other rank writes nothing.
  EXPECT_TRUE(std::filesystem::exists(dir + "/two-0/model.sinc"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/two-1/model.sinc"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/two-1/train.jsonl"));
}

TEST_F(ParallelTest, ABatchSplitUnevenlyStillFollowsOneProcess) {
  // Seven clips in global batches of four: the second batch of three splits 2 + 1, and its
  // means are still the whole batch's.
  const std::string dir = temp_dir("uneven");
  const std::string init = starting_checkpoint(dir);
  sinc::Dataset seven = eight_clips();
  seven.clips.pop_back();
  sinc::Model single = sinc::train_model(seven, tiny_config(), params_for(dir + "/one", init, 4, 2), tiny_vectors());
  auto ranks = train_ranks(2, [&](int r) { return params_for(dir + "/two-" + std::to_string(r), init, 2, 2); },
                           nullptr, seven);
  EXPECT_LT(largest_difference(single, ranks[0]).first, 1e-5);
}

TEST_F(ParallelTest, PriorTrainingOnTwoRanksFollowsOneProcess) {
  const std::string dir = temp_dir("prior");
  const std::string vae = starting_checkpoint(dir);
  const sinc::Dataset data = eight_clips();
  auto prior_params = [](int batch) {
    sinc::PriorTrainParams p;
    p.hidden = 32;
    p.blocks = 1;
    p.passes = 2;
    p.steps = 15;
    p.batch_size = batch;
    return p;
  };
  auto prior_weights = [](const sinc::Model& m) {
    std::vector<torch::Tensor> out;
    for (const auto& t : m.impl().prior->parameters()) out.push_back(t.detach().clone());
    return out;
  };
  sinc::Model single = sinc::Model::load(vae, tiny_vectors());
  sinc::train_latent_prior(single, data, prior_params(8));
  const int port = free_port();
  std::vector<std::vector<torch::Tensor>> ranks(2);
  std::vector<std::string> failures(2);
  std::vector<std::thread> threads;
  for (int r = 0; r < 2; ++r)
    threads.emplace_back([&, r] {
      at::set_num_threads(1);
      try {
        sinc::Model m = sinc::Model::load(vae, tiny_vectors());
        sinc::PriorTrainParams p = prior_params(4);
        p.parallel.world_size = 2;
        p.parallel.rank = r;
        p.parallel.master_port = port;
        p.parallel.timeout_s = 30;
        sinc::train_latent_prior(m, data, p);
        ranks[r] = prior_weights(m);
      } catch (const std::exception& e) {
        failures[r] = e.what();
      }
    });
  for (auto& t : threads) t.join();
  ASSERT_EQ(failures, std::vector<std::string>(2)) << failures[0] << " | " << failures[1];
  const auto one = prior_weights(single);
  ASSERT_EQ(one.size(), ranks[0].size());
  for (size_t i = 0; i < one.size(); ++i) {
    const double scale = std::max(1e-12, one[i].norm().item<double>());
    EXPECT_LT((one[i] - ranks[0][i]).norm().item<double>() / scale, 1e-5) << "prior tensor " << i;
    EXPECT_TRUE(torch::equal(ranks[0][i], ranks[1][i])) << "prior tensor " << i;
  }
}

TEST_F(ParallelTest, ResumesWithAnotherNumberOfRanks) {
  // Two epochs on two ranks, then two more on one process with the same global batch: the same
  // weights as four epochs on one process.
  const std::string dir = temp_dir("resume");
  const std::string init = starting_checkpoint(dir);
  sinc::Model straight = sinc::train_model(eight_clips(), tiny_config(), params_for(dir + "/one", init, 4, 4),
                                           tiny_vectors());
  train_ranks(2, [&](int r) { return params_for(dir + (r == 0 ? "/run" : "/other"), init, 2, 2); });
  sinc::TrainParams more = params_for(dir + "/run", init, 4, 4);
  more.resume = true;
  sinc::Model resumed = sinc::train_model(eight_clips(), tiny_config(), more, tiny_vectors());
  EXPECT_LT(largest_difference(straight, resumed).first, 1e-5);
}

TEST_F(ParallelTest, RanksStartedDifferentlyFailNamingWhatDiffers) {
  const std::string dir = temp_dir("mismatch");
  const std::string init = starting_checkpoint(dir);
  std::vector<std::string> errors;
  train_ranks(2, [&](int r) { return params_for(dir + "/r" + std::to_string(r), init, 2 + r, 1); }, &errors);
  for (const auto& e : errors) EXPECT_NE(e.find("different training flags"), std::string::npos) << e;
  sinc::Model other(tiny_config(), tiny_vectors(), 4);
  other.set_normalizer(sinc::Model::load(init, tiny_vectors()).normalizer());
  other.save(dir + "/other.sinc");
  train_ranks(2, [&](int r) {
    return params_for(dir + "/s" + std::to_string(r), r == 1 ? dir + "/other.sinc" : init, 2, 1);
  }, &errors);
  for (const auto& e : errors) EXPECT_NE(e.find("different starting weights"), std::string::npos) << e;
}

TEST_F(ParallelTest, AFreshModelStartsFromRankZerosWeights) {
  // Ranks as threads draw their initial weights from one shared generator, in any order: the
  // broadcast still gives every rank rank 0's.
  const std::string dir = temp_dir("fresh");
  auto ranks = train_ranks(2, [&](int r) { return params_for(dir + "/r" + std::to_string(r), "", 2, 1); });
  EXPECT_EQ(largest_difference(ranks[0], ranks[1]).first, 0.0);
}

TEST_F(ParallelTest, BadSetupsFailClearlyAndQuickly) {
  sinc::TrainParams tp = quick_train_params(temp_dir("bad"), 1);
  tp.parallel.world_size = 2;
  tp.parallel.rank = 2;
  try {
    sinc::train_model(eight_clips(), tiny_config(), tp, tiny_vectors());
    ADD_FAILURE() << "RANK >= WORLD_SIZE accepted";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("RANK"), std::string::npos) << e.what();
  }
  // A rank whose rank 0 never comes: the rendezvous gives up after the timeout, naming the address.
  tp.parallel.rank = 1;
  tp.parallel.master_port = free_port();
  tp.parallel.timeout_s = 2;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    sinc::train_model(eight_clips(), tiny_config(), tp, tiny_vectors());
    ADD_FAILURE() << "no rank 0, yet training started";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("did not meet at 127.0.0.1:" + std::to_string(tp.parallel.master_port)),
              std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  tp.parallel.master_port = 0;
  EXPECT_THROW(sinc::train_params_validate(tp), sinc::Error);
}

}  // namespace
