// Part selections across the boundary: Python dict {name: bool} or iterable of names <-> PartSet.
#pragma once
#include "common.h"
#include "sinc/parts.h"

namespace sinc_py {

inline py::dict parts_to_dict(sinc::PartSet s) {
  py::dict d;
  for (int i = 0; i < sinc::kNumParts; ++i) d[sinc::part_names()[i]] = s.has(static_cast<sinc::BodyPart>(i));
  return d;
}

// A dict value: a bool, or a labeler score in [0, 1] (involved at >= 0.5, as sinc.label_parts says).
inline bool involved(const py::object& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    const double score = value.cast<double>();
    if (!(score >= 0.0 && score <= 1.0))
      throw sinc::Error(name + ": a part score must be in [0, 1], got " + std::to_string(score));
    return score >= 0.5;
  }
  throw sinc::Error(name + ": a part's value must be a bool or a score in [0, 1]");
}

// Accepts {"left_arm": True, ...} or scores {"left_arm": 0.9, ...} (missing names = False) or ["left_arm", "torso"].
inline sinc::PartSet parts_from_object(const py::handle& obj, const std::string& name) {
  sinc::PartSet s;
  if (py::isinstance<py::str>(obj))
    throw sinc::Error(name + ": expected a dict of part -> bool or a list of part names, got a string");
  if (py::isinstance<py::dict>(obj)) {
    for (auto item : py::reinterpret_borrow<py::dict>(obj)) {
      if (!py::isinstance<py::str>(item.first)) throw sinc::Error(name + ": part names must be strings");
      const auto part = sinc::part_from_name(item.first.cast<std::string>());
      s.set(part, involved(py::reinterpret_borrow<py::object>(item.second), name));
    }
    return s;
  }
  py::iterator it;
  try {
    it = py::iter(obj);
  } catch (const py::error_already_set&) {
    throw sinc::Error(name + ": expected a dict of part -> bool or a list of part names");
  }
  for (auto item : obj) {
    if (!py::isinstance<py::str>(item)) throw sinc::Error(name + ": part names must be strings");
    s.set(sinc::part_from_name(item.cast<std::string>()));
  }
  return s;
}

}  // namespace sinc_py
