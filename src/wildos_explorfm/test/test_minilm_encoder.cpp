#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wildos_explorfm/minilm_encoder.h"

using namespace wildos_explorfm;

namespace {
const std::string kModel = std::string(TEST_MODELS) + "/tiny_minilm.pt";
}

// The tiny random MiniLM of the test build: C++ (WordPiece + TorchScript) gives the
// embeddings that Python gave for the same phrases.
TEST(MiniLMEncoder, GivesThePythonEmbeddings) {
  MiniLMEncoder enc(kModel);
  EXPECT_EQ(enc.space(), "tiny-minilm");
  EXPECT_EQ(enc.dim(), 16);
  std::ifstream in(kModel + ".json");
  const auto ref = nlohmann::json::parse(in);
  for (const auto& [phrase, vec] : ref.items()) {
    const std::vector<float> expected = vec.get<std::vector<float>>();
    const std::vector<float> got = enc.encode(phrase);
    ASSERT_EQ(got.size(), expected.size());
    double norm = 0;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i], expected[i], 1e-5) << phrase << " [" << i << "]";
      norm += got[i] * got[i];
    }
    EXPECT_NEAR(norm, 1.0, 1e-5);  // mean pooling + L2 norm
  }
}

TEST(MiniLMEncoder, GivesAClearErrorForABadFile) {
  EXPECT_THROW(MiniLMEncoder("/nonexistent.pt"), TextEncoderError);
  EXPECT_THROW(MiniLMEncoder(std::string(TEST_MODELS) + "/corrupt.pt"), TextEncoderError);
  // A TorchScript file without the encoder's metadata.
  EXPECT_THROW(MiniLMEncoder(std::string(TEST_MODELS) + "/tiny_explorfm.pt"), TextEncoderError);
}

TEST(MiniLMEncoder, IsMadeByTheFactory) {
  EXPECT_EQ(makeTextEncoder("minilm", kModel)->space(), "tiny-minilm");
}
