#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "wildos_explorfm/explorfm.h"
#include "wildos_explorfm/similarity.h"
#include "wildos_explorfm/text_encoder.h"

using wildos_explorfm::ExploRFM;
using wildos_explorfm::ExploRFMError;
using wildos_explorfm::ExploRFMParams;

namespace {

ExploRFMParams params(const std::string& file) {
  ExploRFMParams p;
  p.model_path = std::string(TEST_MODELS) + "/" + file;
  p.num_threads = 1;
  return p;
}

// The load error for a model file, or "" when it loads.
std::string loadError(const std::string& file) {
  try {
    ExploRFM model(params(file));
  } catch (const ExploRFMError& e) {
    return e.what();
  }
  return "";
}

cv::Mat solid(int w, int h, cv::Vec3b rgb) { return cv::Mat(h, w, CV_8UC3, cv::Scalar(rgb[0], rgb[1], rgb[2])); }

}  // namespace

TEST(ExploRFM, LoadsTheMetadataThatTravelsInTheFile) {
  ExploRFM model(params("tiny_explorfm.pt"));
  EXPECT_EQ(model.info().backbone, "tiny-colour");
  EXPECT_EQ(model.info().stride, 16);
  EXPECT_EQ(model.info().text_dim, 3);
  EXPECT_EQ(model.info().text_space, "tiny-rgb");
  EXPECT_FLOAT_EQ(model.info().tau_sim, 0.5f);
  EXPECT_NE(model.deviceName().find("1 threads"), std::string::npos) << model.deviceName();
}

TEST(ExploRFM, GivesThePythonOutputsOnAFixedInput) {
  const int h = 32, w = 48;
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at<cv::Vec3b>(y, x)[c] = static_cast<uint8_t>((x * 7 + y * 13 + c * 29) % 256);
  ExploRFM model(params("tiny_explorfm.pt"));
  const auto out = model.infer({img});
  ASSERT_EQ(out.size(), 1u);

  std::ifstream in(std::string(TEST_MODELS) + "/tiny_reference.f32", std::ios::binary);
  const int fh = h / 16, fw = w / 16, d = 3;
  std::vector<float> ref(2 * h * w + d * fh * fw);
  in.read(reinterpret_cast<char*>(ref.data()), static_cast<std::streamsize>(ref.size() * sizeof(float)));
  ASSERT_TRUE(in.good());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      EXPECT_NEAR(out[0].traversability.at<float>(y, x), ref[y * w + x], 1e-6);
      EXPECT_NEAR(out[0].frontiers.at<float>(y, x), ref[h * w + y * w + x], 1e-6);
    }
  const auto& feats = out[0].text_feats;
  ASSERT_EQ(feats.height, fh);
  ASSERT_EQ(feats.width, fw);
  ASSERT_EQ(feats.dim, d);
  const float* pf = ref.data() + 2 * h * w;  // [D][h][w], not normalised
  for (int y = 0; y < fh; ++y)
    for (int x = 0; x < fw; ++x) {
      double n = 0;
      for (int c = 0; c < d; ++c) n += pf[(c * fh + y) * fw + x] * pf[(c * fh + y) * fw + x];
      for (int c = 0; c < d; ++c)
        EXPECT_NEAR(feats.at(y, x)[c], pf[(c * fh + y) * fw + x] / std::sqrt(n), 1e-5);
    }
}

TEST(ExploRFM, RunsTheThreeCamerasAsOneBatch) {
  ExploRFM model(params("tiny_explorfm.pt"));
  const auto out = model.infer({solid(64, 32, {0, 255, 0}), solid(64, 32, {0, 0, 255}), solid(64, 32, {255, 0, 0})});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_GT(out[0].traversability.at<float>(5, 5), 0.9f);  // green: traversable
  EXPECT_GT(out[1].frontiers.at<float>(5, 5), 0.9f);       // blue: frontier
  EXPECT_LT(out[2].traversability.at<float>(5, 5), 0.1f);
  EXPECT_EQ(out[2].text_feats.width, 4);
  EXPECT_EQ(out[2].text_feats.height, 2);
}

