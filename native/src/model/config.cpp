// Model configs (default / reference / file), parameter defaults and their text form.
#include <fstream>
#include <set>
#include <sstream>

#include "sinc/error.h"
#include "sinc/model.h"
#include "training_data.h"

namespace sinc {

ModelConfig model_config_default() {
  // Chosen by measured training throughput on the 2-core CPU (models/default/README.md).
  ModelConfig c;
  c.name = "default";
  c.latent_dim = 128;
  c.ff_size = 512;
  c.num_heads = 4;
  c.text_layers = 4;
  c.motion_layers = 3;
  c.decoder_layers = 3;
  c.contact_outputs = 4;
  return c;
}

ModelConfig model_config_reference() {
  ModelConfig c;
  c.name = "reference";
  c.latent_dim = 256;
  c.ff_size = 1024;
  c.num_heads = 4;  // the reference configs say 6, the code used 4 (DESIGN §4)
  c.text_layers = 6;
  c.motion_layers = 6;
  c.decoder_layers = 6;
  c.contact_outputs = 4;
  return c;
}

std::string model_config_to_text(const ModelConfig& c) {
  std::ostringstream s;
  s.precision(17);
  s << "name " << c.name << "\n"
    << "latent_dim " << c.latent_dim << "\n"
    << "ff_size " << c.ff_size << "\n"
    << "num_heads " << c.num_heads << "\n"
    << "text_layers " << c.text_layers << "\n"
    << "motion_layers " << c.motion_layers << "\n"
    << "decoder_layers " << c.decoder_layers << "\n"
    << "dropout " << c.dropout << "\n"
    << "text_positional_encoding " << (c.text_positional_encoding ? 1 : 0) << "\n"
    << "fps " << c.fps << "\n"
    << "max_frames " << c.max_frames << "\n"
    << "contact_outputs " << c.contact_outputs << "\n"
    << "sample_temperature " << c.sample_temperature << "\n";
  if (c.root_velocity == RootVelocityFrame::Heading)  // absent = world: older files stay byte-identical
    s << "root_velocity " << root_velocity_frame_name(c.root_velocity) << "\n";
  if (c.memory_tokens != 1)  // absent = one token: older files stay byte-identical
    s << "memory_tokens " << c.memory_tokens << "\n";
  if (c.prior_hidden > 0)  // absent = no prior: files without one stay byte-identical
    s << "prior_hidden " << c.prior_hidden << "\n"
      << "prior_blocks " << c.prior_blocks << "\n"
      << "prior_sample_steps " << c.prior_sample_steps << "\n"
      << "prior_guidance " << c.prior_guidance << "\n";
  return s.str();
}

namespace {
void config_validate(const ModelConfig& c, const std::string& where) {
  auto bad = [&](const std::string& field, const std::string& why) {
    throw Error(where + ": field '" + field + "' " + why);
  };
  if (c.latent_dim < 8 || c.latent_dim > 4096) bad("latent_dim", "must be in [8, 4096]");
  if (c.num_heads < 1 || c.latent_dim % c.num_heads != 0) bad("num_heads", "must divide latent_dim");
  if (c.ff_size < 1 || c.ff_size > 65536) bad("ff_size", "must be in [1, 65536]");
  for (auto [n, v] : {std::pair<const char*, int>{"text_layers", c.text_layers},
                      {"motion_layers", c.motion_layers}, {"decoder_layers", c.decoder_layers}})
    if (v < 1 || v > 64) bad(n, "must be in [1, 64]");
  if (!(c.dropout >= 0 && c.dropout < 1)) bad("dropout", "must be in [0, 1)");
  if (!(c.fps > 0 && c.fps <= 240)) bad("fps", "must be in (0, 240]");
  if (c.max_frames < 2 || c.max_frames > 100000) bad("max_frames", "must be in [2, 100000]");
  if (c.contact_outputs != 0 && c.contact_outputs != 4) bad("contact_outputs", "must be 0 or 4");
  if (!(c.sample_temperature >= 0 && c.sample_temperature <= 10)) bad("sample_temperature", "must be in [0, 10]");
  if (c.memory_tokens < 1 || c.memory_tokens > 64) bad("memory_tokens", "must be in [1, 64]");
  if (c.prior_hidden < 0 || c.prior_hidden > 8192) bad("prior_hidden", "must be in [0, 8192]");
  if (c.prior_blocks < 1 || c.prior_blocks > 32) bad("prior_blocks", "must be in [1, 32]");
  if (c.prior_sample_steps < 1 || c.prior_sample_steps > 1000) bad("prior_sample_steps", "must be in [1, 1000]");
  if (!(c.prior_guidance >= 0 && c.prior_guidance <= 20)) bad("prior_guidance", "must be in [0, 20]");
}
}  // namespace

RootVelocityFrame root_velocity_frame_from_name(const std::string& name, const std::string& where) {
  if (name == "world") return RootVelocityFrame::World;
  if (name == "heading") return RootVelocityFrame::Heading;
  throw Error(where + ": root_velocity must be 'world' or 'heading', got '" + name + "'");
}

const char* root_velocity_frame_name(RootVelocityFrame frame) {
  return frame == RootVelocityFrame::Heading ? "heading" : "world";
}

ModelConfig model_config_by_name(const std::string& name_or_path) {
  if (name_or_path == "default") return model_config_default();
  if (name_or_path == "reference") return model_config_reference();
  return model_config_from_file(name_or_path);
}

ModelConfig model_config_from_text(const std::string& text, const std::string& where) {
  ModelConfig c = model_config_default();
  c.contact_outputs = 0;  // absent in files written before contact outputs existed
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::string key, value;
    if (!(ls >> key)) continue;
    if (!(ls >> value)) throw Error(where + ":" + std::to_string(line_no) + ": key '" + key + "' has no value");
    try {
      if (key == "name") c.name = value;
      else if (key == "latent_dim") c.latent_dim = std::stoi(value);
      else if (key == "ff_size") c.ff_size = std::stoi(value);
      else if (key == "num_heads") c.num_heads = std::stoi(value);
      else if (key == "text_layers") c.text_layers = std::stoi(value);
      else if (key == "motion_layers") c.motion_layers = std::stoi(value);
      else if (key == "decoder_layers") c.decoder_layers = std::stoi(value);
      else if (key == "dropout") c.dropout = std::stod(value);
      else if (key == "text_positional_encoding") c.text_positional_encoding = std::stoi(value) != 0;
      else if (key == "fps") c.fps = std::stod(value);
      else if (key == "max_frames") c.max_frames = std::stoi(value);
      else if (key == "contact_outputs") c.contact_outputs = std::stoi(value);
      else if (key == "sample_temperature") c.sample_temperature = std::stod(value);
      else if (key == "root_velocity") c.root_velocity = root_velocity_frame_from_name(value, where);
      else if (key == "memory_tokens") c.memory_tokens = std::stoi(value);
      else if (key == "prior_hidden") c.prior_hidden = std::stoi(value);
      else if (key == "prior_blocks") c.prior_blocks = std::stoi(value);
      else if (key == "prior_sample_steps") c.prior_sample_steps = std::stoi(value);
      else if (key == "prior_guidance") c.prior_guidance = std::stod(value);
      else throw Error(where + ":" + std::to_string(line_no) + ": unknown key '" + key + "'");
    } catch (const std::logic_error&) {
      throw Error(where + ":" + std::to_string(line_no) + ": bad value '" + value + "' for '" + key + "'");
    }
  }
  config_validate(c, where);
  return c;
}

