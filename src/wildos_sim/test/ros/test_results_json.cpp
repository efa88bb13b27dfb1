// results.json must be valid JSON whatever the names and numbers, and must say which vision
// ran and whether a stage went silent.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "results_json.h"

using namespace wildos_sim;
using nlohmann::json;

namespace {

World world(const std::string& name) {
  World w;
  w.name = name;
  w.mission.goal_point = Vec2(20.0, 0.0);
  return w;
}

MissionReport successWithoutShortestPath() {
  MissionReport r;
  r.outcome = MissionOutcome::kSuccess;
  r.path_length_m = 25.0;
  r.shortest_path_m = std::numeric_limits<double>::infinity();  // unreachable on the true world
  r.spl = std::nan("");                                         // what successWeightedPathLength gives then
  return r;
}

MissionLabels explorfmLabels(int vision_answers, int vision_timeouts) {
  MissionLabels labels;
  labels.planner = "scored_graph";
  labels.query = "sign \"A\\B\"\n\ttab";
  labels.vision.source = "explorfm";
  labels.vision.oracle_level = "off";
  labels.vision.explorfm_model = "/models/my \"model\".pt";
  labels.lockstep_timeout_s = 30.0;
  labels.stages["navgraph"] = {120, 0};
  labels.stages["vision_maps"] = {vision_answers, vision_timeouts};
  return labels;
}

std::string tempFile() { return ::testing::TempDir() + "results_json_" + std::to_string(::getpid()) + ".json"; }

}  // namespace

TEST(ResultsJson, IsValidJsonWithEscapedNamesAndNullForNaN) {
  const GoalEstimateTrack track(Vec2(20.0, 0.0));
  const std::string path = tempFile();
  writeResultsJson(path, resultsJson(world("my \"odd\" world\\\x01"), successWithoutShortestPath(), track,
                                     explorfmLabels(40, 0)));
  std::ifstream in(path);
  json j;
  ASSERT_NO_THROW(j = json::parse(in)) << "results.json is not valid JSON";
  EXPECT_EQ(j["world"], "my \"odd\" world\\\x01");
  EXPECT_EQ(j["query"], "sign \"A\\B\"\n\ttab");
  EXPECT_TRUE(j["spl"].is_null());
  EXPECT_TRUE(j["shortest_path_m"].is_null());
  EXPECT_TRUE(j["triangulation"]["first_error_m"].is_null());
  EXPECT_EQ(j["success"], true);
  std::remove(path.c_str());
}

TEST(ResultsJson, SaysWhichVisionRan) {
  const GoalEstimateTrack track(Vec2(20.0, 0.0));
  const json model = resultsJson(world("w"), MissionReport(), track, explorfmLabels(40, 0));
  EXPECT_EQ(model["vision"]["source"], "explorfm");
  EXPECT_EQ(model["vision"]["explorfm_model"], "/models/my \"model\".pt");
  EXPECT_TRUE(model["vision"]["oracle_level"].is_null());

  MissionLabels oracle;
  oracle.vision.source = "oracle";
  oracle.vision.oracle_level = "mild";
  const json o = resultsJson(world("w"), MissionReport(), track, oracle);
  EXPECT_EQ(o["vision"]["source"], "oracle");
  EXPECT_EQ(o["vision"]["oracle_level"], "mild");
  EXPECT_TRUE(o["vision"]["explorfm_model"].is_null());
  EXPECT_EQ(o["valid"], true);
}

TEST(ResultsJson, CountsEachStagesLockstepTimeouts) {
  const GoalEstimateTrack track(Vec2(20.0, 0.0));
  const json j = resultsJson(world("w"), MissionReport(), track, explorfmLabels(12, 3));
  EXPECT_EQ(j["lockstep"]["timeout_s"], 30.0);
  EXPECT_EQ(j["lockstep"]["stages"]["vision_maps"]["timeouts"], 3);
  EXPECT_EQ(j["lockstep"]["stages"]["vision_maps"]["answers"], 12);
  EXPECT_EQ(j["lockstep"]["stages"]["navgraph"]["timeouts"], 0);
  EXPECT_EQ(j["valid"], true);  // silent at times, but the model did run
}

TEST(ResultsJson, IsInvalidWhenTheVisionModelNeverAnswered) {
  const GoalEstimateTrack track(Vec2(20.0, 0.0));
  const json j = resultsJson(world("w"), MissionReport(), track, explorfmLabels(0, 7));
  EXPECT_EQ(j["valid"], false);
  ASSERT_EQ(j["invalid_reasons"].size(), 1u);
  EXPECT_NE(j["invalid_reasons"][0].get<std::string>().find("never"), std::string::npos);
}
