// The VAE assembly (text encoder, motion encoder, decoder) and the Model handle: creation,
// checkpoint load/save, encoding and decoding.
#include <cmath>
#include <unordered_map>

#include "model_impl.h"
#include "sinc/error.h"
#include "sinc/paths.h"

namespace sinc {

namespace detail {
VaeImpl::VaeImpl(const ModelConfig& c) {
  text_encoder = register_module("text_encoder", TextEncoder(c));
  motion_encoder = register_module("motion_encoder", MotionEncoder(c));
  decoder = register_module("decoder", MotionDecoder(c));
}

std::mutex& global_generator_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace detail

namespace {
std::string base_name(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
std::string dir_name(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}
// Every stored tensor of a model: the VAE's, then the latent prior's under "prior.".
std::vector<std::pair<std::string, torch::Tensor>> stored_parameters(const Model::Impl& impl) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (auto& p : impl.vae->named_parameters()) out.emplace_back(p.key(), p.value());
  if (impl.prior)
    for (auto& p : impl.prior->named_parameters()) out.emplace_back("prior." + p.key(), p.value());
  return out;
}
}  // namespace

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

Model::Model(const ModelConfig& config, std::shared_ptr<const WordVectors> vectors, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  check(vectors != nullptr, "Model: a word-vector store is required");
  (void)model_config_from_text(model_config_to_text(config), "model config");  // validates
  impl_->config = config;
  impl_->vectors = vectors;
  impl_->vectors_checksum = detail::word_vectors_checksum(*vectors);
  impl_->vectors_name = base_name(WordVectors::default_path());
  std::lock_guard<std::mutex> lock(detail::global_generator_mutex());
  torch::manual_seed(seed);
  impl_->vae = detail::Vae(config);
  impl_->vae->eval();
  if (config.prior_hidden > 0) {
    impl_->prior = detail::LatentPrior(config);
    impl_->prior->eval();
  }
}

Model Model::load(const std::string& path, std::shared_ptr<const WordVectors> vectors) {
  detail::CheckpointData data = detail::checkpoint_read(path);
  if (!vectors) {
    const std::string beside = dir_name(path) + "/" + data.word_vectors_name;
    const std::string store = file_exists(beside) ? beside : WordVectors::default_path();
    vectors = WordVectors::load(store);
  }
  const uint64_t sum = detail::word_vectors_checksum(*vectors);
  if (sum != data.word_vectors_checksum)
    throw Error(path + ": model was trained with word-vector store '" + data.word_vectors_name +
                "' (checksum mismatch with the store given or found)");
  auto impl = std::make_unique<Impl>();
  impl->config = data.config;
  impl->normalizer = data.normalizer;
  impl->vectors = vectors;
  impl->vectors_checksum = sum;
  impl->vectors_name = data.word_vectors_name;
  impl->vae = detail::Vae(data.config);
  if (data.config.prior_hidden > 0) impl->prior = detail::LatentPrior(data.config);
  std::unordered_map<std::string, torch::Tensor> stored(data.tensors.begin(), data.tensors.end());
  torch::NoGradGuard no_grad;
  size_t used = 0;
  for (auto& [name, value] : stored_parameters(*impl)) {
    auto it = stored.find(name);
    if (it == stored.end()) throw Error(path + ": model file lacks tensor '" + name + "'");
    if (it->second.sizes() != value.sizes()) {
      std::ostringstream s;
      s << path << ": tensor '" << name << "' has shape " << it->second.sizes() << ", expected " << value.sizes();
      throw Error(s.str());
    }
    value.copy_(it->second);
    ++used;
  }
  if (used != stored.size()) throw Error(path + ": model file has tensors this model does not know");
  impl->vae->eval();
  if (impl->prior) impl->prior->eval();
  return Model(std::move(impl));
}

void Model::save(const std::string& path) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  detail::CheckpointData data;
  data.config = impl_->config;
  data.normalizer = impl_->normalizer;
  data.word_vectors_name = impl_->vectors_name;
  data.word_vectors_checksum = impl_->vectors_checksum;
  data.tensors = stored_parameters(*impl_);
  detail::checkpoint_write(path, data);
}

const ModelConfig& Model::config() const { return impl_->config; }
const Normalizer& Model::normalizer() const { return impl_->normalizer; }
void Model::set_normalizer(const Normalizer& n) {
  check(n.valid(), "Model::set_normalizer: statistics must have 135 entries each");
  impl_->normalizer = n;
}
std::string Model::word_vectors_name() const { return impl_->vectors_name; }
void Model::set_sample_temperature(double t) {
  check(std::isfinite(t) && t >= 0 && t <= 10, "sample_temperature must be in [0, 10]");
  impl_->config.sample_temperature = t;
}

int64_t Model::parameter_count() const {
  int64_t n = 0;
  for (auto& [name, value] : stored_parameters(*impl_)) n += value.numel();
  return n;
}

void Model::set_prior_sampling(int steps, double guidance) {
  check(steps >= 1 && steps <= detail::kPriorDiffusionSteps, "prior sample steps must be in [1, 1000]");
  check(std::isfinite(guidance) && guidance >= 0 && guidance <= 20, "prior guidance must be in [0, 20]");
  impl_->config.prior_sample_steps = steps;
  impl_->config.prior_guidance = guidance;
}

std::vector<std::string> Model::unknown_words(const std::string& text) const {
  return impl_->vectors->unknown_words(text);
}

void Model::check_text_known(const std::string& text) const {
  const auto words = WordVectors::tokenize(text);
  for (const auto& w : words)
    if (impl_->vectors->index(w) >= 0) return;
  const auto unknown = impl_->vectors->unknown_words(text);
  std::string list;
  for (const auto& w : unknown) list += (list.empty() ? "" : ", ") + w;
  throw Error("text '" + text + "': " + (words.empty() ? std::string("has no words") : "no word is known to the model (" + list + ")") +
              "; rephrase it with everyday words (e.g. 'walk forward'), or allow unknown text to get a generic motion");
}

bool Model::has_latent_prior() const { return static_cast<bool>(impl_->prior); }

void Model::drop_latent_prior() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->prior = nullptr;
  impl_->config.prior_hidden = 0;
}

