// DeepMimic JSON clips -> SourceMotion (sinc/io_deepmimic.h).
#include "sinc/io_deepmimic.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sinc/error.h"

namespace sinc {
namespace {

using nlohmann::json;

json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check(in.good(), path + ": cannot open DeepMimic file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::exception& e) {
    throw Error(path + ": not valid JSON (" + e.what() + ")");
  }
}

double number(const json& j, const char* key, const std::string& where) {
  check(j.is_object() && j.contains(key) && j[key].is_number(), where + ": field '" + key + "' missing or not a number");
  const double v = j[key].get<double>();
  check(std::isfinite(v), where + ": field '" + key + "' is not finite");
  return v;
}

Mat3 quaternion(const std::vector<double>& f, size_t at) {
  const Eigen::Quaterniond q(f[at], f[at + 1], f[at + 2], f[at + 3]);  // w, x, y, z
  check(q.norm() > 1e-6, "zero quaternion at value " + std::to_string(at));
  return q.normalized().toRotationMatrix();
}

}  // namespace

int DeepMimicCharacter::dofs_per_frame() const {
  int n = 7;
  for (JointType t : types) n += t == SPHERICAL ? 4 : t == REVOLUTE ? 1 : 0;
  return n;
}

DeepMimicCharacter read_deepmimic_character(const std::string& path) {
  const json doc = parse_file(path);
  check(doc.is_object() && doc.contains("Skeleton") && doc["Skeleton"].contains("Joints") &&
            doc["Skeleton"]["Joints"].is_array(),
        path + ": no Skeleton.Joints array");
  DeepMimicCharacter c;
  const json& joints = doc["Skeleton"]["Joints"];
  check(!joints.empty() && joints.size() <= 256, path + ": Skeleton.Joints must hold 1 to 256 joints");
  for (size_t i = 0; i < joints.size(); ++i) {
    const json& j = joints[i];
    const std::string where = path + ": joint " + std::to_string(i);
    check(j.is_object() && j.contains("Name") && j["Name"].is_string() && j.contains("Type") && j["Type"].is_string(),
          where + ": needs a Name and a Type");
    check(static_cast<size_t>(number(j, "ID", where)) == i, where + ": IDs must run 0, 1, 2, ...");
    const int parent = static_cast<int>(number(j, "Parent", where));
    check(parent < static_cast<int>(i) && (parent >= 0 || i == 0), where + ": parent must come before it");
    for (const char* theta : {"AttachThetaX", "AttachThetaY", "AttachThetaZ"})
      check(!j.contains(theta) || number(j, theta, where) == 0.0, where + ": rotated attachments are not supported");
    const std::string type = j["Type"].get<std::string>();
    DeepMimicCharacter::JointType t;
    if (i == 0) t = DeepMimicCharacter::ROOT;
    else if (type == "spherical") t = DeepMimicCharacter::SPHERICAL;
    else if (type == "revolute") t = DeepMimicCharacter::REVOLUTE;
    else if (type == "fixed") t = DeepMimicCharacter::FIXED;
    else throw Error(where + ": unknown joint type '" + type + "'");
    c.names.push_back(j["Name"].get<std::string>());
    c.parents.push_back(parent);
    c.offsets.emplace_back(number(j, "AttachX", where), number(j, "AttachY", where), number(j, "AttachZ", where));
    c.types.push_back(t);
  }
  return c;
}

