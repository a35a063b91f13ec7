// Word-vector store: round trip, fp16 precision, lookups, tokenizer, and clear errors on
// truncated / foreign / corrupt files; plus checks on the shipped store when it is present.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "sinc/error.h"
#include "sinc/labeler.h"
#include "sinc/word_vectors.h"

using sinc::WordVectors;

namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/sinc_wv_" + name + ".bin";
}

WordVectors make_store(int words, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 0.5f);
  std::vector<std::string> names;
  std::vector<float> values;
  for (int i = 0; i < words; ++i) {
    names.push_back("word" + std::to_string(i));
    for (int k = 0; k < WordVectors::kDim; ++k) values.push_back(normal(rng));
  }
  return WordVectors(names, values);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    WordVectors::load(path);
    FAIL() << "loading " << path << " should fail with '" << fragment << "'";
  } catch (const sinc::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "message should name the file: " << e.what();
  }
}

float cosine(const float* a, const float* b) {
  double ab = 0, aa = 0, bb = 0;
  for (int k = 0; k < WordVectors::kDim; ++k) {
    ab += double(a[k]) * b[k];
    aa += double(a[k]) * a[k];
    bb += double(b[k]) * b[k];
  }
  return static_cast<float>(ab / std::sqrt(aa * bb));
}

}  // namespace

TEST(WordVectors, SaveLoadRoundTripKeepsWordsAndHalfPrecisionValues) {
  const WordVectors store = make_store(300, 7);
  const std::string path = temp_path("roundtrip");
  store.save(path);
  const auto loaded = WordVectors::load(path);
  ASSERT_EQ(loaded->size(), 300);
  for (int i = 0; i < store.size(); ++i) {
    ASSERT_EQ(loaded->word(i), store.word(i));
    for (int k = 0; k < WordVectors::kDim; ++k) {
      const float a = store.vector(i)[k], b = loaded->vector(i)[k];
      // fp16 has an 11-bit significand: relative error <= 2^-11 for normal values.
      ASSERT_NEAR(a, b, std::max(std::abs(a) * 4.9e-4f, 6.2e-5f)) << store.word(i) << "[" << k << "]";
    }
  }
  // Words word0..word299: 10 of 5 chars, 90 of 6, 200 of 7, each with a length byte.
  EXPECT_EQ(read_all(path).size(), 8u + 16u + (10u * 6u + 90u * 7u + 200u * 8u) + 300u * 100u * 2u + 4u)
      << "layout: header, length-prefixed words, fp16 vectors, crc";
  std::remove(path.c_str());
}

TEST(WordVectors, LookupIsCaseInsensitiveAndZeroesUnknownWords) {
  WordVectors store({"walk", "wave"}, std::vector<float>(2 * WordVectors::kDim, 0.25f));
  EXPECT_EQ(store.index("walk"), 0);
  EXPECT_EQ(store.index("WAVE"), 1);
  EXPECT_EQ(store.index("stroll"), -1);
  std::vector<float> out(WordVectors::kDim, 9.0f);
  EXPECT_TRUE(store.lookup("Walk", out.data()));
  EXPECT_FLOAT_EQ(out[17], 0.25f);
  EXPECT_FALSE(store.lookup("qwertyuiop", out.data()));
  for (float v : out) ASSERT_EQ(v, 0.0f);
}

TEST(WordVectors, RejectsInconsistentConstruction) {
  EXPECT_THROW(WordVectors({"a", "b"}, std::vector<float>(WordVectors::kDim)), sinc::Error);
  EXPECT_THROW(WordVectors({"a", "a"}, std::vector<float>(2 * WordVectors::kDim)), sinc::Error);
  EXPECT_THROW(WordVectors({"Upper"}, std::vector<float>(WordVectors::kDim)), sinc::Error);
  std::vector<float> nan(WordVectors::kDim, 0.0f);
  nan[3] = std::nanf("");
  EXPECT_THROW(WordVectors({"x"}, nan), sinc::Error);
}

TEST(WordVectors, TokenizeLowerCasesSplitsHyphensAndKeepsInnerApostrophes) {
  const auto t = WordVectors::tokenize("Wave with the Right-Hand, don't stop! 'quoted' 2 times");
  const std::vector<std::string> expected = {"wave", "with", "the", "right", "hand", "don't",
                                             "stop", "quoted", "2", "times"};
  EXPECT_EQ(t, expected);
  EXPECT_TRUE(WordVectors::tokenize("").empty());
  EXPECT_TRUE(WordVectors::tokenize("  ,.;-- ").empty());
}