std::vector<float> Model::encode_text_mean(const std::vector<std::string>& texts) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  c10::InferenceMode inference;
  impl_->vae->eval();
  auto batch = detail::collate_texts(texts, *impl_->vectors, impl_->device);
  auto mu = impl_->vae->text_encoder->forward(batch.words, batch.word_valid).mu.to(torch::kCPU).contiguous();
  return std::vector<float>(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
}

std::vector<float> Model::encode_motion_mean(const std::vector<Motion>& motions) const {
  check(impl_->normalizer.valid(), "encode_motion_mean: model has no normalisation statistics");
  check(!motions.empty(), "encode_motion_mean: no motion given");
  std::vector<detail::Sample> samples;
  for (const auto& m : motions) {
    // The encoder learned one frame rate; a clip at another rate would read as faster/slower.
    check(std::abs(m.fps - impl_->config.fps) < 1e-6,
          "encode_motion_mean: motion is at " + std::to_string(m.fps) + " fps, the model at " +
              std::to_string(impl_->config.fps) + " fps (resample it first)");
    check(m.frames() >= 1 && m.frames() <= impl_->config.max_frames,
          "encode_motion_mean: motion has " + std::to_string(m.frames()) + " frames, must be in [1, " +
              std::to_string(impl_->config.max_frames) + "]");
    detail::Sample s;
    s.features = motion_to_features(m, impl_->config.root_velocity);
    s.frames = m.frames();
    impl_->normalizer.apply(s.features.data(), s.frames);
    samples.push_back(std::move(s));
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  c10::InferenceMode inference;
  impl_->vae->eval();
  auto batch = detail::collate(samples, *impl_->vectors, impl_->device);
  auto mu = impl_->vae->motion_encoder->forward(batch.features, batch.valid).mu.to(torch::kCPU).contiguous();
  return std::vector<float>(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
}

}  // namespace sinc
