// The SINC / TEMOS text-to-motion VAE (DESIGN §4) in LibTorch: configs, training, checkpoints,
// generation.
//
// Usage:
//   sinc::Model model = sinc::Model::load("models/default/model.sinc");
//   sinc::GenerateParams p = sinc::generate_params_default();
//   p.actions = {"walk in a circle", "wave with the right hand"};
//   std::vector<sinc::Motion> motions = model.generate(p);   // p.samples motions at model fps
//
// Text: tokens from WordVectors::tokenize; words missing from the store are skipped; a text
// with no known word at all is encoded as one learned <unk> token (so it never crashes and
// gives a generic motion).
//
// Threads: the library never changes LibTorch's thread count; tools call
// at::set_num_threads(1) (DESIGN §4: one thread is fastest on this machine).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sinc/dataset.h"
#include "sinc/features.h"
#include "sinc/motion.h"
#include "sinc/parallel.h"
#include "sinc/parts.h"
#include "sinc/text.h"
#include "sinc/word_vectors.h"

namespace sinc {

// Architecture and data-rate settings stored in every checkpoint.
struct ModelConfig {
  std::string name = "default";        // free label ("default", "reference", ...)
  int latent_dim = 128;                // d: token width and size of z
  int ff_size = 512;                   // feed-forward width inside every transformer layer
  int num_heads = 4;                   // attention heads
  int text_layers = 4;                 // text encoder depth
  int motion_layers = 3;               // motion encoder depth
  int decoder_layers = 3;              // decoder depth
  double dropout = 0.1;                // dropout in attention, feed-forward and positional encoding
  bool text_positional_encoding = false;  // SINC code: none on the text side; TEMOS: yes
  double fps = 20.0;                   // model frame rate (training data is resampled to it)
  int max_frames = 400;                // longest sequence the model generates (20 s at 20 fps)
  // Foot-contact outputs of the decoder (sinc/foot_contact.h: L/R ankle, L/R foot), trained on
  // labels from the real data and used by foot lock; 0 for models trained before they existed
  // (a config text without the key means 0).
  int contact_outputs = 0;
  // Scale of the text latent's noise when sampling (1 = the text's own sigma). A model whose
  // decoder was trained on latent means alone decodes samples far from them poorly; its
  // measured best scale is stored here (generate's `temperature` overrides it).
  double sample_temperature = 1.0;
  // The frame of the root's ground velocity features (sinc/features.h); World for every model
  // trained before Heading existed (a config text without the key means World).
  RootVelocityFrame root_velocity = RootVelocityFrame::World;
  // Decoder memory tokens made from z. 1 = the TEMOS/SINC decoder (memory = z alone, so
  // cross-attention adds the same vector to every frame and all timing comes from the
  // positional queries); K > 1 = z + K learned linear maps of z, which each frame's query
  // attends over, so a short event (a bow's dip, a throw's release) can draw on its own part
  // of z. A config text without the key means 1.
  int memory_tokens = 1;
  // Latent diffusion prior (model/latent_prior.cpp): z is sampled by a denoiser conditioned on
  // the text's Gaussian instead of from the Gaussian itself. 0 = none (the TEMOS/SINC sampling;
  // also what a config text without the key means). Trained after the VAE by train_latent_prior.
  int prior_hidden = 0;                // denoiser width
  int prior_blocks = 3;                // residual blocks
  int prior_sample_steps = 16;         // DDIM steps per sample
  double prior_guidance = 2.0;         // classifier-free guidance scale (1 = none)
};
// CPU default (chosen by measured throughput, see models/default/README.md).
ModelConfig model_config_default();
// Reference size: d 256, ff 1024, 6 layers, 4 heads (about 16M parameters).
ModelConfig model_config_reference();
// Reads "key value" lines (keys as the fields above, '#' comments); unknown keys -> Error.
ModelConfig model_config_from_file(const std::string& path);
// Same from text; `where` names the source in error messages. Validates every field.
ModelConfig model_config_from_text(const std::string& text, const std::string& where);
// "default", "reference", or else a config file's path (what `--config` accepts).
ModelConfig model_config_by_name(const std::string& name_or_path);
std::string model_config_to_text(const ModelConfig& c);
// "world" or "heading" (the config key root_velocity, sinc-train's --root-velocity); else Error
// naming `where`.
RootVelocityFrame root_velocity_frame_from_name(const std::string& name, const std::string& where);
// Its inverse: "world" or "heading".
const char* root_velocity_frame_name(RootVelocityFrame frame);

// Training settings. Defaults live here only; the sinc-train tool reads them.
struct TrainParams {
  std::string out_dir;                 // checkpoints, train.jsonl, loss-curve.png go here
  double p_synthetic = 0.5;            // probability of pairing a real clip with a compatible partner
  bool random_compose = false;         // random part sets instead of the labeler's (ablation)
  bool single_only = false;            // no synthetic pairs at all (p treated as 0)
  std::vector<std::pair<std::string, std::string>> exclude_pairs;  // content labels never paired
  int epochs = 1000;                   // upper bound; max_minutes usually stops first
  double max_minutes = 0.0;            // wall-clock budget (0 = none); stops cleanly and saves
  int batch_size = 32;                 // DESIGN §4: 32-64
  double learning_rate = 3e-4;         // AdamW (SINC code)
  double weight_decay = 0.01;          // AdamW default
  double min_crop_seconds = 1.5;       // one crop length per batch, uniform in [min, max] seconds
  double max_crop_seconds = 7.0;       //   (longer clips are cropped, shorter kept whole)
  bool crop_from_start = false;        // crops begin at frame 0 (as the reference, which keeps
                                       //   clips whole up to 300 frames): the gait's phase is
                                       //   then anchored to the clip start instead of random
  double checkpoint_minutes = 10.0;    // checkpoint (model + resume state) at most this often,
                                       //   at the end always; <= 0: after every epoch
  bool save_best = true;               // model-best.sinc whenever the validation loss improves
  int log_every_steps = 20;            // JSONL line every N steps
  uint64_t seed = 0;                   // data order, crops, pairing, text templates, torch init
  bool resume = false;                 // continue from out_dir/resume.* when present
  // Parts of the VAE left as they are, not trained: any of "text_encoder", "motion_encoder",
  // "decoder" (not all three). {"decoder"} trains the encoders on a fixed decoder: the motion
  // encoder's means fall short of latents with which the same decoder does better on the
  // training's own loss (scripts/latent-headroom.py), and a fixed decoder keeps what it makes of
  // every latent while the encoder moves.
  std::vector<std::string> frozen;
  std::string init_from;               // start from this checkpoint's weights and normaliser
                                       //   (fresh optimiser, step 0; config must match);
                                       //   ignored when resuming
  std::string device = "cpu";          // "cpu" or "cuda" (only when torch::cuda::is_available())
  int max_val_clips = 256;             // validation subset (deterministic) per epoch
  // How the objective reaches the decoder. With random crop
  // phases a text cannot know the gait's phase, so its reconstruction through the shared
  // decoder teaches the decoder to output the phase average (straight legs):
  //   "full"    text-branch reconstruction trains text encoder and decoder (the reference);
  //   "encoder" it trains the text encoder only (the decoder is shaped by the motion branch);
  //   "off"     no text-branch terms at all (a motion autoencoder, e.g. a first stage);
  //   "latent"  no reconstruction through the decoder: the text's Gaussian is fitted to the
  //             motion encoder's (detached) means of its clips, KL(N(mu_motion, 0.1^2) || text),
  //             so a text's samples spread like the latents of real clips of that text (walks in
  //             every gait phase) instead of sitting at their centre (the phase average).
  std::string text_recon = "full";
  // What the motion branch decodes: "sample" z ~ N(mu, sigma) (the reference) or "mean" z = mu
  // (posterior noise measured to swamp the gait's phase).
  std::string motion_latent = "sample";
  // Train only on clips with these content labels (empty = all); the normaliser is still fitted
  // on the whole train split, so a later stage on all clips keeps the same statistics.
  std::vector<std::string> train_contents;
  bool normalizer_on_contents = false;  // fit the normaliser on the train_contents clips instead
  // Clips with these content labels appear focus_repeat times per epoch (oversampling); an
  // entry "content:K" gives its clips K appearances instead (1 <= K <= 100).
  std::vector<std::string> focus_contents;
  int focus_repeat = 1;
  // After the focus: every content label with fewer appearances per epoch than this has its
  // clips repeated up to it (content-balanced sampling; 0 = off).
  int content_floor = 0;
  // Every N steps a "health" line in train.jsonl: latent spread across crop offsets against
  // sigma, and the gait figures (sinc/gait.h) of reconstructed walks/runs and of text prompts
  // decoded from their mean. 0 = never.
  int health_every_steps = 250;
  // Weight of the geometric losses (joint positions and velocities through forward kinematics,
  // planted feet; see model/geometric_loss.cpp). 0 = off (the reference objective).
  double geometric_weight = 0.0;
  // Weight of the joint-position term inside them (1 = as written; 0 keeps only the velocity and
  // planted-foot terms: an L1 on positions pulls an uncertain leg toward its median pose).
  double geometric_position_weight = 1.0;
  // Weight of the planted-foot term inside them (the speed of a foot the real motion has planted;
  // 0.1 = as the world-velocity term).
  double geometric_foot_weight = 0.1;
  // Weight of a term on every joint's height above the floor (root height + the joint's
  // root-relative z) inside them: the position term is root-relative, so without it a squat
  // can bend its knees like the data while the pelvis stays high and the feet leave the floor.
  // 0 = off.
  double geometric_height_weight = 0.0;
  // Weight of a term on the root's world acceleration (1 m/s^2 of error weighs as 1 cm at 1):
  // without it a squat's pelvis drops by lurches. 0 = off.
  double geometric_root_acceleration_weight = 0.0;
  // Weight of a term on the root's ground path (its displacement integrated from the crop's first
  // frame, metres): a steady speed deficit costs little per frame in the velocity terms but adds
  // up along the path, and it is what makes a generated jog's stance foot slide backwards.
  // 0 = off.
  double geometric_root_path_weight = 0.0;
  // Weight of a term on the root's heading (radians between the decoded and the real pelvis'
  // forward axis on the ground, each frame): the 6D rotation channels weigh a heading error like
  // any other channel's, and reconstructed turns came out short (walks turning 90 deg made
  // 9-82 deg, circles 190 of 216 deg). 0 = off.
  double geometric_root_heading_weight = 0.0;
  // Weight of a term on the root's tilt (radians between the decoded and the real pelvis' up
  // axes, each frame): the shipped default keeps about a third of the pelvis' tilt of a bow, a
  // throw or a reach up (scripts/pelvis-tilt.py; docs/COVERAGE.md, thirteenth session). 0 = off.
  double geometric_root_tilt_weight = 0.0;
  // Weight of the world joint-velocity term inside them (m/s errors against metre errors; 0.1 =
  // the objective so far). Fast limbs (a kick's ankle, a throw's wrist) move far in few frames:
  // the position term sees those frames as a sliver of the clip, their velocity error as large.
  double geometric_velocity_weight = 0.1;
  // Hard-clip weighting: each clip of a batch weighs (its reconstruction error / the batch's)^gamma
  // in the motion branch's reconstruction and geometric losses (clamped to [0.1, 10], the
  // batch's total weight kept). The L1 losses give a clip a gradient of the same size whether
  // it is 1 cm or 50 cm off, so a rare action far from the fit (a lie-down floating 0.5 m up)
  // only gets its share of the batch; with gamma 1 its error decides its weight. 0 = off.
  double hard_clip_gamma = 0.0;
  // Hard-frame weighting inside each clip: a frame weighs (its error / its clip's mean error)^gamma
  // (clamped to [0.1, 10], the batch's total weight kept), on top of the clip's weight. A kick
  // or a punch is a few frames of a clip that otherwise stands, so a clip-level weight barely
  // moves it. 0 = off.
  double hard_frame_gamma = 0.0;
  // Adds a walk backwards and a walk in a circle made from every training walk
  // (sinc/locomotion_augment.h): the data has few of the first and none of the second.
  bool augment_locomotion = false;
  // Adds a left-right mirrored copy of every training clip, after the augmentations (sinc/mirror.h:
  // "left" and "right" swap in its texts, content and parts).
  bool mirror = false;
  // Time warp: each view of a clip whose content is in time_warp_contents (every clip when the
  // list is empty) is played at a speed drawn log-uniformly in [1 / time_warp, time_warp]
  // (1 = off); an entry "content:R" (1 < R <= 3) gives that content its own reach R, e.g. "bow:2"
  // (tried for Bandai's angry test bow, which dips in 0.6 s, faster than any train bow: 10,391
  // steps of it kept no more of its head drop; docs/COVERAGE.md, twelfth session). HDM05's kicks
  // and throws come from three train actors, each at its own tempo: a
  // kick played faster is still a kick, and each view is one the data did not have. (Playing
  // the test clips at 0.7-1.2x did not change what the autoencoder keeps: tempo alone is not
  // what it misses; docs/COVERAGE.md, seventh session.)
  double time_warp = 1.0;
  std::vector<std::string> time_warp_contents;
  // Amplitude: each view of a clip whose content is in amplitude_contents (every clip when the
  // list is empty) has each body group's swing away from its first pose scaled by a factor drawn
  // log-uniformly in [1 / amplitude, amplitude] (sinc/amplitude.h; 1 = off): views with wider and
  // narrower swings than the train actors made (tempo alone was ruled out; see time_warp).
  double amplitude = 1.0;
  std::vector<std::string> amplitude_contents;
  // Delayed start: each view of a clip whose content is in delay_start_contents (every clip when
  // empty) and that is shorter than its batch's crop holds its first pose for a time drawn
  // uniformly in [0, delay_start_seconds] (at most the crop's slack) before it plays
  // (sinc/delayed_start.h; 0 = off): the data's throws and bows mostly come early, and the
  // autoencoder lost the late ones, train clips too.
  double delay_start_seconds = 0.0;
  std::vector<std::string> delay_start_contents;
  // Held end: the same for the clip's last pose held after it plays, within what of the slack the
  // delayed start left (0 = off): Quaternius' one "sit down" lasts 1.3 s, and 5 s of it asked for
  // sat down and rose halfway again.
  double hold_end_seconds = 0.0;
  std::vector<std::string> hold_end_contents;
  // Runs, dashes, jogs and walks shorter than this are also seen extended to it by repeating their
  // own best-matching gait cycle (sinc/locomotion_augment.h, looped_gaits); 0 = off.
  double loop_gaits_seconds = 0.0;
  // Adds HDM05's jogs in a circle straightened (content "jog"; straightened_jogs): the data's
  // only jogs circle, and a straight "jog forward" slid.
  bool straight_jogs = false;
  // Data-parallel ranks (sinc/parallel.h): batch_size is per rank; one process by default.
  ParallelParams parallel;
};
// Throws sinc::Error naming the field when a TrainParams value is out of range or unknown.
void train_params_validate(const TrainParams& p);
TrainParams train_params_default();

// Loss terms of one step (DESIGN §4 weights applied in `total`).
struct LossTerms {
  double total = 0, recons_text = 0, recons_motion = 0;
  double kl_text = 0, kl_motion = 0, kl_text_motion = 0, kl_motion_text = 0, latent = 0;
  double contacts = 0;  // foot-contact BCE of both branches (0 for models without contact outputs)
  double geometric = 0; // joint position/velocity/foot-contact losses of both branches (unweighted)
  double text_latent = 0;  // text_recon "latent": KL of the motion means under the text's Gaussian
};

struct TrainProgress {
  int epoch = 0, epochs = 0;
  int64_t step = 0, steps_per_epoch = 0;
  double elapsed_s = 0, eta_s = -1;    // eta < 0 when unknown
  double clips_per_s = 0;
  LossTerms loss;                      // running mean over the current epoch
  bool epoch_end = false;              // val_loss set when true
  LossTerms val_loss;
};
// Return false to stop training (a checkpoint is still written).
using TrainCallback = std::function<bool(const TrainProgress&)>;

// Training of the latent diffusion prior (ModelConfig::prior_*) over a trained, frozen VAE.
// The pool: `passes` samples per train clip, made as the VAE's training makes them (crops,
// synthetic pairs with their joint texts), each as (motion encoder mean, text encoder
// Gaussian, length); val clips give the validation pool.
struct PriorTrainParams {
  std::string log_path;                // JSONL log (empty: none)
  int hidden = 512, blocks = 3;        // denoiser width and depth
  int sample_steps = 16;               // DDIM steps stored for generation
  double guidance = 2.0;               // classifier-free guidance scale stored for generation
  int passes = 8;                      // pool samples per train clip
  int steps = 20000;                   // optimiser steps
  int batch_size = 256;
  double learning_rate = 1e-3;         // AdamW, cosine decay to 0 over `steps`
  double p_unconditional = 0.1;        // text dropped (classifier-free guidance)
  double max_minutes = 0.0;            // wall-clock budget (0 = none)
  // Crops and pairs, as the VAE was trained (TrainParams fields of the same names).
  double min_crop_seconds = 1.5, max_crop_seconds = 5.0;
  bool crop_from_start = true;
  double p_synthetic = 0.5;
  bool random_compose = false;         // as TrainParams::random_compose (the ablation's prior)
  std::vector<std::pair<std::string, std::string>> exclude_pairs;
  std::vector<std::string> focus_contents;
  int focus_repeat = 1;
  int content_floor = 0;               // as TrainParams::content_floor
  bool augment_locomotion = false;
  bool mirror = false;                 // as TrainParams::mirror
  double loop_gaits_seconds = 0.0;     // as TrainParams::loop_gaits_seconds
  bool straight_jogs = false;          // as TrainParams::straight_jogs
  // As the TrainParams fields of the same names: the prior is conditioned on the length asked for,
  // and without them it never saw a 1.3 s "sit down" at 5 s.
  double delay_start_seconds = 0.0;
  std::vector<std::string> delay_start_contents;
  double hold_end_seconds = 0.0;
  std::vector<std::string> hold_end_contents;
  uint64_t seed = 0;
  ParallelParams parallel;             // data-parallel ranks (batch_size per rank), as TrainParams
};
// Trains a new prior into `model` (replacing any) and sets its sample_temperature to 1.
// progress(step, loss) may return false to stop early. Throws sinc::Error on bad params.
class Model;
void train_latent_prior(Model& model, const Dataset& data, const PriorTrainParams& params,
                        const std::function<bool(int64_t, double)>& progress = nullptr);

enum GenerateMethod {
  GENERATE_SINC = 0,     // all actions in one text ("A and B at the same time") -> model
  GENERATE_COMPOSE = 1,  // each action alone, then compose_motions with the labeler's parts
  GENERATE_SINGLE = 2,   // actions joined with "while" (TEXT_WHILE) -> model
};
GenerateMethod generate_method_from_name(const std::string& name);  // "sinc"|"compose"|"single"

constexpr double kMaxGenerateSeconds = 20.0;
constexpr int kMaxGenerateSamples = 64;

struct GenerateParams {
  std::vector<std::string> actions;    // one free-form text, or several action texts
  double seconds = 5.0;                // (0, kMaxGenerateSeconds]
  int samples = 1;                     // [1, kMaxGenerateSamples]
  uint64_t seed = 0;                   // sampling noise (same seed -> same motions)
  bool mean = false;                   // true: use mu (deterministic, samples identical)
  GenerateMethod method = GENERATE_SINC;
  bool fast = true;                    // exact speed-ups (single-token cross-attention, cached block)
  // Foot lock (sinc/foot_contact.h) with the model's contact outputs; models without them use
  // contacts estimated from the motion's own feet (height and speed).
  bool foot_lock = true;
  double temperature = -1;             // noise scale of samples; < 0: the model's sample_temperature
  // An action with no word the model knows is an error ("xqzv blorf" would silently give a
  // generic motion); true accepts it and gives the generic motion. Partly unknown text is
  // never an error: Model::unknown_words lets callers warn about it.
  bool allow_unknown = false;
  // GENERATE_COMPOSE: each action's body parts, one set per action (empty: the labeler's). The
  // add-on's part toggles come here, so every surface composes the same way from the same seed.
  std::vector<PartSet> parts;
};
GenerateParams generate_params_default();

class Model {
 public:
  // A fresh, randomly initialised model (seeded) over a word-vector store.
  Model(const ModelConfig& config, std::shared_ptr<const WordVectors> vectors, uint64_t seed = 0);
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  // Loads a checkpoint; the word-vector store is found next to the checkpoint, else at
  // WordVectors::default_path(), and must match the stored checksum. Throws sinc::Error
  // naming the file on a missing, truncated, corrupt or foreign file, or a shape mismatch.
  static Model load(const std::string& path, std::shared_ptr<const WordVectors> vectors = nullptr);
  // Writes the checkpoint atomically (temp file + rename).
  void save(const std::string& path) const;

