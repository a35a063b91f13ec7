// PNG strips of a motion (stick figure coloured by body part) for quick looks without Blender.
#include <tuple>

#include "common.h"
#include "sinc/render.h"

namespace sinc_py {

void bind_render(py::module_& mod) {
  mod.def("write_png_strip", [](const sinc::Motion& m, const py::object& path, int frames, int cell, const std::string& title,
                                 const std::vector<int>& frame_indices, const std::vector<std::string>& labels,
                                 const std::vector<std::tuple<int, double, double, std::string>>& bars) {
    if (frames < 1 || frames > 64) throw sinc::Error("frames: must be in [1, 64]");
    if (cell < 32 || cell > 1024) throw sinc::Error("cell: must be in [32, 1024]");
    if (frame_indices.size() > 64) throw sinc::Error("frame_indices: at most 64");
    sinc::StripParams p;
    p.frames = frames;
    p.cell = cell;
    p.title = title;
    p.frame_indices = frame_indices;
    p.cell_labels = labels;
    for (const auto& [track, start, end, label] : bars) p.bars.push_back({track, start, end, label});
    const std::string out = py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
    py::gil_scoped_release release;
    m.validate("motion");
    sinc::write_png_strip(m, out, p);
  }, py::arg("motion"), py::arg("path"), py::arg("frames") = 8, py::arg("cell") = 160, py::arg("title") = "",
     py::arg("frame_indices") = std::vector<int>(), py::arg("labels") = std::vector<std::string>(),
     py::arg("bars") = std::vector<std::tuple<int, double, double, std::string>>(),
     "Writes a PNG strip: evenly spaced frames (or frame_indices, labelled by `labels`), front and side views;\n"
     "bars (track, start s, end s, label) draw a timeline band underneath.");
}

}  // namespace sinc_py
