// The training dataset: build it from the unpacked archives, summarise it.
#include <algorithm>

#include "common.h"
#include "sinc/dataset.h"
#include "sinc/dataset_builder.h"

namespace sinc_py {

void bind_dataset(py::module_& mod) {
  mod.def("build_dataset", [](const std::string& cache_dir, const std::string& out, double fps,
                              const std::vector<std::string>& datasets, int limit, int threads, uint64_t seed,
                              const py::object& progress) {
    sinc::DatasetBuildParams p = sinc::dataset_build_default_params();
    p.cache_dir = cache_dir;
    if (fps > 0) p.fps = fps;
    if (!datasets.empty()) p.datasets = datasets;
    if (limit > 0) p.limit_per_dataset = limit;
    if (threads > 0) p.threads = threads;
    p.seed = seed;
    if (!(p.fps > 0 && p.fps <= 240)) throw sinc::Error("fps: must be in (0, 240]");
    std::shared_ptr<py::error_already_set> failure;
    if (!progress.is_none())
      p.progress = [&progress, &failure](int done, int total) {
        py::gil_scoped_acquire gil;
        try {
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          py::object r = progress(done, total);
          return r.is_none() || r.cast<bool>();
        } catch (py::error_already_set& e) {
          failure = std::make_shared<py::error_already_set>(std::move(e));
          return false;
        }
      };
    std::string table;
    {
      py::gil_scoped_release release;
      sinc::DatasetSummary summary;
      sinc::Dataset d = sinc::build_dataset(p, &summary);
      if (!d.clips.empty()) sinc::dataset_save(d, out);
      table = sinc::format_summary(summary);
      if (d.clips.empty() && !failure) throw sinc::Error("no clips were built (every take failed or was too short)");
    }
    if (failure) throw *failure;
    return table;
  }, py::arg("cache_dir"), py::arg("out"), py::arg("fps") = 0.0, py::arg("datasets") = std::vector<std::string>{},
     py::arg("limit") = 0, py::arg("threads") = 0, py::arg("seed") = 2023, py::arg("progress") = py::none(),
     "Builds the dataset from unpacked archives under cache_dir and writes it to out; returns the summary table.\n"
     "progress(done, total) is called per take; return False to cancel. Zero/empty values keep the native defaults.");
  mod.def("dataset_summary", [](const std::string& path, bool per_label) {
    py::gil_scoped_release release;
    return sinc::format_summary(sinc::summarize_dataset(sinc::dataset_load(path)), per_label);
  }, py::arg("path"), py::arg("per_label") = false, "Summary table of a dataset file.");
  mod.def("dataset_archive_name", &sinc::dataset_archive_name, py::arg("dataset"));
  mod.def("dataset_clips", [](const std::string& path, const std::string& split,
                              const std::vector<std::string>& contents) {
    sinc::Dataset d;
    {
      py::gil_scoped_release release;
      d = sinc::dataset_load(path);
    }
    py::list out;
    for (const auto& c : d.clips) {
      if (!split.empty() && c.split != split) continue;
      if (!contents.empty() && std::find(contents.begin(), contents.end(), c.content) == contents.end()) continue;
      py::dict row;
      row["id"] = c.id;
      row["dataset"] = c.dataset;
      row["split"] = c.split;
      row["content"] = c.content;
      row["style"] = c.style;
      row["texts"] = c.texts;
      row["motion"] = c.motion;
      out.append(row);
    }
    return out;
  }, py::arg("path"), py::arg("split") = "", py::arg("contents") = std::vector<std::string>{},
     "Clips of a dataset file as dicts (id, dataset, split, content, style, texts, motion), optionally\n"
     "only one split ('train', 'val', 'test') and some content labels.");
}

}  // namespace sinc_py
