// Bad problems reach the planner nodelet: a NaN goal, a goal far outside any grid,
// an empty graph, a disconnected graph, a robot far from every node. Each must
// give a clear status, the manager must survive, and planning must resume.
#include <cmath>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>

namespace {

wildos_msgs::NavGraphNode node(uint32_t id, double x, double y, bool frontier) {
  wildos_msgs::NavGraphNode n;
  n.id = id;
  n.position.x = x;
  n.position.y = y;
  n.free_radius = 2.0f;
  n.explored_radius = 3.0f;
  n.is_frontier = frontier;
  if (frontier) {
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(x + 3.5);
    p.y = static_cast<float>(y);
    n.frontier_points.push_back(p);
  }
  return n;
}

wildos_msgs::NavGraph line(double robot_x) {
  wildos_msgs::NavGraph g;
  g.header.frame_id = "map";
  for (uint32_t i = 0; i < 4; ++i) g.nodes.push_back(node(i, 5.0 * i, 0.0, i == 3));
  for (uint32_t i = 0; i + 1 < 4; ++i) {
    wildos_msgs::NavGraphEdge e;
    e.source = i;
    e.target = i + 1;
    e.cost = 5.0f;
    g.edges.push_back(e);
  }
  g.robot_position.x = robot_x;
  return g;
}

class PlannerBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    graph_pub_ = nh_.advertise<wildos_msgs::NavGraph>("nav_graph", 1);
    g0_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("prior_goal", 1, true);
    status_sub_ = nh_.subscribe<wildos_msgs::PlannerStatus>(
        "planner_status", 10, [this](const wildos_msgs::PlannerStatus::ConstPtr& s) { status_ = s; });
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& l) {
      if (l->level >= rosgraph_msgs::Log::WARN) lines_.push_back(l->msg);
    });
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && (graph_pub_.getNumSubscribers() == 0 || g0_pub_.getNumSubscribers() == 0) &&
           ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    // The planner's lines reach /rosout's subscriber: its first warning (no goal yet) arrives.
    planOn(line(0.0));
    waitForLine("no goal yet", 10.0);
  }
  size_t linesContaining(const std::string& needle) const {
    size_t n = 0;
    for (const auto& l : lines_) n += l.find(needle) != std::string::npos;
    return n;
  }
  // True once a line containing `needle` arrived (or within `seconds`).
  bool waitForLine(const std::string& needle, double seconds) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && linesContaining(needle) == 0 && ros::WallTime::now() < deadline) spin(0.02);
    return linesContaining(needle) > 0;
  }
  void sendGoal(double x, double y) {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = "map";
    g.pose.position.x = x;
    g.pose.position.y = y;
    g.pose.orientation.w = 1.0;
    g0_pub_.publish(g);
    spin(0.3);
  }
  std::string planOn(wildos_msgs::NavGraph g) {
    g.header.stamp = ros::Time::now();
    status_.reset();
    graph_pub_.publish(g);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (ros::ok() && (!status_ || status_->header.stamp != g.header.stamp) &&
           ros::WallTime::now() < deadline)
      spin(0.01);
    return status_ ? status_->status : "no status";
  }
  void spin(double s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.005).sleep();
    }
  }
  ros::NodeHandle nh_;
  ros::Publisher graph_pub_, g0_pub_;
  ros::Subscriber status_sub_, log_sub_;
  wildos_msgs::PlannerStatus::ConstPtr status_;
  std::vector<std::string> lines_;  // warnings and errors on /rosout
};

TEST_F(PlannerBadInput, ReportsEachBadProblemAndResumes) {
  EXPECT_EQ(planOn(line(0.0)), "waiting_for_goal");
  sendGoal(60.0, 0.0);
  EXPECT_EQ(planOn(line(0.0)), "approximate_solution");

  sendGoal(NAN, 0.0);  // refused: the previous g0 stays
  EXPECT_TRUE(waitForLine("prior goal g0 is not finite", 5.0)) << "the NaN g0 never reached the planner";
  EXPECT_EQ(planOn(line(0.0)), "approximate_solution");

  sendGoal(1e7, 1e7);  // far outside any grid
  EXPECT_EQ(planOn(line(0.0)), "invalid_problem");
  EXPECT_TRUE(waitForLine("km away", 5.0)) << "no line says why the far goal is refused";

  sendGoal(60.0, 0.0);
  EXPECT_EQ(planOn(wildos_msgs::NavGraph()), "invalid_problem");  // empty graph

  wildos_msgs::NavGraph split = line(0.0);
  split.edges.erase(split.edges.begin() + 1);  // the frontier is cut off from the robot
  const std::string cut = planOn(split);
  EXPECT_TRUE(cut == "no_solution" || cut == "exhausted") << cut;

  EXPECT_EQ(planOn(line(500.0)), "invalid_problem");  // robot far from every node

  // A graph stamped past 2038 (ROS durations overflow): the blacklist's clock once threw
  // on it out of the callback and ended the manager (found by test/stack_fuzz.test).
  EXPECT_EQ(planOn(line(0.0)), "approximate_solution");
  wildos_msgs::NavGraph end_of_time = line(0.0);
  end_of_time.header.stamp = ros::Time(4294967295u, 0);
  graph_pub_.publish(end_of_time);
  EXPECT_TRUE(waitForLine("past 2038", 5.0)) << "the graph past 2038 never reached the planner";

  EXPECT_EQ(planOn(line(0.0)), "approximate_solution");  // sane again
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_bad_input");
  return RUN_ALL_TESTS();
}
