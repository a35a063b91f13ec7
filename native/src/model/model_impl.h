// Private LibTorch modules of the SINC/TEMOS VAE (one .cpp per part) and Model::Impl.
// Tensors are batch-first: [batch, time, d]. Padding masks are bool, true = valid.
#pragma once
#include <torch/torch.h>

#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "sinc/model.h"

namespace sinc {
namespace detail {

// --- positional_encoding.cpp ---
// Sinusoidal encoding [length, dim] (Vaswani et al.; TEMOS PositionalEncoding).
torch::Tensor sinusoidal_encoding(int64_t length, int64_t dim);

// --- transposed_weights.cpp ---
// Inference copies of weights as [in, out]: OpenBLAS computes x W^T with W [out, in] by packing
// W at every call, 5x slower than x W_t for a few rows (the prior's 2 rows: 0.36 vs 0.07 ms for
// 384 -> 768; the text encoder's ~8 tokens). Only modules run on a few rows use them (the
// decoder's 100-frame products are faster the plain way). Each copy remembers the version of
// the weight it was made from, so an in-place update (optimiser step, loading) makes it stale.
struct TransposedWeight {
  torch::Tensor weight_t;
  int64_t version = -1;
};
using TransposedWeights = std::map<const c10::TensorImpl*, TransposedWeight>;
// (Re)makes the copies of every Linear weight and attention in-projection of `module` whose
// weight changed since; a no-op in training or with grad mode on (the copies carry no gradient).
void refresh_transposed(const torch::nn::Module& module, TransposedWeights& t);
// x W^T + b, through the transposed copy when `t` holds an up-to-date one for `weight`.
torch::Tensor linear_t(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias,
                       const TransposedWeights& t);
torch::Tensor linear_with(const torch::nn::Linear& l, const torch::Tensor& x, const TransposedWeights& t);
extern const TransposedWeights kNoTransposedWeights;

// --- transformer.cpp ---
// Multi-head attention with PyTorch's parameter layout (in_proj = [Wq; Wk; Wv]).
struct AttentionImpl : torch::nn::Module {
  AttentionImpl(int64_t dim, int64_t heads, double dropout);
  // query [B,Tq,d], memory [B,Tk,d], key_valid [B,Tk] (undefined = all valid) -> [B,Tq,d].
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& memory,
                        const torch::Tensor& key_valid, const TransposedWeights& t = kNoTransposedWeights);
  // Exact shortcut for a single memory token: softmax over one key is 1, so every query gets
  // out_proj(v(memory)). memory [B,d] -> [B,1,d] in eval mode (broadcasts over frames),
  // [B,frames,d] in training (attention dropout differs per frame).
  torch::Tensor single_key(const torch::Tensor& memory, int64_t frames);
  int64_t dim, heads;
  double dropout;
  torch::Tensor in_proj_weight, in_proj_bias;
  torch::nn::Linear out_proj{nullptr};
};
TORCH_MODULE(Attention);

// Post-LN encoder layer with GELU (nn.TransformerEncoderLayer, norm_first=False).
struct EncoderLayerImpl : torch::nn::Module {
  EncoderLayerImpl(int64_t dim, int64_t heads, int64_t ff, double dropout);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& valid,
                        const TransposedWeights& t = kNoTransposedWeights);
  Attention self_attn{nullptr};
  torch::nn::Linear linear1{nullptr}, linear2{nullptr};
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};
  double dropout;
};
TORCH_MODULE(EncoderLayer);

// Post-LN decoder layer with GELU (nn.TransformerDecoderLayer) over the latent's memory tokens.
struct DecoderLayerImpl : torch::nn::Module {
  DecoderLayerImpl(int64_t dim, int64_t heads, int64_t ff, double dropout);
  // x [B,T,d], valid [B,T], memory [B,K,d]; fast = single-key cross-attention shortcut (K = 1).
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& valid, const torch::Tensor& memory,
                        bool fast);
  // The self-attention block alone: norm1(x + SA(x)).
  torch::Tensor self_block(const torch::Tensor& x, const torch::Tensor& valid);
  // Everything after the self-attention block.
  torch::Tensor rest(torch::Tensor x, const torch::Tensor& memory, bool fast);
  Attention self_attn{nullptr}, cross_attn{nullptr};
  torch::nn::Linear linear1{nullptr}, linear2{nullptr};
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr}, norm3{nullptr};
  double dropout;
};
TORCH_MODULE(DecoderLayer);

