// .npz: npy headers, zip (stored + deflate), Motion <-> AMASS round trips, numpy interop
// (when Debian's python3-numpy is there) and broken archives.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "sinc/error.h"
#include "sinc/io_npz.h"
#include "io/zip.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  fs::path d = fs::temp_directory_path() / ("sinc_test_io_npz_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string scratch(const std::string& name) { return (scratch_dir() / name).string(); }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
void write_bytes(const std::string& path, const std::string& b) { std::ofstream(path, std::ios::binary) << b; }

sinc::Motion random_motion(int frames, int joints, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  sinc::Motion m(frames, 30.0, joints);
  for (double& v : m.poses) v = u(rng);
  for (double& v : m.trans) v = u(rng);
  return m;
}

template <class F>
void expect_error_at(int line, F f, std::initializer_list<std::string> pieces) {
  SCOPED_TRACE("expect_error at line " + std::to_string(line));
  sinc_test::expect_error_with(f, pieces);
}
#define expect_error(...) expect_error_at(__LINE__, __VA_ARGS__)

// A hand-made npy (any descr / header text) for exercising the parser.
std::string npy_bytes(const std::string& dict, const std::string& data) {
  std::string header = dict;
  while ((10 + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  return out + header + data;
}

template <class T>
std::string raw_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A zip whose members are raw-deflate compressed (method 8), as numpy.savez_compressed makes.
std::string deflate_zip(const std::vector<sinc::zip::Member>& members) {
  auto put16 = [](std::string& b, uint16_t v) { b.push_back(char(v & 0xff)); b.push_back(char(v >> 8)); };
  auto put32 = [&](std::string& b, uint32_t v) { put16(b, uint16_t(v & 0xffff)); put16(b, uint16_t(v >> 16)); };
  std::string out, central;
  for (const auto& m : members) {
    z_stream zs{};
    EXPECT_EQ(deflateInit2(&zs, 9, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
    std::string packed(deflateBound(&zs, m.data.size()) + 16, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(m.data.data()));
    zs.avail_in = static_cast<uInt>(m.data.size());
    zs.next_out = reinterpret_cast<Bytef*>(&packed[0]);
    zs.avail_out = static_cast<uInt>(packed.size());
    EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
    packed.resize(zs.total_out);
    deflateEnd(&zs);
    const uint32_t crc = sinc::zip::crc32_of(m.data), offset = static_cast<uint32_t>(out.size());
    put32(out, 0x04034b50); put16(out, 20); put16(out, 0); put16(out, 8); put16(out, 0); put16(out, 0x21);
    put32(out, crc); put32(out, uint32_t(packed.size())); put32(out, uint32_t(m.data.size()));
    put16(out, uint16_t(m.name.size())); put16(out, 0);
    out += m.name + packed;
    put32(central, 0x02014b50); put16(central, 20); put16(central, 20); put16(central, 0); put16(central, 8);
    put16(central, 0); put16(central, 0x21); put32(central, crc); put32(central, uint32_t(packed.size()));
    put32(central, uint32_t(m.data.size())); put16(central, uint16_t(m.name.size()));
    for (int k = 0; k < 4; ++k) put16(central, 0);
    put32(central, 0); put32(central, offset);
    central += m.name;
  }
  const uint32_t cd = static_cast<uint32_t>(out.size());
  out += central;
  put32(out, 0x06054b50); put16(out, 0); put16(out, 0); put16(out, uint16_t(members.size()));
  put16(out, uint16_t(members.size())); put32(out, uint32_t(central.size())); put32(out, cd); put16(out, 0);
  return out;
}

bool have_numpy() {
  static const int rc = std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1");
  return rc == 0;
}

int run_python(const std::string& script) {
  const std::string path = scratch("script.py");
  write_bytes(path, script);
  return std::system(("/usr/bin/python3 " + path).c_str());
}

}  // namespace

TEST(Npy, SerializeParseRoundTripAndHeaderAlignment) {
  for (const std::vector<size_t>& shape : std::vector<std::vector<size_t>>{{}, {5}, {2, 3}, {2, 0}, {2, 3, 4}}) {
    sinc::NpyArray a;
    a.shape = shape;
    size_t n = 1;
    for (size_t d : shape) n *= d;
    for (size_t k = 0; k < n; ++k) a.data.push_back(std::sin(0.37 * k) * 1e3);
    const std::string b = sinc::npy_serialize(a);
    EXPECT_EQ(b.compare(0, 6, "\x93NUMPY"), 0);
    EXPECT_EQ((b.size() - n * 8) % 64, 0u);  // data starts on a 64-byte boundary, as numpy writes
    const sinc::NpyArray back = sinc::npy_parse(b, "test");
    EXPECT_EQ(back.shape, shape);
    EXPECT_EQ(back.data, a.data);
  }
}

TEST(Npy, DtypesByteOrderAndFortranOrder) {
  const std::vector<float> f{1.5f, -2.25f, 3.0f, 4.0f, 5.0f, 6.0f};
  auto a = sinc::npy_parse(npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", raw_of(f)), "f4");
  EXPECT_EQ(a.data, std::vector<double>({1.5, -2.25, 3, 4, 5, 6}));
  const std::vector<int64_t> i8{-7, 1LL << 40};
  a = sinc::npy_parse(npy_bytes("{'descr': '<i8', 'fortran_order': False, 'shape': (2,), }", raw_of(i8)), "i8");
  EXPECT_EQ(a.data, std::vector<double>({-7.0, std::ldexp(1.0, 40)}));
  const std::vector<int32_t> i4{-3, 9};
  a = sinc::npy_parse(npy_bytes("{'descr': '<i4', 'fortran_order': False, 'shape': (2,), }", raw_of(i4)), "i4");
  EXPECT_EQ(a.data, std::vector<double>({-3.0, 9.0}));
  // Big-endian float64 2.0 = 40 00 00 00 00 00 00 00.
  a = sinc::npy_parse(npy_bytes("{'descr': '>f8', 'fortran_order': False, 'shape': (), }", std::string("\x40\0\0\0\0\0\0\0", 8)), "be");
  EXPECT_EQ(a.data, std::vector<double>({2.0}));
  // Fortran order (2,3): memory holds columns; C order back.
  const std::vector<double> fo{1, 4, 2, 5, 3, 6};
  a = sinc::npy_parse(npy_bytes("{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3), }", raw_of(fo)), "fortran");
  EXPECT_EQ(a.data, std::vector<double>({1, 2, 3, 4, 5, 6}));
}

TEST(Npy, BrokenHeaders) {
  const std::string d8 = raw_of(std::vector<double>{1, 2, 3});
  expect_error([&] { sinc::npy_parse("NUMPY", "m"); }, {"m", "bad magic"});
  expect_error([&] { sinc::npy_parse(npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }", d8), "m"); },
               {"m", "truncated"});
  expect_error([&] { sinc::npy_parse(npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", d8), "m"); },
               {"m", "bytes"});
  expect_error([&] { sinc::npy_parse(npy_bytes("{'descr': '<U3', 'fortran_order': False, 'shape': (1,), }", "abcdefghijkl"), "m"); },
               {"m", "not numeric"});
  expect_error([&] { sinc::npy_parse(npy_bytes("{'descr': '<f8', 'shape': (3,), }", d8), "m"); }, {"fortran_order"});
  expect_error([&] { sinc::npy_parse(npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': 3, }", d8), "m"); }, {"shape"});
  std::string cut = npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }", d8);
  expect_error([&] { sinc::npy_parse(cut.substr(0, 40), "m"); }, {"truncated .npy header"});
}

TEST(Npz, WriteReadArrays) {
  std::map<std::string, sinc::NpyArray> arrays;
  arrays["a"] = {{2, 2}, {1, 2, 3, 4}};
  arrays["scalar"] = {{}, {42.5}};
  const std::string path = scratch("arrays.npz");
  sinc::npz_write(path, arrays);
  const auto back = sinc::npz_read(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.at("a").data, arrays["a"].data);
  EXPECT_EQ(back.at("scalar").shape.size(), 0u);
  EXPECT_EQ(back.at("scalar").data[0], 42.5);
  expect_error([&] { sinc::npz_write(scratch("bad.npz"), {{"x", sinc::NpyArray{{3}, {1, 2}}}}); }, {"'x'", "shape"});
}

TEST(Npz, MotionRoundTrip22And24Joints) {
  for (int joints : {22, 24}) {
    const sinc::Motion m = random_motion(37, joints, 7 + joints);
    const std::string path = scratch("motion" + std::to_string(joints) + ".npz");
    sinc::save_npz(m, path);
    const sinc::Motion back = sinc::load_npz(path);
    EXPECT_EQ(back.num_joints, joints);
    ASSERT_EQ(back.frames(), 37);
    EXPECT_DOUBLE_EQ(back.fps, 30.0);
    double worst = 0;
    for (size_t k = 0; k < m.poses.size(); ++k) worst = std::max(worst, std::abs(m.poses[k] - back.poses[k]));
    for (size_t k = 0; k < m.trans.size(); ++k) worst = std::max(worst, std::abs(m.trans[k] - back.trans[k]));
    EXPECT_LT(worst, 1e-5);
    const auto arrays = sinc::npz_read(path);
    EXPECT_EQ(arrays.at("poses").shape, std::vector<size_t>({37, size_t(joints * 3)}));
    EXPECT_EQ(arrays.at("trans").shape, std::vector<size_t>({37, 3}));
    EXPECT_TRUE(arrays.at("mocap_framerate").shape.empty());
  }
}

TEST(Npz, DeflateMembersAndSmplhColumns) {
  // An AMASS SMPL-H-like file: float32 poses (T, 156), gender as a string (skipped).
  const int T = 9;
  std::vector<float> poses(T * 156), trans(T * 3);
  for (size_t k = 0; k < poses.size(); ++k) poses[k] = 0.001f * static_cast<float>(k % 997);
  for (size_t k = 0; k < trans.size(); ++k) trans[k] = 0.5f * static_cast<float>(k);
  std::vector<sinc::zip::Member> members = {
      {"poses.npy", npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (9, 156), }", raw_of(poses))},
      {"trans.npy", npy_bytes("{'descr': '<f4', 'fortran_order': False, 'shape': (9, 3), }", raw_of(trans))},
      {"gender.npy", npy_bytes("{'descr': '<U6', 'fortran_order': False, 'shape': (), }", std::string(24, 'm'))},
      {"mocap_framerate.npy", npy_bytes("{'descr': '<f8', 'fortran_order': False, 'shape': (), }", raw_of(std::vector<double>{120.0}))},
  };
  const std::string path = scratch("deflate.npz");
  write_bytes(path, deflate_zip(members));
  const sinc::Motion m = sinc::load_npz(path);
  EXPECT_EQ(m.num_joints, 22);
  ASSERT_EQ(m.frames(), T);
  EXPECT_DOUBLE_EQ(m.fps, 120.0);
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 66; ++k) ASSERT_FLOAT_EQ(static_cast<float>(m.poses[t * 66 + k]), poses[t * 156 + k]);
  EXPECT_FLOAT_EQ(static_cast<float>(m.trans[5]), trans[5]);
  EXPECT_EQ(sinc::npz_read(path).count("gender"), 0u);
}

TEST(Npz, BrokenArchives) {
  const std::string good_path = scratch("good.npz");
  sinc::save_npz(random_motion(10, 22, 3), good_path);
  const std::string good = read_bytes(good_path);
  const std::string bad = scratch("bad.npz");

  write_bytes(bad, "");
  expect_error([&] { sinc::load_npz(bad); }, {bad, "not a zip"});
  write_bytes(bad, std::string(1000, 'x'));
  expect_error([&] { sinc::load_npz(bad); }, {bad, "end-of-central-directory"});
  expect_error([&] { sinc::load_npz(scratch("missing.npz")); }, {"missing.npz", "cannot open"});

  // Every truncation is an error, never a crash.
  for (size_t cut = 0; cut < good.size(); cut += 97) {
    write_bytes(bad, good.substr(0, cut));
    EXPECT_THROW(sinc::load_npz(bad), sinc::Error) << "cut at " << cut;
  }
  // A flipped data byte breaks the CRC.
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x55);  // inside the poses data
  write_bytes(bad, flipped);
  expect_error([&] { sinc::load_npz(bad); }, {bad, "CRC"});
  // A corrupt deflate stream.
  std::vector<sinc::zip::Member> members = {{"poses.npy", sinc::npy_serialize({{2, 66}, std::vector<double>(132, 0.1)})}};
  std::string z = deflate_zip(members);
  for (size_t k = 40; k < 60; ++k) z[k] = static_cast<char>(0xff);
  write_bytes(bad, z);
  expect_error([&] { sinc::npz_read(bad); }, {bad, "poses.npy"});

  auto write_members = [&](std::map<std::string, sinc::NpyArray> a) { sinc::npz_write(bad, a); };
  const sinc::NpyArray poses{{4, 66}, std::vector<double>(4 * 66, 0.1)};
  const sinc::NpyArray trans{{4, 3}, std::vector<double>(12, 0.0)};
  const sinc::NpyArray fps{{}, {30.0}};
  write_members({{"trans", trans}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "missing 'poses'", "trans"});
  write_members({{"poses", poses}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "missing 'trans'"});
  write_members({{"poses", poses}, {"trans", trans}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "mocap_framerate"});
  write_members({{"poses", poses}, {"trans", {{3, 3}, std::vector<double>(9, 0.0)}}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "4 frames", "'trans' has 3"});
  write_members({{"poses", {{4, 60}, std::vector<double>(240, 0.0)}}, {"trans", trans}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "60 columns"});
  write_members({{"poses", {{0, 66}, {}}}, {"trans", {{0, 3}, {}}}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "no frames"});
  write_members({{"poses", poses}, {"trans", trans}, {"mocap_framerate", {{}, {-5.0}}}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "> 0"});
  sinc::NpyArray nan_poses = poses;
  nan_poses.data[66 * 2 + 5] = std::nan("");
  write_members({{"poses", nan_poses}, {"trans", trans}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "non-finite", "frame 2", "column 5"});
  sinc::NpyArray inf_trans = trans;
  inf_trans.data[4] = INFINITY;
  write_members({{"poses", poses}, {"trans", inf_trans}, {"mocap_framerate", fps}});
  expect_error([&] { sinc::load_npz(bad); }, {bad, "'trans'", "frame 1"});
  // A string-typed 'poses' is named as unusable, not silently missing.
  write_bytes(bad, sinc::zip::write_archive({{"poses.npy", npy_bytes("{'descr': '<U3', 'fortran_order': False, 'shape': (1,), }", std::string(12, 'a'))},
                                             {"trans.npy", sinc::npy_serialize(trans)}}));
  expect_error([&] { sinc::load_npz(bad); }, {bad, "'poses' unusable", "<U3"});
  // Zip64 end record locator.
  std::string z64 = good;
  const size_t eocd = z64.size() - 22;
  std::string locator("\x50\x4b\x06\x07", 4);
  locator += std::string(16, '\0');
  z64.insert(eocd, locator);
  write_bytes(bad, z64);
  expect_error([&] { sinc::load_npz(bad); }, {bad, "zip64"});
  // Unwritable destination.
  expect_error([&] { sinc::save_npz(random_motion(2, 22, 1), "/nonexistent-dir/x.npz"); }, {"/nonexistent-dir/x.npz"});
}

TEST(NpzNumpy, NumpyLoadsOurFilesAndWeLoadNumpyFiles) {
  if (!have_numpy()) GTEST_SKIP() << "/usr/bin/python3 with numpy not available";
  const sinc::Motion m = random_motion(25, 22, 11);
  const std::string ours = scratch("ours.npz"), check = scratch("check.txt");
  sinc::save_npz(m, ours);
  ASSERT_EQ(run_python("import numpy as np\n"
                       "d = np.load('" + ours + "')\n"
                       "assert d['poses'].shape == (25, 66) and d['poses'].dtype == np.float64\n"
                       "assert d['trans'].shape == (25, 3)\n"
                       "assert float(d['mocap_framerate']) == 30.0\n"
                       "open('" + check + "', 'w').write('%.17g %.17g' % (d['poses'][3, 7], d['trans'][24, 2]))\n"),
            0);
  std::istringstream in(read_bytes(check));
  double p37, t242;
  in >> p37 >> t242;
  EXPECT_EQ(p37, m.poses[3 * 66 + 7]);
  EXPECT_EQ(t242, m.trans[24 * 3 + 2]);

  // numpy.savez (zip64 local extras) and savez_compressed (deflate), AMASS-like members.
  const std::string plain = scratch("np_plain.npz"), packed = scratch("np_packed.npz");
  ASSERT_EQ(run_python("import numpy as np\n"
                       "T = 31\n"
                       "poses = (np.arange(T * 156).reshape(T, 156) % 1000 / 500.0 - 1.0).astype(np.float32)\n"
                       "trans = np.linspace(0, 3, T * 3).reshape(T, 3)\n"
                       "kw = dict(poses=poses, trans=trans, mocap_framerate=np.array(120.0), gender=np.array('female'),\n"
                       "          betas=np.zeros(16), dmpls=np.zeros((T, 8)))\n"
                       "np.savez('" + plain + "', **kw)\n"
                       "np.savez_compressed('" + packed + "', **kw)\n"),
            0);
  for (const std::string& path : {plain, packed}) {
    SCOPED_TRACE(path);
    const sinc::Motion n = sinc::load_npz(path);
    ASSERT_EQ(n.frames(), 31);
    EXPECT_EQ(n.num_joints, 22);
    EXPECT_DOUBLE_EQ(n.fps, 120.0);
    for (int t : {0, 17, 30})
      for (int k : {0, 31, 65}) EXPECT_FLOAT_EQ(static_cast<float>(n.poses[t * 66 + k]), static_cast<float>((t * 156 + k) % 1000 / 500.0 - 1.0));
    EXPECT_NEAR(n.trans[30 * 3 + 2], 3.0, 1e-12);
    EXPECT_EQ(sinc::npz_read(path).at("dmpls").shape, std::vector<size_t>({31, 8}));
  }
}
