// The text-to-motion model: load a checkpoint, generate motions, train.
#include <ATen/Parallel.h>

#include "common.h"
#include "sinc/dataset.h"
#include "sinc/eval.h"
#include "sinc/model.h"
#include "sinc/model_repertoire.h"
#include "sinc/threads.h"
#include "sinc/timeline.h"

namespace sinc_py {

namespace {

py::dict config_to_dict(const sinc::ModelConfig& c) {
  py::dict d;
  d["name"] = c.name;
  d["latent_dim"] = c.latent_dim;
  d["ff_size"] = c.ff_size;
  d["num_heads"] = c.num_heads;
  d["text_layers"] = c.text_layers;
  d["motion_layers"] = c.motion_layers;
  d["decoder_layers"] = c.decoder_layers;
  d["memory_tokens"] = c.memory_tokens;
  d["dropout"] = c.dropout;
  d["text_positional_encoding"] = c.text_positional_encoding;
  d["fps"] = c.fps;
  d["max_frames"] = c.max_frames;
  d["contact_outputs"] = c.contact_outputs;
  d["sample_temperature"] = c.sample_temperature;
  d["root_velocity"] = sinc::root_velocity_frame_name(c.root_velocity);
  d["prior_hidden"] = c.prior_hidden;
  d["prior_blocks"] = c.prior_blocks;
  d["prior_sample_steps"] = c.prior_sample_steps;
  d["prior_guidance"] = c.prior_guidance;
  return d;
}

py::dict loss_to_dict(const sinc::LossTerms& l) {
  py::dict d;
  d["total"] = l.total;
  d["recons_text"] = l.recons_text;
  d["recons_motion"] = l.recons_motion;
  d["kl_text"] = l.kl_text;
  d["kl_motion"] = l.kl_motion;
  d["kl_text_motion"] = l.kl_text_motion;
  d["kl_motion_text"] = l.kl_motion_text;
  d["latent"] = l.latent;
  d["contacts"] = l.contacts;
  d["geometric"] = l.geometric;
  d["text_latent"] = l.text_latent;
  return d;
}

}  // namespace

void bind_model(py::module_& mod) {
  mod.attr("MAX_GENERATE_SECONDS") = sinc::kMaxGenerateSeconds;
  mod.attr("MAX_GENERATE_SAMPLES") = sinc::kMaxGenerateSamples;
  // Longer clips are generated as overlapping windows of this length (sinc/model_timeline.h).
  mod.attr("LONG_CLIP_SECONDS") = sinc::TimelineParams().window_seconds;
  mod.def("set_num_threads", &sinc::set_compute_threads, py::arg("threads"),
          "LibTorch intra-op threads and OpenBLAS's own pool (1 is fastest on small CPUs).");

  py::class_<sinc::Model, std::shared_ptr<sinc::Model>>(mod, "Model", "A trained SINC text-to-motion model.")
      .def_static("load", [](const py::object& path) {
        const std::string p = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
        py::gil_scoped_release release;
        return std::make_shared<sinc::Model>(sinc::Model::load(p));
      }, py::arg("path"), "Loads a checkpoint (model.sinc); the word-vector store is found beside it or in the models dir.")
      .def("generate", [](const sinc::Model& model, const std::vector<std::string>& actions, double seconds, int samples,
                          uint64_t seed, const std::string& method, bool mean, bool foot_lock, double temperature,
                          bool allow_unknown, const std::vector<std::vector<std::string>>& parts) {
        sinc::GenerateParams p = sinc::generate_params_default();
        p.actions = actions;
        p.seconds = seconds;
        p.samples = samples;
        p.seed = seed;
        p.mean = mean;
        p.foot_lock = foot_lock;
        p.temperature = temperature;
        p.allow_unknown = allow_unknown;
        p.method = sinc::generate_method_from_name(method);
        for (const auto& names : parts) p.parts.push_back(sinc::part_set_from_names(names));
        py::gil_scoped_release release;
        return model.generate(p);
      }, py::arg("actions"), py::arg("seconds") = 5.0, py::arg("samples") = 1, py::arg("seed") = 0,
         py::arg("method") = "sinc", py::arg("mean") = false, py::arg("foot_lock") = true, py::arg("temperature") = -1.0,
         py::arg("allow_unknown") = false, py::arg("parts") = std::vector<std::vector<std::string>>(),
         "Motions for simultaneous actions: method 'sinc' (one joint text), 'compose' (each action alone, then\n"
         "composited by its parts: `parts`, one list of part names per action, else the labeler's) or 'single'\n"
         "(actions joined with 'while'). foot_lock pins the\n"
         "feet where the model predicts contact (two-bone leg IK).")
      .def("encode_text", [](const sinc::Model& model, const std::vector<std::string>& texts) {
        std::vector<float> z;
        {
          py::gil_scoped_release release;
          z = model.encode_text_mean(texts);
        }
        const py::ssize_t n = static_cast<py::ssize_t>(texts.size());
        return to_numpy(std::move(z), {n, n ? static_cast<py::ssize_t>(z.size()) / n : 0});
      }, py::arg("texts"), "(N, latent_dim) latent means of texts.")
      .def("encode_motion", [](const sinc::Model& model, const std::vector<sinc::Motion>& motions) {
        std::vector<float> z;
        {
          py::gil_scoped_release release;
          z = model.encode_motion_mean(motions);
        }
        const py::ssize_t n = static_cast<py::ssize_t>(motions.size());
        return to_numpy(std::move(z), {n, static_cast<py::ssize_t>(z.size()) / n});
      }, py::arg("motions"), "(N, latent_dim) latent means of motions (at the model's fps) from the motion encoder.")
      .def("decode", [](const sinc::Model& model, const py::object& z_in, int frames) {
        const int64_t d = model.config().latent_dim;
        CArray<float> z = require_array<float>(z_in, "z", {-1, d});
        std::vector<float> flat(z.data(), z.data() + z.size());
        py::gil_scoped_release release;
        return model.decode(flat, frames);
      }, py::arg("z"), py::arg("frames"), "Motions decoded from latents z of shape (N, latent_dim), frames long.")
      .def_property_readonly("config", [](const sinc::Model& m) { return config_to_dict(m.config()); })
      .def_property_readonly("fps", [](const sinc::Model& m) { return m.config().fps; })
      .def("set_sample_temperature", &sinc::Model::set_sample_temperature, py::arg("temperature"),
           "Stores the default sampling noise scale with the model (saved by save()).")
      .def("set_prior_sampling", &sinc::Model::set_prior_sampling, py::arg("steps"), py::arg("guidance"),
           "Stores the latent prior's DDIM steps and guidance scale with the model (saved by save()).")
      .def_property_readonly("has_latent_prior", &sinc::Model::has_latent_prior)
      .def("unknown_words", &sinc::Model::unknown_words, py::arg("text"),
           "Words of text that the model's word vectors do not know (skipped when encoding).")
      .def("repertoire_check", [](const sinc::Model& model, const std::string& text) {
             const sinc::RepertoireCheck c = sinc::repertoire_check(model, text);
             py::dict out;
             out["outside"] = c.outside;
             out["nearest"] = c.nearest;
             return out;
           }, py::arg("text"),
           "{'outside': words no action of the training data uses (nor a close synonym), 'nearest': the "
           "three known actions nearest the text}.")
      .def("sample_latents", [](const sinc::Model& model, const std::string& text, int frames, int samples,
                                uint64_t seed, bool mean, double temperature) {
        std::vector<float> z;
        {
          py::gil_scoped_release release;
          z = model.sample_latents(text, frames, samples, seed, mean, temperature);
        }
        return to_numpy(std::move(z), {samples, static_cast<py::ssize_t>(model.config().latent_dim)});
      }, py::arg("text"), py::arg("frames"), py::arg("samples") = 1, py::arg("seed") = 0, py::arg("mean") = false,
         py::arg("temperature") = -1.0,
         "(samples, latent_dim) latents that generation decodes: from the latent prior when the model has one.")
      .def_property_readonly("parameter_count", &sinc::Model::parameter_count)
      .def("save", [](const sinc::Model& m, const std::string& path) {
        py::gil_scoped_release release;
        m.save(path);
      }, py::arg("path"))
      .def("__repr__", [](const sinc::Model& m) {
        return "<sinc.Model '" + m.config().name + "' d=" + std::to_string(m.config().latent_dim) + ", " +
               std::to_string(m.parameter_count()) + " parameters>";
      });

  // TrainParams as one class: the Python `sinc train` fills it from the same option names as
  // sinc-train, so every option exists in both (tests/python/test_cli.py checks).
  py::class_<sinc::ParallelParams>(mod, "ParallelParams")
      .def(py::init<>())
      .def_readwrite("world_size", &sinc::ParallelParams::world_size)
      .def_readwrite("rank", &sinc::ParallelParams::rank)
      .def_readwrite("local_rank", &sinc::ParallelParams::local_rank)
      .def_readwrite("master_addr", &sinc::ParallelParams::master_addr)
      .def_readwrite("master_port", &sinc::ParallelParams::master_port)
      .def_readwrite("timeout_s", &sinc::ParallelParams::timeout_s);
  py::class_<sinc::TrainParams>(mod, "TrainParams")
      .def(py::init(&sinc::train_params_default))
      .def_readwrite("out_dir", &sinc::TrainParams::out_dir)
      .def_readwrite("epochs", &sinc::TrainParams::epochs)
      .def_readwrite("max_minutes", &sinc::TrainParams::max_minutes)
      .def_readwrite("batch_size", &sinc::TrainParams::batch_size)
      .def_readwrite("learning_rate", &sinc::TrainParams::learning_rate)
      .def_readwrite("weight_decay", &sinc::TrainParams::weight_decay)
      .def_readwrite("min_crop_seconds", &sinc::TrainParams::min_crop_seconds)
      .def_readwrite("save_best", &sinc::TrainParams::save_best)
      .def_readwrite("log_every_steps", &sinc::TrainParams::log_every_steps)
      .def_readwrite("max_val_clips", &sinc::TrainParams::max_val_clips)
      .def_readwrite("p_synthetic", &sinc::TrainParams::p_synthetic)
      .def_readwrite("single_only", &sinc::TrainParams::single_only)
      .def_readwrite("random_compose", &sinc::TrainParams::random_compose)
      .def_readwrite("exclude_pairs", &sinc::TrainParams::exclude_pairs)
      .def_readwrite("max_crop_seconds", &sinc::TrainParams::max_crop_seconds)
      .def_readwrite("crop_from_start", &sinc::TrainParams::crop_from_start)
      .def_readwrite("checkpoint_minutes", &sinc::TrainParams::checkpoint_minutes)
      .def_readwrite("seed", &sinc::TrainParams::seed)
      .def_readwrite("resume", &sinc::TrainParams::resume)
      .def_readwrite("init_from", &sinc::TrainParams::init_from)
      .def_readwrite("device", &sinc::TrainParams::device)
      .def_readwrite("text_recon", &sinc::TrainParams::text_recon)
      .def_readwrite("motion_latent", &sinc::TrainParams::motion_latent)
      .def_readwrite("train_contents", &sinc::TrainParams::train_contents)
      .def_readwrite("frozen", &sinc::TrainParams::frozen)
      .def_readwrite("normalizer_on_contents", &sinc::TrainParams::normalizer_on_contents)
      .def_readwrite("focus_contents", &sinc::TrainParams::focus_contents)
      .def_readwrite("focus_repeat", &sinc::TrainParams::focus_repeat)
      .def_readwrite("content_floor", &sinc::TrainParams::content_floor)
      .def_readwrite("health_every_steps", &sinc::TrainParams::health_every_steps)
      .def_readwrite("geometric_weight", &sinc::TrainParams::geometric_weight)
      .def_readwrite("geometric_position_weight", &sinc::TrainParams::geometric_position_weight)
      .def_readwrite("geometric_foot_weight", &sinc::TrainParams::geometric_foot_weight)
      .def_readwrite("geometric_height_weight", &sinc::TrainParams::geometric_height_weight)
      .def_readwrite("geometric_root_acceleration_weight", &sinc::TrainParams::geometric_root_acceleration_weight)
      .def_readwrite("geometric_root_path_weight", &sinc::TrainParams::geometric_root_path_weight)
      .def_readwrite("geometric_root_heading_weight", &sinc::TrainParams::geometric_root_heading_weight)
      .def_readwrite("geometric_root_tilt_weight", &sinc::TrainParams::geometric_root_tilt_weight)
      .def_readwrite("geometric_velocity_weight", &sinc::TrainParams::geometric_velocity_weight)
      .def_readwrite("hard_clip_gamma", &sinc::TrainParams::hard_clip_gamma)
      .def_readwrite("hard_frame_gamma", &sinc::TrainParams::hard_frame_gamma)
      .def_readwrite("parallel", &sinc::TrainParams::parallel)
      .def_readwrite("augment_locomotion", &sinc::TrainParams::augment_locomotion)
      .def_readwrite("mirror", &sinc::TrainParams::mirror)
      .def_readwrite("time_warp", &sinc::TrainParams::time_warp)
      .def_readwrite("time_warp_contents", &sinc::TrainParams::time_warp_contents)
      .def_readwrite("amplitude", &sinc::TrainParams::amplitude)
      .def_readwrite("amplitude_contents", &sinc::TrainParams::amplitude_contents)
      .def_readwrite("delay_start_seconds", &sinc::TrainParams::delay_start_seconds)
      .def_readwrite("delay_start_contents", &sinc::TrainParams::delay_start_contents)
      .def_readwrite("hold_end_seconds", &sinc::TrainParams::hold_end_seconds)
      .def_readwrite("hold_end_contents", &sinc::TrainParams::hold_end_contents)
      .def_readwrite("loop_gaits_seconds", &sinc::TrainParams::loop_gaits_seconds)
      .def_readwrite("straight_jogs", &sinc::TrainParams::straight_jogs)
      .def("validate", &sinc::train_params_validate, "Raises SincError naming the first field out of range.");
  mod.def("read_content_pairs", &sinc::content_pairs_read, py::arg("path"),
          "Content pairs of a file (one 'a,b' per line), as sinc-train --exclude-pairs reads it.");

  mod.def("train", [](const std::string& dataset_path, sinc::TrainParams p, const std::string& config,
                      const std::string& root_velocity, const py::object& progress) {
    if (p.out_dir.empty()) throw sinc::Error("out_dir: required");
    sinc::train_params_validate(p);
    sinc::TrainCallback callback;
    // A Python error (or Ctrl-C) inside the callback stops training; it is re-raised afterwards.
    std::shared_ptr<py::error_already_set> failure;
    if (!progress.is_none())
      callback = [&progress, &failure](const sinc::TrainProgress& t) {
        py::gil_scoped_acquire gil;
        try {
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          py::dict d;
          d["epoch"] = t.epoch;
          d["epochs"] = t.epochs;
          d["step"] = t.step;
          d["steps_per_epoch"] = t.steps_per_epoch;
          d["elapsed_s"] = t.elapsed_s;
          d["eta_s"] = t.eta_s;
          d["clips_per_s"] = t.clips_per_s;
          d["loss"] = loss_to_dict(t.loss);
          d["epoch_end"] = t.epoch_end;
          if (t.epoch_end) d["val_loss"] = loss_to_dict(t.val_loss);
          py::object keep_going = progress(d);
          return keep_going.is_none() || keep_going.cast<bool>();
        } catch (py::error_already_set& e) {
          failure = std::make_shared<py::error_already_set>(std::move(e));
          return false;
        }
      };
    {
      py::gil_scoped_release release;
      sinc::ModelConfig cfg = sinc::model_config_by_name(config);
      if (!root_velocity.empty()) cfg.root_velocity = sinc::root_velocity_frame_from_name(root_velocity, "root_velocity");
      const sinc::Dataset data = sinc::dataset_load(dataset_path);
      auto vectors = sinc::WordVectors::load(sinc::WordVectors::default_path());
      sinc::train_model(data, cfg, p, vectors, callback);
    }
    if (failure) throw *failure;
  }, py::arg("dataset"), py::arg("params"), py::arg("config") = "default", py::arg("root_velocity") = "",
     py::arg("progress") = py::none(),
     "Trains a model (TrainParams: out_dir required) on a dataset file; progress(dict) is called during training "
     "and may return False to stop (a checkpoint is still written).");
}

}  // namespace sinc_py
