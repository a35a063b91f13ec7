// Where the shipped artefacts (default model, word-vector store) are looked for.
#include "sinc/paths.h"

#include "common.h"

namespace sinc_py {

void bind_paths(py::module_& mod) {
  mod.def("models_dir", &sinc::models_dir, "$SINC_MODELS_DIR if set, else the source tree's models/ folder.");
}

}  // namespace sinc_py