  std::vector<Motion> generate(const GenerateParams& params) const;
  // One text at an exact length (frames at the model's fps), no foot lock: `samples` motions
  // from the seeded latent noise (or the mean); contacts as decode(). For tools like timelines.
  // temperature < 0: the model's sample_temperature.
  std::vector<Motion> generate_frames(const std::string& text, int frames, int samples, uint64_t seed, bool mean,
                                      bool fast = true, std::vector<std::vector<float>>* contacts = nullptr,
                                      double temperature = -1) const;
  // The latents generate_frames decodes (samples x latent_dim floats): from the latent prior when
  // the model has one, else from the text's Gaussian; mean = zero noise.
  std::vector<float> sample_latents(const std::string& text, int frames, int samples, uint64_t seed, bool mean,
                                    double temperature = -1) const;
  // Text -> latent mean (samples x latent_dim floats) and decoding a latent; for tests/eval.
  std::vector<float> encode_text_mean(const std::vector<std::string>& texts) const;
  std::vector<float> encode_motion_mean(const std::vector<Motion>& motions) const;
  // contacts (optional): per motion, frames * 4 foot-contact probabilities (sinc/foot_contact.h);
  // left empty for a model without contact outputs.
  std::vector<Motion> decode(const std::vector<float>& z, int frames, bool fast = true,
                             std::vector<std::vector<float>>* contacts = nullptr) const;