// A Gaussian over z: mu and logvar, [B,d] each.
struct Distribution {
  torch::Tensor mu, logvar;
};

// The shared tail of both encoders: [mu token, logvar token, x] (+ sinusoidal encoding and
// dropout when `positional`), encoder layers under the padding mask; outputs 0, 1 = mu, logvar.
Distribution encode_distribution(torch::Tensor x, const torch::Tensor& valid, const torch::Tensor& mu_token,
                                 const torch::Tensor& logvar_token, torch::nn::ModuleList& layers,
                                 bool positional, double dropout, bool training,
                                 const TransposedWeights& t = kNoTransposedWeights);

// --- text_encoder.cpp ---
// Frozen word vectors -> Linear(100 -> d) -> [mu token, logvar token, words] -> encoder.
struct TextEncoderImpl : torch::nn::Module {
  TextEncoderImpl(const ModelConfig& c);
  // words [B,L,100] (frozen vectors), valid [B,L]; rows with no valid word use <unk>.
  Distribution forward(const torch::Tensor& words, const torch::Tensor& valid);
  torch::nn::Linear projection{nullptr};
  torch::Tensor mu_token, logvar_token, unk_token;
  torch::nn::ModuleList layers{nullptr};
  bool positional_encoding;
  double dropout;
  TransposedWeights transposed;  // refreshed by forward() at inference (a few tokens a text)
};
TORCH_MODULE(TextEncoder);

// --- motion_encoder.cpp ---
struct MotionEncoderImpl : torch::nn::Module {
  MotionEncoderImpl(const ModelConfig& c);
  // features [B,T,135] normalised, valid [B,T].
  Distribution forward(const torch::Tensor& features, const torch::Tensor& valid);
  torch::nn::Linear embedding{nullptr};
  torch::Tensor mu_token, logvar_token;
  torch::nn::ModuleList layers{nullptr};
  double dropout;
};
TORCH_MODULE(MotionEncoder);

// --- decoder.cpp ---
struct MotionDecoderImpl : torch::nn::Module {
  MotionDecoderImpl(const ModelConfig& c);
  // z [B,d], valid [B,T] -> [B,T,135 + contact_outputs]: features, then contact logits;
  // padded frames 0. Reference path (training).
  torch::Tensor forward(const torch::Tensor& z, const torch::Tensor& valid, bool fast = true);
  // Inference, all samples the same length, eval mode: first self-attention block cached per
  // length (it sees only positional encodings) plus, with one memory token, the single-key
  // cross-attention.
  torch::Tensor forward_cached(const torch::Tensor& z, int64_t frames);
  // z [B,d] -> memory [B,K,d]: z itself for K = 1, z + memory_maps(z) split in K tokens else.
  torch::Tensor memory_of(const torch::Tensor& z);
  torch::nn::ModuleList layers{nullptr};
  torch::nn::Linear final_layer{nullptr};
  torch::nn::Linear memory_maps{nullptr};  // only with memory_tokens > 1
  int64_t memory_tokens = 1;
  int64_t dim;
  double dropout;
  std::mutex cache_mutex;
  std::map<int64_t, torch::Tensor> first_block_cache;  // length -> [T,d]
  void clear_cache();
};
TORCH_MODULE(MotionDecoder);

// --- latent_prior.cpp ---
constexpr int kPriorDiffusionSteps = 1000;
constexpr double kPriorLengthSeconds = 10.0;  // length condition = seconds / 10
constexpr float kPriorX0Clamp = 8.0f;  // standardised latents: |x0| beyond this is divergence
// Cumulative signal fraction alpha_bar[k] of the cosine schedule, k = 0..kPriorDiffusionSteps-1.
std::vector<double> prior_alpha_bar();
// The (k, k_prev) diffusion steps of a DDIM pass in `steps` steps; k_prev = -1 at the last one.
std::vector<std::pair<int, int>> ddim_schedule(int steps);
// [rows,1] length condition of a motion `frames` long.
torch::Tensor prior_length_feature(int frames, double fps, int64_t rows);

