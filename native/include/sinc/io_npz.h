// AMASS-style .npz read/write: poses (T, 66 or more) axis-angle, trans (T, 3), mocap_framerate.
// Reads stored and deflate-compressed members (numpy.savez / savez_compressed), float32/float64,
// little-endian, C order. Writes an uncompressed zip numpy.load reads.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sinc/motion.h"

namespace sinc {

// A numeric array from an .npy member, converted to double.
struct NpyArray {
  std::vector<size_t> shape;
  std::vector<double> data;
};

// All numeric members of an .npz by name (without ".npy"); throws sinc::Error naming the
// file and member on a truncated or corrupt archive.
std::map<std::string, NpyArray> npz_read(const std::string& path);
// Writes float64 arrays (C order) as an .npz; shapes must match data sizes.
void npz_write(const std::string& path, const std::map<std::string, NpyArray>& arrays);

// One .npy file's bytes <-> array (`where` names the source in errors; unsupported dtypes throw).
NpyArray npy_parse(const std::string& bytes, const std::string& where);
std::string npy_serialize(const NpyArray& array);  // float64, C order, npy format 1.0

// Motion <-> AMASS npz. Extra pose columns beyond 66 (SMPL-H/X hands) are ignored on read,
// except exactly 72 columns, read as SMPL's 24 joints (what save_npz writes for a 24-joint
// motion). poses may also be (T, J, 3). The rate is `mocap_framerate` (or `mocap_frame_rate`).
// Missing members, shape mismatches and non-finite values throw sinc::Error naming the file.
Motion load_npz(const std::string& path);
void save_npz(const Motion& m, const std::string& path);

}  // namespace sinc