TEST(ExploRFM, ResizesToTheInputSizeAndBackToEachImage) {
  ExploRFMParams p = params("tiny_explorfm.pt");
  p.input_size = cv::Size(96, 64);
  ExploRFM model(p);
  const auto out = model.infer({solid(120, 80, {0, 255, 0}), solid(60, 40, {0, 255, 0})});
  EXPECT_EQ(out[0].traversability.size(), cv::Size(120, 80));
  EXPECT_EQ(out[1].frontiers.size(), cv::Size(60, 40));
  EXPECT_EQ(out[1].text_feats.width, 6);  // patches of the model input
}

// A random ViT of C-RADIO-v3-B's shape (patch 16, D = 1152) exported by scripts/export_radio.py at 64 x 96,
// with the embedding table the export wrote: what a user's real export gives, minus the weights.
TEST(ExploRFM, RunsARadioShapedExportWithD1152) {
  ExploRFM model(params("tiny_radio.pt"));
  EXPECT_EQ(model.info().backbone, "tiny-radio-vit");
  EXPECT_EQ(model.info().text_dim, 1152);
  EXPECT_FLOAT_EQ(model.info().tau_sim, 0.09f);
  const wildos_explorfm::EmbeddingTableEncoder table(std::string(TEST_MODELS) + "/tiny_radio_table.json");
  EXPECT_NO_THROW(model.checkTextSpace(table.space(), table.dim()));
  const auto out = model.infer({solid(96, 64, {0, 255, 0}), solid(96, 64, {0, 0, 255}), solid(96, 64, {255, 0, 0})});
  ASSERT_EQ(out.size(), 3u);
  for (const auto& o : out) {
    EXPECT_EQ(o.traversability.size(), cv::Size(96, 64));
    EXPECT_EQ(o.frontiers.size(), cv::Size(96, 64));
    EXPECT_EQ(o.text_feats.height, 4);
    EXPECT_EQ(o.text_feats.width, 6);
    EXPECT_EQ(o.text_feats.dim, 1152);
  }
  double lo = 0, hi = 0;
  cv::minMaxLoc(wildos_explorfm::cosineMap(out[0].text_feats, table.encode("Orange Flag")), &lo, &hi);
  EXPECT_GE(lo, -1.0001);
  EXPECT_LE(hi, 1.0001);
}

TEST(ExploRFM, RefusesImagesThatAreNotRgb8) {
  ExploRFM model(params("tiny_explorfm.pt"));
  EXPECT_THROW(model.infer({cv::Mat(32, 32, CV_8UC1, cv::Scalar(0))}), ExploRFMError);
}

TEST(ExploRFM, RefusesATextEncoderOfAnotherSpace) {
  ExploRFM model(params("tiny_explorfm.pt"));
  EXPECT_NO_THROW(model.checkTextSpace("tiny-rgb", 3));
  EXPECT_THROW(model.checkTextSpace("siglip2-so400m", 3), ExploRFMError);
  EXPECT_THROW(model.checkTextSpace("tiny-rgb", 384), ExploRFMError);
}

TEST(ExploRFM, GivesOneClearErrorForABadModelFile) {
  EXPECT_NE(loadError("nowhere.pt").find("does not exist"), std::string::npos);
  EXPECT_NE(loadError("corrupt.pt").find("not a TorchScript model"), std::string::npos);
  EXPECT_NE(loadError("no_metadata.pt").find("no explorfm.json"), std::string::npos);
  EXPECT_NE(loadError("wrong_shape.pt").find("traversability has shape [1,2,64,64]"), std::string::npos)
      << loadError("wrong_shape.pt");
  EXPECT_NE(loadError("out_of_range.pt").find("the contract wants [0, 1]"), std::string::npos)
      << loadError("out_of_range.pt");
  EXPECT_NE(loadError("nan_feats.pt").find("text_feats is not finite"), std::string::npos)
      << loadError("nan_feats.pt");
  EXPECT_NE(loadError("wrong_dim.pt").find("text_feats has shape [1,3,4,4]"), std::string::npos)
      << loadError("wrong_dim.pt");
  ExploRFMParams none;
  EXPECT_THROW(ExploRFM{none}, ExploRFMError);
}