// Residual MLP block with adaptive layer norm (scale/shift from the condition embedding).
struct PriorBlockImpl : torch::nn::Module {
  explicit PriorBlockImpl(int64_t hidden);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& condition_activation,
                        const TransposedWeights& transposed);
  torch::nn::LayerNorm norm{nullptr};
  torch::nn::Linear modulation{nullptr}, fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(PriorBlock);

struct LatentPriorImpl;
struct BatchReduce;  // losses below
// --- prior_sampler.cpp ---
// The DDIM loop of LatentPriorImpl::sample on plain Eigen copies of the weights: at 2 rows a
// step each of its ~50 tensor ops costs more in LibTorch's dispatch than in arithmetic (8 steps
// at width 192: 5.7 ms, ~1.5 ms of it products).
struct PriorSampler;
std::shared_ptr<const PriorSampler> make_prior_sampler(const LatentPriorImpl& prior);
torch::Tensor prior_sample_fast(const PriorSampler& sampler, const torch::Tensor& noise, const torch::Tensor& text,
                                const torch::Tensor& length, int steps, double guidance);

// Denoiser of standardised latents: v(x_t, t | text mu & logvar, length), v-prediction.
struct LatentPriorImpl : torch::nn::Module {
  explicit LatentPriorImpl(const ModelConfig& c);
  // x [B,d] noisy standardised latents, t [B] long steps, text [B,2d] (mu, logvar), length
  // [B,1], keep_text [B] bool (false: the learned unconditional embedding) -> predicted v = sqrt(ab) eps - sqrt(1-ab) x0.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t, const torch::Tensor& text,
                        const torch::Tensor& length, const torch::Tensor& keep_text);
  // The random draws of a denoising loss over B rows: steps, noise, text kept (w.p. 1 - p_unconditional).
  struct Noise {
    torch::Tensor t, eps, keep;  // [B] long, [B,d], [B] bool
    Noise rows(int64_t begin, int64_t count) const;  // a rank's shard of a global batch's draws
  };
  Noise draw_noise(int64_t B, double p_unconditional, at::Generator& gen) const;
  // Denoising loss (mean squared v error) of latents z [B,d] (unstandardised) under `noise`; with
  // reduce, this rank's share of the global batch's mean.
  torch::Tensor loss(const torch::Tensor& z, const torch::Tensor& text, const torch::Tensor& length,
                     const Noise& noise, const BatchReduce* reduce = nullptr);
  torch::Tensor loss(const torch::Tensor& z, const torch::Tensor& text, const torch::Tensor& length,
                     double p_unconditional, at::Generator& gen) {
    return loss(z, text, length, draw_noise(z.size(0), p_unconditional, gen));
  }
  // DDIM from standard-normal noise [B,d] in `steps` steps with guidance scale w -> latents z.
  torch::Tensor sample(const torch::Tensor& noise, const torch::Tensor& text, const torch::Tensor& length,
                       int steps, double guidance);
  // The same through PriorSampler (remade when any parameter changed): what generation uses.
  torch::Tensor sample_fast(const torch::Tensor& noise, const torch::Tensor& text, const torch::Tensor& length,
                            int steps, double guidance);
  int64_t dim;
  torch::Tensor time_table;  // [steps, 128] sinusoidal encoding of the diffusion step
  torch::nn::Linear input{nullptr}, time1{nullptr}, time2{nullptr}, condition{nullptr}, output{nullptr};
  torch::nn::ModuleList blocks{nullptr};
  torch::nn::LayerNorm out_norm{nullptr};
  torch::Tensor null_text, z_mean, z_std;
  TransposedWeights transposed;  // refreshed by sample()
  std::shared_ptr<const PriorSampler> sampler;  // made by sample_fast()
  int64_t sampler_version = -1;                 // sum of the parameters' versions it was made at
};
TORCH_MODULE(LatentPrior);

