#include <string>

#include <gtest/gtest.h>

#include "wildos_explorfm/text_encoder.h"

using namespace wildos_explorfm;

TEST(EmbeddingTableEncoder, LooksPhrasesUpIgnoringCaseAndSpaces) {
  EmbeddingTableEncoder table(std::string(TEST_MODELS) + "/tiny_table.json");
  EXPECT_EQ(table.space(), "tiny-rgb");
  EXPECT_EQ(table.dim(), 3);
  EXPECT_EQ(table.size(), 4u);
  EXPECT_EQ(table.encode("  Red   Thing "), (std::vector<float>{1, -1, -1}));
  EXPECT_THROW(table.encode("purple"), TextEncoderError);
}

TEST(EmbeddingTableEncoder, GivesAClearErrorForAMissingOrBadFile) {
  EXPECT_THROW(EmbeddingTableEncoder("/nonexistent/table.json"), TextEncoderError);
  EXPECT_THROW(EmbeddingTableEncoder(std::string(TEST_MODELS) + "/tiny_explorfm.pt"), TextEncoderError);
}

TEST(TextEncoderFactory, MakesTablesAndNamesWhatIsMissing) {
  EXPECT_EQ(makeTextEncoder("table", std::string(TEST_MODELS) + "/tiny_table.json")->dim(), 3);
  EXPECT_THROW(makeTextEncoder("nope", ""), TextEncoderError);
}

TEST(NormalisePhrase, LowersAndCollapsesBlanks) {
  EXPECT_EQ(normalisePhrase("  Orange\tFLAG  "), "orange flag");
  EXPECT_EQ(normalisePhrase(""), "");
}
