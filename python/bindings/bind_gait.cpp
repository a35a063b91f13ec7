// Gait figures, the facing they use, foot-contact labels, foot lock and the training augmentations
// (sinc/gait.h, sinc/foot_contact.h, sinc/locomotion_augment.h, sinc/mirror.h, sinc/amplitude.h,
// sinc/delayed_start.h).
#include "common.h"
#include "sinc/amplitude.h"
#include "sinc/delayed_start.h"
#include "sinc/foot_contact.h"
#include "sinc/mirror.h"
#include "sinc/gait.h"
#include "sinc/locomotion_augment.h"
#include "sinc/metrics.h"
#include "sinc/skeleton.h"

namespace sinc_py {

void bind_gait(py::module_& mod) {
  auto figures_dict = [](const sinc::GaitFigures& g) {
    py::dict d;
    d["stance_slip"] = g.stance_slip;
    d["cadence"] = g.cadence;
    d["thigh_swing_deg"] = g.thigh_swing_deg;
    d["travel_along_facing_m"] = g.travel_along_facing_m;
    d["turn_deg"] = g.turn_deg;
    d["pelvis_speed"] = g.pelvis_speed;
    d["moving_frames"] = g.moving_frames;
    d["seconds"] = g.seconds;
    return d;
  };
  mod.def("gait_figures", [figures_dict](const sinc::Motion& m) {
    sinc::GaitFigures g;
    {
      py::gil_scoped_release release;
      g = sinc::gait_figures(sinc::joint_track_from_motion(m));
    }
    return figures_dict(g);
  }, py::arg("motion"),
     "Do the legs step? stance_slip (lower ankle speed / pelvis speed while moving, median; ~0 planted,\n"
     "1 gliding, nan when never moving), cadence (steps/s), thigh_swing_deg, travel_along_facing_m, turn_deg.");
  mod.def("gait_figures", [figures_dict](const py::object& joints, double fps) {
    const auto a = require_array<double>(joints, "joints", {-1, sinc::kNumBodyJoints, 3});
    sinc::JointTrack t;
    t.fps = fps;
    t.frames = static_cast<int>(a.shape(0));
    t.joints = sinc::kNumBodyJoints;
    for (py::ssize_t i = 0; i < a.shape(0) * sinc::kNumBodyJoints; ++i)
      t.xyz.emplace_back(a.data()[i * 3], a.data()[i * 3 + 1], a.data()[i * 3 + 2]);
    sinc::GaitFigures g;
    {
      py::gil_scoped_release release;
      g = sinc::gait_figures(t);
    }
    return figures_dict(g);
  }, py::arg("joints"), py::arg("fps"),
     "The same figures for world joint positions (T, 22, 3), SMPL order, Z up, e.g. a retargeted rig's bones.");
  mod.def("facing_headings", [](const sinc::Motion& m) {
    std::vector<double> h(static_cast<size_t>(m.frames()));
    {
      py::gil_scoped_release release;
      const sinc::JointTrack track = sinc::joint_track_from_motion(m);
      for (int f = 0; f < track.frames; ++f) h[static_cast<size_t>(f)] = sinc::joint_track_heading(track, f);
    }
    return to_numpy(std::move(h), {m.frames()});
  }, py::arg("motion"),
     "(T,) the body's facing per frame (radians, atan2(y, x) of up x (right - left) over hips and\n"
     "shoulders): the facing the gait figures use.");
  mod.def("foot_contact_labels", [](const sinc::Motion& m) {
    std::vector<float> c;
    {
      py::gil_scoped_release release;
      c = sinc::foot_contact_labels(sinc::joint_track_from_motion(m));
    }
    return to_numpy(std::move(c), {m.frames(), sinc::kNumContacts});
  }, py::arg("motion"), "(T, 4) 0/1 contacts of left ankle, right ankle, left foot, right foot (height and speed).");
  mod.def("foot_lock", [](const sinc::Motion& m, const py::object& contacts_in) {
    CArray<float> c = require_array<float>(contacts_in, "contacts", {m.frames(), sinc::kNumContacts});
    std::vector<float> flat(c.data(), c.data() + c.size());
    py::gil_scoped_release release;
    return sinc::foot_lock(m, flat);
  }, py::arg("motion"), py::arg("contacts"),
     "The motion with each ankle pinned while its contact (T, 4) exceeds 0.5 (two-bone leg IK, blended).");
  mod.def("bent_onto_circle", [](const sinc::Motion& m, double degrees_per_second) {
    py::gil_scoped_release release;
    return sinc::bent_onto_circle(m, degrees_per_second);
  }, py::arg("motion"), py::arg("degrees_per_second"),
     "The motion turned progressively about Z (positive = left), pivoting on the lower ankle: the walks\n"
     "in a circle that training's --augment-locomotion makes from walks.");
  mod.def("straightened", [](const sinc::Motion& m) {
    py::gil_scoped_release release;
    return sinc::straightened(m);
  }, py::arg("motion"),
     "The motion turned back frame by frame by its own stride-smoothed heading, pivoting on the lower\n"
     "ankle: the straight jogs "
     "that training's --straight-jogs makes from the data's jogs in a circle.");
  mod.def("mirrored", [](const sinc::Motion& m) {
    py::gil_scoped_release release;
    return sinc::mirrored(m);
  }, py::arg("motion"),
     "The motion done with the other side of the body (left and right swapped, X reflected): the copies\n"
     "training's --mirror adds.");
  mod.def("amplitude_scaled", [](const sinc::Motion& m, const sinc::AmplitudeScales& scales) {
    py::gil_scoped_release release;
    return sinc::amplitude_scaled(m, scales);
  }, py::arg("motion"), py::arg("scales"),
     "The motion with each body group's swing from its first pose scaled (scales: legs, trunk, left\n"
     "arm, right arm; 1 keeps it), the lowest joint of each frame kept at its height: the views\n"
     "training's --amplitude makes.");
  mod.def("delayed_start", [](const sinc::Motion& m, int frames) {
    py::gil_scoped_release release;
    return sinc::delayed_start(m, frames);
  }, py::arg("motion"), py::arg("frames"),
     "The motion with its first frame (pose and root) held `frames` times before it: the views\n"
     "training's --delay-start makes.");
  mod.def("mirrored_text", &sinc::mirrored_text, py::arg("text"), "The sentence with 'left' and 'right' swapped.");
  mod.def("looped_gait", [](const sinc::Motion& m, double seconds, double min_cycle_seconds) {
    py::gil_scoped_release release;
    const sinc::GaitCycle cycle = sinc::best_gait_cycle(m, min_cycle_seconds);
    return std::make_tuple(sinc::looped_gait(m, cycle, seconds), cycle.a, cycle.b, cycle.error);
  }, py::arg("motion"), py::arg("seconds"), py::arg("min_cycle_seconds") = sinc::kMinGaitCycleSeconds,
     "(motion, a, b, seam_error_m): the motion extended to `seconds` by repeating frames a..b-1, its\n"
     "best-matching gait cycle (what training's --loop-gaits adds for short runs).");
}

}  // namespace sinc_py