// --- losses.cpp ---
// A training batch after collation.
struct Batch {
  torch::Tensor features;    // [B,T,135] normalised, zero padded
  torch::Tensor valid;       // [B,T] bool
  torch::Tensor words;       // [B,L,100]
  torch::Tensor word_valid;  // [B,L] bool
  torch::Tensor contacts;    // [B,T,4] 0/1 foot-contact labels (sinc/foot_contact.h), zero padded
};
struct LossOutput {
  torch::Tensor total;
  LossTerms terms;
};
struct VaeImpl;
// --- geometric_loss.cpp ---
// What differentiable forward kinematics needs: the normaliser (features are normalised) and
// the SMPL rest offsets, as tensors on the training device.
struct Geometry {
  torch::Tensor mean, scale;  // [135]: features = normalised * scale + mean
  torch::Tensor offsets;      // [22,3] rest offsets (Y up)
  double fps = 20.0;
  RootVelocityFrame root_velocity = RootVelocityFrame::World;  // the frame of feature channels 1, 2
};
Geometry geometry_make(const Normalizer& norm, double fps, torch::Device device,
                       RootVelocityFrame root_velocity = RootVelocityFrame::World);
// Root-relative joint positions [B,T,22,3] of un-normalised features [B,T,>=135].
torch::Tensor local_joints(const torch::Tensor& features, const Geometry& g);
// The root's ground displacement per frame [B,T,2] in the canonical world frame (channels 1, 2,
// turned by each frame's root heading when they are heading-relative; sinc/features.h).
torch::Tensor root_ground_displacement(const torch::Tensor& features, const Geometry& g);
// The root's forward axis (rest +Z) on the ground [B,T,2], from un-normalised features [B,T,>=9];
// not normalised: its length falls towards 0 as the body lies flat.
torch::Tensor root_forward_on_ground(const torch::Tensor& features);
// The terms' weights inside geometric_loss (TrainParams::geometric_*_weight).
struct GeometricWeights {
  double position = 1.0;  // L1 of root-relative joint positions (m)
  double foot = 0.1;      // speed of the foot joints where the real motion is in contact (m/s)
  double height = 0.0;    // L1 of every joint's height above the floor: root height + its own z (m)
  double root_acceleration = 0.0;  // L1 of the root's world acceleration (m/s^2, 1 weighs as 1 cm)
  double root_path = 0.0;  // L1 of the root's ground path from the first frame (m)
  double root_heading = 0.0;  // L1 of the root's heading on the ground (radians)
  double velocity = 0.1;      // L1 of world joint velocities (m/s)
  double root_tilt = 0.0;     // L1 of the angle between the root's up axes (radians)
};
// The sums behind the denominators of a batch's means. One process: its own batch's. Data-parallel
// ranks: the whole global batch's (an all-reduce over the ranks' shards, parallel_group.h), so
// each rank's loss is its shard's share of the global batch's mean and the averaged gradients
// are one process's over the whole batch.
struct BatchReduce {
  virtual ~BatchReduce() = default;
  virtual torch::Tensor sum(const torch::Tensor& local) const = 0;  // over every rank, no gradient
  virtual int world_size() const = 0;
};
// The sum over ranks (the tensor itself, detached, when reduce is null).
torch::Tensor batch_total(const torch::Tensor& local, const BatchReduce* reduce);
// The divisor that makes a rank's sum its share of the global mean: the count over all ranks
// (at least 1) / world size. With reduce null: local_count.clamp_min(1).
torch::Tensor batch_denominator(const torch::Tensor& local_count, const BatchReduce* reduce);
// Mean over every element of the global batch of x (e.g. KL terms [B,D]).
torch::Tensor batch_mean(const torch::Tensor& x, const BatchReduce* reduce);

// weights.position x positions + weights.velocity x L1 of world joint velocities (m/s) + weights.foot x planted
// feet + weights.height x joint heights + weights.root_acceleration x 0.01 x root acceleration +
// weights.root_path x root path + weights.root_heading x root heading + weights.root_tilt x root
// tilt, masked means over valid frames. frame_weights [B,T] or [B,1]
// (optional) weigh each frame (TrainParams::hard_clip_gamma, hard_frame_gamma); a frame pair or
// triple weighs as its last frame.
torch::Tensor geometric_loss(const torch::Tensor& pred_normalised, const torch::Tensor& target_normalised,
                             const torch::Tensor& contacts, const torch::Tensor& valid, const Geometry& g,
                             const GeometricWeights& weights = {}, const torch::Tensor& frame_weights = {},
                             const BatchReduce* reduce = nullptr);

