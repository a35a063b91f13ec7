// The offline body-part labeler: action text -> six part scores / a part dict.
#include "common.h"
#include "parts_convert.h"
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
    sinc::PartSet parts;
    {
      py::gil_scoped_release release;
      parts = sinc::default_labeler().parts(text);
    }
    return parts_to_dict(parts);
  }, py::arg("text"), "Which body parts an action involves: {global, torso, left_arm, right_arm, left_leg, right_leg} -> bool.");
  mod.def("label_scores", [](const std::string& text) {
    check_text(text);
    sinc::PartScores s;
    {
      py::gil_scoped_release release;
      s = sinc::default_labeler().score(text);
    }
    py::dict d;
    for (int i = 0; i < sinc::kNumParts; ++i) d[sinc::part_names()[i]] = s[i];
    return d;
  }, py::arg("text"), "The labeler's score in [0, 1] per part (involved when >= 0.5).");
}

}  // namespace sinc_py
