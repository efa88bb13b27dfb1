// ExploRFM's live tuning: rate, input size and tau_sim validated, the model's tau_sim
// for a negative one, and the accepted change's log line.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "wildos_explorfm/explorfm_reconfigure.h"

namespace wildos_explorfm {
namespace {

std::string refusal(const ExploRFMTuning& t, int stride = 16) {
  try {
    validate(t, stride);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ExploRFMReconfigure, AcceptsTheShippedValuesAndThePapersSize) {
  ExploRFMTuning t;
  EXPECT_EQ(refusal(t), "");
  t.input_width = 960;
  t.input_height = 540;
  t.rate = 0.0;  // every set
  t.tau_sim = 0.09;
  EXPECT_EQ(refusal(t), "");
  EXPECT_EQ(inputSize(t), cv::Size(960, 540));
}

TEST(ExploRFMReconfigure, RefusesWithTheReason) {
  ExploRFMTuning t;
  t.tau_sim = 1.0;
  EXPECT_NE(refusal(t).find("tau_sim must be below 1"), std::string::npos);
  t.tau_sim = std::nan("");
  EXPECT_NE(refusal(t).find("tau_sim"), std::string::npos);
  t = ExploRFMTuning();
  t.rate = INFINITY;
  EXPECT_NE(refusal(t).find("rate"), std::string::npos);
  t = ExploRFMTuning();
  t.input_width = 960;  // height still 0
  EXPECT_NE(refusal(t).find("960 x 0"), std::string::npos) << refusal(t);
  t.input_height = 8;  // less than one 16 px patch
  EXPECT_NE(refusal(t).find("stride 16"), std::string::npos);
  EXPECT_EQ(refusal(t, 4), "");  // a model of 4 px patches takes it
  t.input_width = -32;
  EXPECT_NE(refusal(t, 4), "");
  t.input_width = 8192;
  EXPECT_NE(refusal(t, 4), "");
}

TEST(ExploRFMReconfigure, ANegativeTauSimIsTheModelsCalibration) {
  ExploRFMTuning t;
  t.tau_sim = -1.0;
  EXPECT_FLOAT_EQ(effectiveTauSim(t, 0.42f), 0.42f);
  t.tau_sim = 0.2;
  EXPECT_FLOAT_EQ(effectiveTauSim(t, 0.42f), 0.2f);
  t.tau_sim = 0.0;  // a threshold, not "the model's"
  EXPECT_FLOAT_EQ(effectiveTauSim(t, 0.42f), 0.0f);
}

TEST(ExploRFMReconfigure, LogsWhatChanged) {
  ExploRFMTuning a, b;
  b.rate = 2.0;
  b.tau_sim = 0.3;
  EXPECT_EQ(changes(a, b).str(), "rate 1.4 -> 2, tau_sim -1 -> 0.3");
  EXPECT_TRUE(changes(a, a).empty());
}

}  // namespace
}  // namespace wildos_explorfm