ModelConfig model_config_from_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path + ": cannot open model config");
  std::stringstream ss;
  ss << f.rdbuf();
  return model_config_from_text(ss.str(), path);
}

TrainParams train_params_default() { return TrainParams(); }

void train_params_validate(const TrainParams& p) {
  auto one_of = [](const std::string& v, std::initializer_list<const char*> ok) {
    for (const char* o : ok) if (v == o) return true;
    return false;
  };
  if (!one_of(p.text_recon, {"full", "encoder", "off", "latent"}))
    throw Error("train: text_recon must be full, encoder, off or latent, got '" + p.text_recon + "'");
  if (!one_of(p.motion_latent, {"sample", "mean"}))
    throw Error("train: motion_latent must be sample or mean, got '" + p.motion_latent + "'");
  for (const auto& part : p.frozen)
    if (!one_of(part, {"text_encoder", "motion_encoder", "decoder"}))
      throw Error("train: frozen parts must be text_encoder, motion_encoder or decoder, got '" + part + "'");
  if (std::set<std::string>(p.frozen.begin(), p.frozen.end()).size() == 3)
    throw Error("train: frozen names every part of the model: nothing would train");
  if (p.focus_repeat < 1 || p.focus_repeat > 100)
    throw Error("train: focus_repeat must be in [1, 100], got " + std::to_string(p.focus_repeat));
  (void)detail::focus_epoch_order({}, p.focus_contents, p.focus_repeat, p.content_floor);  // checks entries
  if (!(p.loop_gaits_seconds >= 0 && p.loop_gaits_seconds <= 60))
    throw Error("train: loop_gaits_seconds must be in [0, 60], got " + std::to_string(p.loop_gaits_seconds));
  if (p.health_every_steps < 0) throw Error("train: health_every_steps must be >= 0");
  if (!one_of(p.device, {"cpu", "cuda"})) throw Error("train: device must be 'cpu' or 'cuda', got '" + p.device + "'");
  // The schedule and the batch (NaN fails every range).
  auto format_number = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  auto check_range = [&](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw Error(std::string("train: ") + name + " must be in [" + format_number(lo) + ", " + format_number(hi) +
                  "], got " + format_number(v));
  };
  check_range("p_synthetic", p.p_synthetic, 0, 1);
  check_range("epochs", p.epochs, 1, 1e7);
  check_range("max_minutes", p.max_minutes, 0, 1e6);
  check_range("batch_size", p.batch_size, 1, 4096);
  if (!(p.learning_rate > 0 && p.learning_rate <= 1))
    throw Error("train: learning_rate must be in (0, 1], got " + format_number(p.learning_rate));
  check_range("weight_decay", p.weight_decay, 0, 1);
  check_range("min_crop_seconds", p.min_crop_seconds, 0.05, 60);
  check_range("max_crop_seconds", p.max_crop_seconds, p.min_crop_seconds, 60);
  check_range("checkpoint_minutes", p.checkpoint_minutes, 0, 1e9);  // 0: at every epoch end
  check_range("log_every_steps", p.log_every_steps, 0, 1e9);
  check_range("max_val_clips", p.max_val_clips, 0, 1e9);
  check_range("hard_clip_gamma", p.hard_clip_gamma, 0, 4);
  check_range("hard_frame_gamma", p.hard_frame_gamma, 0, 4);
  check_range("time_warp", p.time_warp, 1, 2);
  check_range("amplitude", p.amplitude, 1, 2);
  check_range("delay_start_seconds", p.delay_start_seconds, 0, 10);
  check_range("hold_end_seconds", p.hold_end_seconds, 0, 10);
  parallel_params_validate(p.parallel);
  // The geometric losses' weights: each in [0, 100] (NaN fails too).
  auto check_weight = [](const char* name, double w) {
    if (!(w >= 0 && w <= 100)) throw Error(std::string("train: ") + name + " must be in [0, 100], got " + std::to_string(w));
  };
  check_weight("geometric_weight", p.geometric_weight);
  check_weight("geometric_foot_weight", p.geometric_foot_weight);
  check_weight("geometric_position_weight", p.geometric_position_weight);
  check_weight("geometric_height_weight", p.geometric_height_weight);
  check_weight("geometric_root_acceleration_weight", p.geometric_root_acceleration_weight);
  check_weight("geometric_root_path_weight", p.geometric_root_path_weight);
  check_weight("geometric_root_heading_weight", p.geometric_root_heading_weight);
  check_weight("geometric_root_tilt_weight", p.geometric_root_tilt_weight);
  check_weight("geometric_velocity_weight", p.geometric_velocity_weight);
}
GenerateParams generate_params_default() { return GenerateParams(); }

GenerateMethod generate_method_from_name(const std::string& name) {
  if (name == "sinc") return GENERATE_SINC;
  if (name == "compose") return GENERATE_COMPOSE;
  if (name == "single") return GENERATE_SINGLE;
  throw Error("generation method '" + name + "' unknown (use sinc, compose or single)");
}

}  // namespace sinc
