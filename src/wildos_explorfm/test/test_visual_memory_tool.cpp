// The memory_query tool (./wildos memory) run as a program on a graph and a visual memory
// saved beside it: the golf cart seen on a drive is found where it stands, from the shipped
// model's embedding table; a graph with no memory beside it is refused with the reason.
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wildos_core/graph/nav_graph_io.h"
#include "wildos_core/memory/visual_memory.h"
#include "wildos_explorfm/text_encoder.h"

namespace {

std::string run(const std::string& command, int& status) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  status = pclose(pipe.release());
  return out;
}

wildos::MemoryEntry sighting(const Eigen::Vector3d& origin, const Eigen::Vector3d& target,
                             const std::vector<float>& feature, uint32_t node) {
  wildos::MemoryEntry e;
  e.node = node;
  e.stamp = node;
  e.origin = origin;
  e.direction = (target - origin).normalized();
  e.distinctiveness = 0.5f;
  wildos::quantise(feature, e.scale, e.code);
  return e;
}

}  // namespace

TEST(VisualMemoryTool, FindsTheObjectSeenOnTheDriveAndRefusesAMissingMemory) {
  const auto table = wildos_explorfm::makeTextEncoder("table", SHIPPED_TABLE);
  const Eigen::Vector3d cart(25.0, 35.0, 1.0), tank(-30.0, 40.0, 2.0);
  wildos::VisualMemory memory;
  for (uint32_t k = 0; k < 12; ++k) {
    const Eigen::Vector3d cam(2.0 * k, 0.0, 1.5);
    memory.addEntry(sighting(cam, cart, table->encode("golf cart"), k));
    memory.addEntry(sighting(cam, tank, table->encode("water tank"), k));
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vmem_tool_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string graph = (dir / "graph.txt").string();
  wildos::saveNavGraph(wildos::NavGraph(), graph);
  memory.save(wildos::memoryPathFor(graph));

  int status = 0;
  const std::string out = run(std::string(MEMORY_QUERY_TOOL) + " " + graph + " --query 'golf cart'", status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["memory"]["entries"], 24);
  ASSERT_GE(j["candidates"].size(), 1u);
  const auto& best = j["candidates"][0];
  EXPECT_TRUE(best["confident"].get<bool>());
  EXPECT_EQ(best["views"], 12);
  EXPECT_NEAR(best["position"][0].get<double>(), cart.x(), 0.2);
  EXPECT_NEAR(best["position"][1].get<double>(), cart.y(), 0.2);
  EXPECT_NEAR(best["baseline_m"].get<double>(), 22.0, 1e-6);
  EXPECT_GT(best["similarity"].get<double>(), 0.99);

  std::filesystem::remove(wildos::memoryPathFor(graph));
  const std::string missing = run(std::string(MEMORY_QUERY_TOOL) + " " + graph + " --query 'golf cart'", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(missing.find("cannot open visual memory file"), std::string::npos) << missing;
  std::filesystem::remove_all(dir);
}