TEST(WordVectors, TokenizeSplitsIdentifierStyleTakeNames) {
  // CMU / HDM05 take names: CamelCase and letter/digit runs are separate words.
  const std::vector<std::string> zombie = {"zombie", "walk", "right", "angle", "turns"};
  EXPECT_EQ(WordVectors::tokenize("ZombieWalkRightAngleTurns"), zombie);
  const std::vector<std::string> lunges = {"lunges", "001"};
  EXPECT_EQ(WordVectors::tokenize("Lunges001"), lunges);
  const std::vector<std::string> punch = {"left", "punch", "sequence", "002"};
  EXPECT_EQ(WordVectors::tokenize("Left_Punch_Sequence002"), punch);
  const std::vector<std::string> grs = {"cleaned", "grs"};  // an acronym stays one word
  EXPECT_EQ(WordVectors::tokenize("CleanedGRS"), grs);
}

TEST(WordVectors, TruncatedFileFailsClearlyAtEveryLength) {
  const std::string path = temp_path("full");
  make_store(20, 3).save(path);
  const std::string bytes = read_all(path);
  const std::string cut = temp_path("cut");
  // Every prefix must fail with a clear error, never crash or succeed.
  for (size_t len : {size_t(0), size_t(5), size_t(23), size_t(24), size_t(100), bytes.size() / 2, bytes.size() - 1}) {
    write_all(cut, bytes.substr(0, len));
    try {
      WordVectors::load(cut);
      FAIL() << "prefix of " << len << " bytes loaded";
    } catch (const sinc::Error& e) {
      const std::string msg = e.what();
      EXPECT_TRUE(msg.find("truncated") != std::string::npos || msg.find("shorter") != std::string::npos) << msg;
    }
  }
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(WordVectors, ForeignCorruptAndMissingFilesFailClearly) {
  const std::string path = temp_path("good");
  make_store(10, 4).save(path);
  std::string bytes = read_all(path);

  const std::string bad = temp_path("bad");
  std::string foreign = bytes;
  foreign[0] = 'X';
  write_all(bad, foreign);
  expect_load_error(bad, "bad magic");

  std::string version = bytes;
  version[8] = 9;
  write_all(bad, version);
  expect_load_error(bad, "version 9");

  std::string flipped = bytes;
  flipped[bytes.size() - 10] ^= 0x40;  // inside the vectors
  write_all(bad, flipped);
  expect_load_error(bad, "checksum");

  write_all(bad, bytes + "extra");
  expect_load_error(bad, "trailing");

  expect_load_error(temp_path("does_not_exist"), "cannot open");
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST(WordVectors, HalfPrecisionKeepsExtremeValuesFinite) {
  std::vector<float> v(WordVectors::kDim, 0.0f);
  v[0] = 1e-7f;    // subnormal in fp16
  v[1] = -3.5f;
  v[2] = 65504.0f; // largest fp16
  v[3] = 1e-3f;
  WordVectors store({"x"}, v);
  const std::string path = temp_path("extreme");
  store.save(path);
  const auto loaded = WordVectors::load(path);
  EXPECT_NEAR(loaded->vector(0)[0], 1e-7f, 6e-8f);
  EXPECT_EQ(loaded->vector(0)[1], -3.5f);
  EXPECT_EQ(loaded->vector(0)[2], 65504.0f);
  EXPECT_NEAR(loaded->vector(0)[3], 1e-3f, 1e-6f);
  std::remove(path.c_str());
}

// The shipped store (models/word-vectors-100d.bin, built by scripts/build-word-vectors.sh).
TEST(WordVectors, ShippedStoreHasTheVocabularyAndMeaningfulNeighbours) {
  const std::string path = std::string(SINC_SOURCE_DIR) + "/models/word-vectors-100d.bin";
  std::ifstream probe(path);
  if (!probe) GTEST_SKIP() << "no shipped store at " << path << " (run scripts/build-word-vectors.sh)";
  const auto store = WordVectors::load(path);
  EXPECT_GE(store->size(), 50000);
  EXPECT_LE(store->size(), 56000);  // ~11 MB: 50k most frequent + lexicon + motion neighbours
  // Every lexicon word the package has must be in the store.
  for (const std::string& w : {"walk", "stroll", "sprint", "jog", "wave", "kneel", "cartwheel", "pirouette"})
    EXPECT_GE(store->index(w), 0) << w;
  int missing = 0;
  for (const auto& w : sinc::labeler_lexicon_words())
    for (const auto& t : WordVectors::tokenize(w)) missing += store->index(t) < 0;
  EXPECT_LE(missing, 12) << "lexicon words without vectors (the package lacks a few, e.g. 'headbang')";
  const float* walk = store->vector(store->index("walk"));
  const float* stroll = store->vector(store->index("stroll"));
  const float* guitar = store->vector(store->index("guitar"));
  EXPECT_GT(cosine(walk, stroll), cosine(walk, guitar) + 0.1f);
  const float* run = store->vector(store->index("run"));
  const float* sprint = store->vector(store->index("sprint"));
  EXPECT_GT(cosine(sprint, run), 0.3f);
}
