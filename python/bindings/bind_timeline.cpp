// Timelines: entries {text, start, end, track, parts} -> one continuous motion (sinc/timeline.h).
#include "common.h"
#include "parts_convert.h"
#include "sinc/model_timeline.h"

namespace sinc_py {

namespace {
std::vector<sinc::TimelineEntry> entries_from(const py::list& items) {
  std::vector<sinc::TimelineEntry> out;
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string where = "entries[" + std::to_string(i) + "]";
    if (!py::isinstance<py::dict>(items[i])) throw sinc::Error(where + ": must be a dict with text, start, end");
    py::dict d = items[i].cast<py::dict>();
    for (const char* key : {"text", "start", "end"})
      if (!d.contains(key)) throw sinc::Error(where + ": missing '" + key + "'");
    for (auto item : d) {
      const std::string k = py::str(item.first);
      if (k != "text" && k != "start" && k != "end" && k != "track" && k != "parts")
        throw sinc::Error(where + ": unknown key '" + k + "' (use text, start, end, track, parts)");
    }
    sinc::TimelineEntry e;
    try {
      e.text = d["text"].cast<std::string>();
      e.start = d["start"].cast<double>();
      e.end = d["end"].cast<double>();
      if (d.contains("track")) e.track = d["track"].cast<int>();
    } catch (const py::cast_error&) {
      throw sinc::Error(where + ": text must be a string, start/end numbers, track an integer");
    }
    if (d.contains("parts") && !d["parts"].is_none()) e.parts = parts_from_object(d["parts"], where + ".parts");
    out.push_back(std::move(e));
  }
  return out;
}

py::list intervals_to_python(const std::vector<sinc::TimelineInterval>& intervals) {
  py::list out;
  for (const auto& iv : intervals) out.append(py::make_tuple(iv.start, iv.end, iv.active));
  return out;
}
}  // namespace

void bind_timeline(py::module_& mod) {
  mod.attr("MAX_TIMELINE_SECONDS") = sinc::kMaxTimelineSeconds;
  mod.def("timeline_tracks", [](const py::list& entries) {
    std::vector<int> tracks;
    for (const auto& e : sinc::timeline_with_tracks(entries_from(entries))) tracks.push_back(e.track);
    return tracks;
  }, py::arg("entries"),
     "Each entry's track: its own, else the lowest track free over its span (sinc::timeline_with_tracks).");
  mod.def("timeline_intervals", [](const py::list& entries, double seconds) {
    return intervals_to_python(sinc::timeline_intervals(entries_from(entries), seconds));
  }, py::arg("entries"), py::arg("seconds"),
     "(start, end, [active entry indices]) where the set of active entries is constant.");
  mod.def("generate_timeline", [](const sinc::Model& model, const py::list& entries_in, double seconds, int samples,
                                  uint64_t seed, bool mean, bool foot_lock, double blend_seconds, bool allow_unknown) {
    const auto entries = entries_from(entries_in);
    sinc::TimelineGenerateParams p;
    p.timeline.seconds = seconds;
    p.timeline.seed = seed;
    if (blend_seconds >= 0) p.timeline.blend_seconds = blend_seconds;
    p.samples = samples;
    p.mean = mean;
    p.foot_lock = foot_lock;
    p.allow_unknown = allow_unknown;
    std::vector<sinc::TimelineResult> results;
    {
      py::gil_scoped_release release;
      results = sinc::generate_timeline(model, entries, p);
    }
    py::list out;
    for (auto& r : results) {
      py::dict d;
      d["motion"] = r.motion;
      d["intervals"] = intervals_to_python(r.intervals);
      py::list parts;
      for (const auto& s : r.parts) parts.append(sinc::part_set_names(s));
      d["parts"] = parts;
      d["windows"] = r.generated_windows;
      out.append(d);
    }
    return out;
  }, py::arg("model"), py::arg("entries"), py::arg("seconds") = 0.0, py::arg("samples") = 1, py::arg("seed") = 0,
     py::arg("mean") = false, py::arg("foot_lock") = true, py::arg("blend_seconds") = -1.0,
     py::arg("allow_unknown") = false,
     "One continuous motion per sample for a timeline of entries (dicts: text, start, end, track, parts).");
}

}  // namespace sinc_py