SourceMotion read_deepmimic(const std::string& motion_path, const DeepMimicCharacter& c, double fps) {
  check(std::isfinite(fps) && fps > 0 && fps <= 1000, motion_path + ": fps must be in (0, 1000]");
  const json doc = parse_file(motion_path);
  check(doc.is_object() && doc.contains("Frames") && doc["Frames"].is_array(), motion_path + ": no Frames array");
  const json& frames = doc["Frames"];
  check(frames.size() >= 2, motion_path + ": needs at least 2 frames, has " + std::to_string(frames.size()));
  const int width = 1 + c.dofs_per_frame();
  const size_t J = c.names.size();
  // Extra points: toes on the ankles, a head on the neck.
  std::vector<std::pair<int, Vec3>> extras;
  std::vector<std::string> extra_names;
  for (size_t j = 0; j < J; ++j) {
    if (c.names[j].find("ankle") != std::string::npos) {
      extras.emplace_back(static_cast<int>(j), Vec3(0.12, -0.05, 0.0));
      extra_names.push_back(c.names[j] + "/toe");
    } else if (c.names[j] == "neck") {
      extras.emplace_back(static_cast<int>(j), Vec3(0.0, 0.10, 0.0));
      extra_names.push_back("neck/head");
    }
  }
  const size_t points = J + extras.size();

  // Forward kinematics of every source frame, and its start time.
  std::vector<std::vector<Vec3>> pose(frames.size(), std::vector<Vec3>(points));
  std::vector<double> start(frames.size(), 0.0);
  std::vector<Mat3> G(J);
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string where = motion_path + ": frame " + std::to_string(k);
    check(frames[k].is_array() && static_cast<int>(frames[k].size()) == width,
          where + ": expected " + std::to_string(width) + " numbers, found " +
              (frames[k].is_array() ? std::to_string(frames[k].size()) : std::string("no array")));
    std::vector<double> f(width);
    for (int i = 0; i < width; ++i) {
      check(frames[k][i].is_number(), where + ": value " + std::to_string(i) + " is not a number");
      f[i] = frames[k][i].get<double>();
      check(std::isfinite(f[i]) && std::fabs(f[i]) < 1e6, where + ": value " + std::to_string(i) + " is not finite");
    }
    if (k + 1 < frames.size()) {
      check(f[0] > 0 && f[0] <= 10, where + ": duration must be in (0, 10] s");
      start[k + 1] = start[k] + f[0];
    }
    size_t at = 1;
    std::vector<Vec3>& P = pose[k];
    try {
      for (size_t j = 0; j < J; ++j) {
        Mat3 L = Mat3::Identity();
        if (c.types[j] == DeepMimicCharacter::ROOT) {
          P[j] = Vec3(f[at], f[at + 1], f[at + 2]);
          L = quaternion(f, at + 3);
          at += 7;
        } else if (c.types[j] == DeepMimicCharacter::SPHERICAL) {
          L = quaternion(f, at);
          at += 4;
        } else if (c.types[j] == DeepMimicCharacter::REVOLUTE) {
          L = Eigen::AngleAxisd(f[at], Vec3::UnitZ()).toRotationMatrix();
          at += 1;
        }
        if (c.parents[j] < 0) {
          G[j] = L;
        } else {
          G[j] = G[c.parents[j]] * L;
          P[j] = P[c.parents[j]] + G[c.parents[j]] * c.offsets[j];
        }
      }
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    for (size_t e = 0; e < extras.size(); ++e) P[J + e] = P[extras[e].first] + G[extras[e].first] * extras[e].second;
  }

  SourceMotion sm;
  sm.path = motion_path;
  sm.fps = fps;
  sm.skeleton.names = c.names;
  sm.skeleton.parents = c.parents;
  for (size_t e = 0; e < extras.size(); ++e) {
    sm.skeleton.names.push_back(extra_names[e]);
    sm.skeleton.parents.push_back(extras[e].first);
  }
  // Uniform samples over [0, last frame's start], positions interpolated linearly.
  const double length = start.back();
  sm.frames = static_cast<int>(std::floor(length * fps + 1e-9)) + 1;
  sm.positions.resize(static_cast<size_t>(sm.frames) * points);
  size_t k = 0;
  for (int t = 0; t < sm.frames; ++t) {
    const double time = t / fps;
    while (k + 2 < start.size() && start[k + 1] <= time) ++k;
    const double span = start[k + 1] - start[k];
    const double u = std::clamp((time - start[k]) / span, 0.0, 1.0);
    for (size_t j = 0; j < points; ++j)
      sm.positions[static_cast<size_t>(t) * points + j] = (1 - u) * pose[k][j] + u * pose[k + 1][j];
  }
  return sm;
}

}  // namespace sinc