  const ModelConfig& config() const;
  const Normalizer& normalizer() const;
  void set_normalizer(const Normalizer& n);
  // The noise scale stored with the model (ModelConfig::sample_temperature), e.g. after measuring it.
  void set_sample_temperature(double t);
  // The latent prior's DDIM steps and guidance scale stored with the model (e.g. after a sweep).
  void set_prior_sampling(int steps, double guidance);
  int64_t parameter_count() const;
  std::string word_vectors_name() const;
  // Words of a text the model's word vectors do not know (they are skipped when encoding).
  std::vector<std::string> unknown_words(const std::string& text) const;
  // Throws sinc::Error when no word of text is known (see GenerateParams::allow_unknown).
  void check_text_known(const std::string& text) const;
  // Whether z is sampled by a latent diffusion prior (ModelConfig::prior_hidden > 0).
  bool has_latent_prior() const;
  // Back to Gaussian text sampling (e.g. before the VAE changes: a prior fits one VAE only).
  void drop_latent_prior();

  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  explicit Model(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Grows a model's feed-forward blocks to ff_size hidden units (>= its own; new linear1 rows
// freshly initialised, seeded; new linear2 columns zero) and a one-memory-token model to
// `memory_tokens` > 1, so that it computes nearly the same function: each token starts as z plus a
// small seeded map of z (the maps differ, or the tokens would stay alike forever). The latent prior
// is dropped (it fits the VAE it was trained on). train_model grows an --init-from model whose
// config asks for a wider ff_size or more tokens this way.
Model grow_model(const Model& model, int ff_size, int memory_tokens, uint64_t seed = 0);

// Trains on the dataset's "train" split (validation on "val"); writes checkpoints to
// params.out_dir (model.sinc + resume.state + resume.optim) and train.jsonl. Returns the model.
Model train_model(const Dataset& data, const ModelConfig& config, const TrainParams& params,
                  std::shared_ptr<const WordVectors> vectors, const TrainCallback& callback = {});

}  // namespace sinc
