#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_explorfm/explorfm.h"
#include "wildos_explorfm/text_encoder.h"
#include "wildos_explorfm/trained_vocabulary.h"

using wildos_explorfm::TrainedVocabulary;

namespace {

// a and b lie at cosine 0.8, c is orthogonal to both: a query read as a or b must lie
// nearer to it than 0.8; c's neighbourhood is cosine 0.
TrainedVocabulary abc() { return TrainedVocabulary({"a", "b", "c"}, {{1, 0, 0}, {0.8f, 0.6f, 0}, {0, 0, 2}}); }

}  // namespace

TEST(TrainedVocabulary, ReadsOnlyInsideANamesNeighbourhood) {
  const TrainedVocabulary v = abc();
  EXPECT_NEAR(v.neighbourhoodCosine(0), 0.8f, 1e-6);
  EXPECT_NEAR(v.neighbourhoodCosine(2), 0.0f, 1e-6);

  const auto near_a = v.read({1, -0.05f, 0});  // cos 0.999 with a, 0.77 with b
  EXPECT_EQ(near_a.name, "a");
  EXPECT_NEAR(near_a.embedding[0], 1.0f, 1e-6);
  EXPECT_GT(near_a.cosine, 0.8f);

  const auto outside = v.read({0.7f, -0.7f, 0.14f});  // cos 0.70 with a: outside a's 0.8
  EXPECT_EQ(outside.name, "");
  EXPECT_NEAR(outside.embedding[0], 0.7f / std::sqrt(0.9996f), 1e-4);
}

TEST(TrainedVocabulary, LeavesAQueryAsGivenWhenTheRatioTestFails) {
  const TrainedVocabulary v = abc();
  // cos 0.951 with a and 0.947 with b: inside a's neighbourhood, but barely nearer to a.
  const auto a_or_b = v.read({0.95f, 0.31f, 0});
  EXPECT_EQ(a_or_b.name, "");
  EXPECT_NEAR(a_or_b.second_cosine, 0.947f, 1e-3);
  // cos 0.71 with a and with c: in c's neighbourhood, and as near to a.
  const auto between = v.read({1, 0, 1});
  EXPECT_EQ(between.name, "");
  EXPECT_NEAR(between.cosine, 0.7071f, 1e-4);
  EXPECT_NEAR(between.embedding[0], 0.7071f, 1e-4);
  EXPECT_NEAR(between.embedding[2], 0.7071f, 1e-4);
  // c's neighbourhood is wide (nothing is near c), and this is clearly c.
  EXPECT_EQ(v.read({0.3f, 0, 1}).name, "c");
  EXPECT_THROW(TrainedVocabulary({"a", "b"}, {{1, 0}, {0, 1}}, 0.0f), std::invalid_argument);
  EXPECT_THROW(TrainedVocabulary({"a", "b"}, {{1, 0}, {0, 1}}, 1.5f), std::invalid_argument);
}

TEST(TrainedVocabulary, ReadsATrainedNameAsItselfAtAnyLength) {
  const auto r = abc().read({0, 0, 5});
  EXPECT_EQ(r.name, "c");
  EXPECT_NEAR(r.embedding[2], 1.0f, 1e-6);
}

TEST(TrainedVocabulary, WithoutNamesLeavesEveryQueryAsGiven) {
  const TrainedVocabulary none;
  EXPECT_TRUE(none.empty());
  const auto r = none.read({3, 4});
  EXPECT_EQ(r.name, "");
  EXPECT_NEAR(r.embedding[0], 0.6f, 1e-6);
  // One name: nothing to tell apart, so nothing is snapped.
  EXPECT_EQ(TrainedVocabulary({"a"}, {{1, 0}}).read({1, 0.01f}).name, "");
}

TEST(TrainedVocabulary, RefusesMismatchedInput) {
  EXPECT_THROW(TrainedVocabulary({"a", "b"}, {{1, 0}}), std::invalid_argument);
  EXPECT_THROW(TrainedVocabulary({"a", "b"}, {{1, 0}, {1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(TrainedVocabulary({"a", "b"}, {{1, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(abc().read({1, 0}), std::invalid_argument);
  EXPECT_THROW(abc().read({0, 0, 0}), std::invalid_argument);
}

// The shipped model's names in MiniLM's space: the paraphrases of eval-model and the object
// search's sign join their trained names; a word MiniLM puts barely nearer one trained thing
// than another ("road": car 0.57, asphalt 0.53) stands as given.
TEST(TrainedVocabulary, ReadsTheEvaluationsParaphrasesAsTheShippedModelsNames) {
  wildos_explorfm::ExploRFMParams p;
  p.model_path = SHIPPED_MODEL_DIR "/explorfm_lite.pt";
  const auto info = wildos_explorfm::ExploRFM(p).info();
  ASSERT_GE(info.trained_names.size(), 20u);
  const wildos_explorfm::EmbeddingTableEncoder table(SHIPPED_MODEL_DIR "/explorfm_lite_table.json");
  std::vector<std::vector<float>> embeddings;
  for (const auto& n : info.trained_names) embeddings.push_back(table.encode(n));
  const TrainedVocabulary v(info.trained_names, embeddings);
  EXPECT_EQ(v.read(table.encode("trash bin")).name, "garbage container");
  EXPECT_EQ(v.read(table.encode("flag")).name, "orange flag");
  EXPECT_EQ(v.read(table.encode("lawn")).name, "grass");
  EXPECT_EQ(v.read(table.encode("golf cart")).name, "golf cart");
  EXPECT_EQ(v.read(table.encode("road")).name, "");
  EXPECT_EQ(v.read(table.encode("red sign with a logo")).name, "sign");
}
