#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_explorfm/explorfm.h"
#include "wildos_explorfm/text_encoder.h"
#include "wildos_explorfm/trained_vocabulary.h"

using wildos_explorfm::TrainedVocabulary;

namespace {

// a and b lie at cosine 0.8, c is orthogonal to both: a query must lie nearer than 0.8.
TrainedVocabulary abc() { return TrainedVocabulary({"a", "b", "c"}, {{1, 0, 0}, {0.8f, 0.6f, 0}, {0, 0, 2}}); }

}  // namespace

TEST(TrainedVocabulary, SnapsOnlyNearerThanAnyTwoTrainedNames) {
  const TrainedVocabulary v = abc();
  EXPECT_NEAR(v.snapCosine(), 0.8f, 1e-6);

  const auto near_a = v.read({0.95f, 0.31f, 0});  // cos 0.951 with a, 0.947 with b: a, the nearer
  EXPECT_EQ(near_a.name, "a");
  EXPECT_NEAR(near_a.embedding[0], 1.0f, 1e-6);
  EXPECT_GT(near_a.cosine, 0.8f);

  const auto between = v.read({1, 0, 1});  // cos 0.71 with a and c: stands as given
  EXPECT_EQ(between.name, "");
  EXPECT_NEAR(between.cosine, 0.7071f, 1e-4);
  EXPECT_NEAR(between.embedding[0], 0.7071f, 1e-4);
  EXPECT_NEAR(between.embedding[2], 0.7071f, 1e-4);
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

// The shipped model's names in MiniLM's space: the paraphrases of eval-model join their
// trained names; a word MiniLM puts nearest to another trained thing ("road": "car") and the
// object search's sign stand as given.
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
  EXPECT_EQ(v.read(table.encode("red sign with a logo")).name, "");
}
