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
  torch::manual_seed(seed);
  impl_->vae = detail::Vae(config);
  impl_->vae->eval();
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
  std::unordered_map<std::string, torch::Tensor> stored(data.tensors.begin(), data.tensors.end());
  torch::NoGradGuard no_grad;
  size_t used = 0;
  for (auto& p : impl->vae->named_parameters()) {
    auto it = stored.find(p.key());
    if (it == stored.end()) throw Error(path + ": model file lacks tensor '" + p.key() + "'");
    if (it->second.sizes() != p.value().sizes()) {
      std::ostringstream s;
      s << path << ": tensor '" << p.key() << "' has shape " << it->second.sizes() << ", expected "
        << p.value().sizes();
      throw Error(s.str());
    }
    p.value().copy_(it->second);
    ++used;
  }
  if (used != stored.size()) throw Error(path + ": model file has tensors this model does not know");
  impl->vae->eval();
  return Model(std::move(impl));
}

void Model::save(const std::string& path) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  detail::CheckpointData data;
  data.config = impl_->config;
  data.normalizer = impl_->normalizer;
  data.word_vectors_name = impl_->vectors_name;
  data.word_vectors_checksum = impl_->vectors_checksum;
  for (auto& p : impl_->vae->named_parameters()) data.tensors.emplace_back(p.key(), p.value());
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
  for (auto& p : impl_->vae->parameters()) n += p.numel();
  return n;
}

std::vector<float> Model::encode_text_mean(const std::vector<std::string>& texts) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  torch::NoGradGuard no_grad;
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
    s.features = motion_to_features(m);
    s.frames = m.frames();
    impl_->normalizer.apply(s.features.data(), s.frames);
    samples.push_back(std::move(s));
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  torch::NoGradGuard no_grad;
  impl_->vae->eval();
  auto batch = detail::collate(samples, *impl_->vectors, impl_->device);
  auto mu = impl_->vae->motion_encoder->forward(batch.features, batch.valid).mu.to(torch::kCPU).contiguous();
  return std::vector<float>(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
}

}  // namespace sinc
