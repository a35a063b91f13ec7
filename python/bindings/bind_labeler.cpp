// The offline body-part labeler: action text -> six part scores in [0, 1].
#include <cmath>

#include "common.h"
#include "sinc/labeler.h"

namespace sinc_py {

namespace {

void check_text(const std::string& text) {
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) return;
  throw sinc::Error("text: must not be empty");
}

}  // namespace

void bind_labeler(py::module_& mod) {
  mod.def("label_parts", [](const std::string& text) {
    check_text(text);
    sinc::PartScores s;
    {
      py::gil_scoped_release release;
      s = sinc::default_labeler().score(text);
    }
    py::dict d;
    // 4 decimals: the scores are float32 heuristics; this keeps their JSON free of float noise
    for (int i = 0; i < sinc::kNumParts; ++i) d[sinc::part_names()[i]] = std::round(s[i] * 1e4) / 1e4;
    return d;
  }, py::arg("text"), "The labeler's score in [0, 1] per body part {global, torso, left_arm, right_arm, left_leg, right_leg}; involved when >= 0.5.");
}

}  // namespace sinc_py
