// Spatial composition of two motions by body parts (DESIGN §2).
#include "common.h"
#include "parts_convert.h"
#include "sinc/compose.h"
#include "sinc/labeler.h"

namespace sinc_py {

void bind_compose(py::module_& mod) {
  mod.def("compose", [](const sinc::Motion& a, const sinc::Motion& b, const py::object& parts_a,
                        const py::object& parts_b, const std::string& trim) {
    if (trim != "start" && trim != "centered") throw sinc::Error("trim: must be 'start' or 'centered', got '" + trim + "'");
    const sinc::PartSet pa = parts_from_object(parts_a, "parts_a");
    const sinc::PartSet pb = parts_from_object(parts_b, "parts_b");
    if (pa.empty()) throw sinc::Error("parts_a: select at least one body part");
    if (pb.empty()) throw sinc::Error("parts_b: select at least one body part");
    sinc::ComposeResult r;
    {
      py::gil_scoped_release release;
      a.validate("motion a");
      b.validate("motion b");
      r = sinc::compose_motions(a, pa, b, pb, trim == "start" ? sinc::TRIM_FROM_START : sinc::TRIM_CENTERED);
    }
    py::dict info;
    info["swapped"] = r.swapped;
    info["base_parts"] = parts_to_dict(r.base_parts);
    info["overlay_parts"] = parts_to_dict(r.overlay_parts);
    info["joint_source"] = r.joint_source;
    return py::make_tuple(std::move(r.motion), info);
  }, py::arg("a"), py::arg("b"), py::arg("parts_a"), py::arg("parts_b"), py::arg("trim") = "start",
     "Composites a and b by body parts (reference algorithm). Returns (motion, info).");
  mod.def("parts_compatible", [](const py::object& a, const py::object& b) {
    return sinc::parts_compatible(parts_from_object(a, "a"), parts_from_object(b, "b"));
  }, py::arg("a"), py::arg("b"), "True when two part selections are disjoint and non-empty.");
}

}  // namespace sinc_py
