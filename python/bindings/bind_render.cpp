// PNG strips of a motion (stick figure coloured by body part) for quick looks without Blender.
#include "common.h"
#include "sinc/render.h"

namespace sinc_py {

void bind_render(py::module_& mod) {
  mod.def("write_png_strip", [](const sinc::Motion& m, const py::object& path, int frames, int cell, const std::string& title) {
    if (frames < 1 || frames > 64) throw sinc::Error("frames: must be in [1, 64]");
    if (cell < 32 || cell > 1024) throw sinc::Error("cell: must be in [32, 1024]");
    sinc::StripParams p;
    p.frames = frames;
    p.cell = cell;
    p.title = title;
    const std::string out = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
    py::gil_scoped_release release;
    m.validate("motion");
    sinc::write_png_strip(m, out, p);
  }, py::arg("motion"), py::arg("path"), py::arg("frames") = 8, py::arg("cell") = 160, py::arg("title") = "",
     "Writes a PNG strip: evenly spaced frames, front and side views.");
}

}  // namespace sinc_py