// Faults libtorch reports with its own exceptions (c10::Error) come
// out as ExploRFMError too, so that the nodelet catches one type (make_faulty_models.cpp).
TEST(ExploRFM, TurnsLibtorchErrorsIntoExploRFMErrors) {
  const std::string dict = loadError("dict_of_lists.pt");
  EXPECT_NE(dict.find("the model's output 'traversability' is a"), std::string::npos) << dict;
  EXPECT_NE(dict.find("not a tensor"), std::string::npos) << dict;
  ExploRFM model(params("only_64_wide.pt"));  // its dry run is 64 px wide
  EXPECT_EQ(model.infer({solid(64, 32, {0, 255, 0})}).size(), 1u);
  try {
    model.infer({solid(96, 32, {0, 255, 0})});
    ADD_FAILURE() << "a frame the model fails on went through";
  } catch (const ExploRFMError& e) {
    EXPECT_NE(std::string(e.what()).find("must match the existing size (64)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(model.infer({solid(64, 32, {0, 255, 0})}).size(), 1u);  // and it runs on
}

TEST(ExploRFM, ParsesAndChecksTheMetadata) {
  using wildos_explorfm::parseModelInfo;
  const auto info = parseModelInfo(R"({"backbone":"b","stride":16,"D":384,"text_space":"s","tau_sim":0.3})", "x");
  EXPECT_EQ(info.text_dim, 384);
  EXPECT_TRUE(info.trained_names.empty());  // optional: an open-vocabulary head has none
  EXPECT_EQ(parseModelInfo(R"({"backbone":"b","stride":16,"D":3,"text_space":"s","tau_sim":0,"trained_names":["a","b"]})",
                           "x").trained_names,
            (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(parseModelInfo("{", "x"), ExploRFMError);
  EXPECT_THROW(parseModelInfo(R"({"backbone":"b","stride":16,"D":384})", "x"), ExploRFMError);
  EXPECT_THROW(parseModelInfo(R"({"contract":"v9","backbone":"b","stride":16,"D":3,"text_space":"s","tau_sim":0})", "x"),
               ExploRFMError);
}

// The shipped model at the missions' input size, the bench's, and one that is not a multiple of
// 16 (a traced model may keep its example's size as a constant): sky above, grass below.
TEST(ExploRFM, RunsTheShippedModelAtAnyInputSize) {
  const wildos_explorfm::EmbeddingTableEncoder table(SHIPPED_MODEL_DIR "/explorfm_lite_table.json");
  const std::vector<float> sky = table.encode("sky");
  for (const cv::Size size : {cv::Size(256, 144), cv::Size(480, 270), cv::Size(200, 120)}) {
    ExploRFMParams p;
    p.model_path = SHIPPED_MODEL_DIR "/explorfm_lite.pt";
    p.input_size = size;
    ExploRFM model(p);
    cv::Mat img = solid(size.width, size.height, {77, 140, 51});                         // grass green
    img.rowRange(0, size.height / 2).setTo(cv::Scalar(140, 178, 230));                // sky blue
    const auto out = model.infer({img});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].traversability.size(), size);
    EXPECT_EQ(out[0].frontiers.size(), size);
    EXPECT_NEAR(out[0].text_feats.height, size.height / 4, 1) << size;  // the language head's stride 4
    EXPECT_NEAR(out[0].text_feats.width, size.width / 4, 1) << size;
    const cv::Mat cos = wildos_explorfm::cosineMap(out[0].text_feats, sky);
    const int h = cos.rows;
    const double top = cv::mean(cos.rowRange(0, h / 4))[0], bottom = cv::mean(cos.rowRange(3 * h / 4, h))[0];
    EXPECT_GT(top, model.info().tau_sim) << size;
    EXPECT_LT(bottom, top - 0.2) << size;
  }
}
