// Several actions as one text (DESIGN §3): the templates and the gerund step.
#include "common.h"
#include "sinc/text.h"

namespace sinc_py {

void bind_text(py::module_& mod) {
  mod.def("gerund", &sinc::gerund, py::arg("verb"), "'run' -> 'running', 'wave' -> 'waving'.");
  mod.def("gerund_phrase", &sinc::gerund_phrase, py::arg("phrase"), "First verb of a phrase to its -ing form.");
  mod.def("join_actions", [](const std::vector<std::string>& actions, const std::string& tmpl) {
    static const char* names[] = {"while", "simultaneously", "comma", "at_the_same_time", "during"};
    for (int i = 0; i < sinc::kNumTextTemplates; ++i)
      if (tmpl == names[i]) return sinc::join_actions(actions, static_cast<sinc::TextTemplate>(i));
    throw sinc::Error("template: unknown '" + tmpl + "' (valid: while, simultaneously, comma, at_the_same_time, during)");
  }, py::arg("actions"), py::arg("template") = "at_the_same_time",
     "Joins action texts with one template: while, simultaneously, comma, at_the_same_time (evaluation default), during.");
}

}  // namespace sinc_py