// Which terms reach which module (TrainParams::text_recon / motion_latent / geometric_weight).
enum class TextRecon { Full, EncoderOnly, Off, Latent };
struct LossSettings {
  TextRecon text_recon = TextRecon::Full;
  bool motion_mean = false;        // the motion branch decodes mu instead of a sample
  double geometric_weight = 0.0;   // > 0 needs `geometry`
  GeometricWeights geometric_terms;
  const Geometry* geometry = nullptr;
  double hard_clip_gamma = 0.0;    // TrainParams::hard_clip_gamma (0 = every clip weighs alike)
  double hard_frame_gamma = 0.0;   // TrainParams::hard_frame_gamma (0 = every frame of a clip alike)
  const BatchReduce* reduce = nullptr;  // data-parallel ranks: the global batch's denominators
};
LossSettings loss_settings_from(const TrainParams& p);
// DESIGN §4: smooth-L1 recons (text and motion branches, masked mean), four KLs at 3.2e-4,
// latent smooth-L1 at 1e-5. generator may be undefined (global RNG). The default settings are
// the reference objective.
LossOutput compute_loss(VaeImpl& vae, const Batch& batch, c10::optional<at::Generator> generator,
                        const LossSettings& settings = LossSettings());
torch::Tensor kl_normal(const Distribution& q, const Distribution& p);  // elementwise
torch::Tensor kl_standard(const Distribution& q);

// --- vae.cpp ---
struct VaeImpl : torch::nn::Module {
  VaeImpl(const ModelConfig& c);
  TextEncoder text_encoder{nullptr};
  MotionEncoder motion_encoder{nullptr};
  MotionDecoder decoder{nullptr};
};
TORCH_MODULE(Vae);
// Module initialisers draw from torch's process-wide generator: seeding it and building a module
// hold this lock, so another thread doing the same (data-parallel ranks run as threads, Python
// threads) cannot interleave its draws and give the same seed other weights.
std::mutex& global_generator_mutex();

// --- checkpoint.cpp ---
struct CheckpointData {
  ModelConfig config;
  Normalizer normalizer;
  std::string word_vectors_name;
  uint64_t word_vectors_checksum = 0;
  std::vector<std::pair<std::string, torch::Tensor>> tensors;  // float32, CPU
};
constexpr uint32_t kCheckpointVersion = 1;
void checkpoint_write(const std::string& path, const CheckpointData& data);
CheckpointData checkpoint_read(const std::string& path);
// Content checksum of a word-vector store (words and vectors; file layout independent).
uint64_t word_vectors_checksum(const WordVectors& v);

// --- batching.cpp ---
struct Sample {
  std::vector<float> features;  // frames * 135, normalised
  int frames = 0;
  std::string text;
  bool synthetic = false;
  std::vector<float> contacts;  // frames * 4 labels of the (composed) motion; may be empty
};
// Words of a text as frozen vectors (known words only).
std::vector<std::vector<float>> text_word_vectors(const WordVectors& v, const std::string& text);
Batch collate(const std::vector<Sample>& samples, const WordVectors& v, torch::Device device);
Batch collate_texts(const std::vector<std::string>& texts, const WordVectors& v, torch::Device device);

}  // namespace detail

struct Model::Impl {
  ModelConfig config;
  Normalizer normalizer;
  std::shared_ptr<const WordVectors> vectors;
  uint64_t vectors_checksum = 0;
  std::string vectors_name;
  detail::Vae vae{nullptr};
  detail::LatentPrior prior{nullptr};  // present when config.prior_hidden > 0
  torch::Device device{torch::kCPU};
  mutable std::mutex mutex;  // generation is serialised (the decoder cache, eval mode)
};

}  // namespace sinc
