// The whole WildOS stack on a short object search, in one nodelet manager
// (test/stack_object_search.test). The test is the operator: it publishes the query on
// `query` (the simulator does not). It then checks the mission and how the stages talk.
//
// The mission: the object is found (the last goal_estimate lies within max_final_error of
// the truth), the planner plans on g0 first and then on the estimate (planner_status
// goal_source, never back), its goal is the estimate, and the mission succeeds
// (the simulator's latched sim/outcome).
//
// Zero copy. What each check proves, and what it does not:
// (0) The master's registrations: nav_graph, scored_nav_graph, goal_estimate, local_goal and
//     global_path (and vision_maps with ExploRFM) are published by the manager alone, and the
//     manager subscribes the stage inputs: every stage runs inside that one process.
// (a) The manager's own bus info (getBusInfo on its XML-RPC URI): every connection of those
//     topics between a publisher in the manager and a subscriber in the manager uses the
//     INTRAPROCESS transport, and there is one for each topic. So the stages' messages never
//     go through a socket or TCPROS serialisation between stages. It does not prove the
//     absence of a copy by itself: roscpp still serialises on an intra-process link when a
//     message is published by value (not as a shared pointer) or subscribed as another type.
// (b) Addresses: two probe nodelets in the manager, subscribed like the stages (same C++
//     type, ConstPtr), are handed for each message (keyed by topic and header stamp) the
//     very same object address, while a probe in a second manager gets a different one for
//     the same message. So every subscriber in the manager shares one object per message
//     (no per-subscriber copy), and the comparison does detect a copy where one is made.
//     It cannot tell whether that one object is the publisher's own or a single copy roscpp
//     deserialised from a by-value publish — (c) and the stages' code close that gap.
// (c) Ping: probe_a publishes a message as a shared pointer (as every stage publishes its
//     outputs, see their nodelets) and the probes in the manager receive exactly the
//     address it published, the probe in the second manager another one: within the
//     manager, roscpp hands subscribers the publisher's own object.
// With vision:=oracle the vision maps come from the simulator, a separate process: that
// link is TCP and necessarily a copy; it is a sensor input, not a link between stages, and
// (0)-(b) check vision_maps only when ExploRFM publishes it in the manager.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/PlannerStatus.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace {

// topic -> header stamp [ns] -> the addresses handed over for messages of that stamp
using Addresses = std::map<std::string, std::map<uint64_t, std::multiset<std::string>>>;

struct Probe {
  Addresses in, out;
  void onLine(const std_msgs::String::ConstPtr& line) {
    std::istringstream s(line->data);
    std::string direction, topic, address;
    uint64_t stamp = 0;
    if (!(s >> direction >> topic >> stamp >> address)) return;
    (direction == "out" ? out : in)[topic][stamp].insert(address);
  }
};

struct Watch {
  double object_x = 0.0, object_y = 0.0;
  std::string outcome;
  size_t g0_statuses = 0, estimate_statuses = 0, back_to_g0 = 0, estimates = 0;
  double last_error = NAN, first_error = NAN, first_range = NAN;
  double robot_x = NAN, robot_y = NAN;
  geometry_msgs::Point last_estimate, last_status_goal;
  Probe probe_a, probe_b, probe_far;

  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onOdom(const nav_msgs::Odometry::ConstPtr& o) {
    robot_x = o->pose.pose.position.x;
    robot_y = o->pose.pose.position.y;
  }
  void onStatus(const wildos_msgs::PlannerStatus::ConstPtr& s) {
    if (s->goal_source == "g0") {
      ++g0_statuses;
      back_to_g0 += estimate_statuses > 0;
    } else if (s->goal_source == "estimate") {
      ++estimate_statuses;
      last_status_goal = s->goal;
    }
  }
  void onEstimate(const geometry_msgs::PoseStamped::ConstPtr& g) {
    last_estimate = g->pose.position;
    last_error = std::hypot(g->pose.position.x - object_x, g->pose.position.y - object_y);
    if (estimates++ == 0) {
      first_error = last_error;
      first_range = std::hypot(robot_x - object_x, robot_y - object_y);
    }
  }
};

Watch watch;
std::string manager = "/wildos_manager";
bool explorfm = false;

// The stage outputs whose publisher must be the manager.
std::vector<std::string> stageOutputs() {
  std::vector<std::string> t{"/nav_graph", "/scored_nav_graph", "/goal_estimate", "/local_goal",
                             "/global_path"};
  if (explorfm) t.push_back("/vision_maps");
  return t;
}

// topic -> nodes, from the master's getSystemState (0: publishers, 1: subscribers).
std::map<std::string, std::set<std::string>> systemState(int which) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::map<std::string, std::set<std::string>> out;
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return out;
  XmlRpc::XmlRpcValue& list = payload[which];
  for (int i = 0; i < list.size(); ++i)
    for (int j = 0; j < list[i][1].size(); ++j)
      out[static_cast<std::string>(list[i][0])].insert(static_cast<std::string>(list[i][1][j]));
  return out;
}

struct Connection {
  std::string peer, direction, transport, topic;
};

// The manager's connections from its own XML-RPC slave API: getBusInfo returns
// [code, message, [[id, peer, direction, transport, topic, connected, info], ...]]; the peer is
// the subscriber's node name for a publication ('o'), the publisher's URI for a subscription ('i').
bool busInfo(const std::string& node, std::string& uri, std::vector<Connection>& connections) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, true)) return false;
  uri = static_cast<std::string>(payload);
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(uri, host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, response;
  request[0] = ros::this_node::getName();
  if (!client.execute("getBusInfo", request, response) || response.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      response.size() < 3 || static_cast<int>(response[0]) != 1)
    return false;
  XmlRpc::XmlRpcValue& list = response[2];
  for (int i = 0; i < list.size(); ++i)
    connections.push_back({static_cast<std::string>(list[i][1]), static_cast<std::string>(list[i][2]),
                           static_cast<std::string>(list[i][3]), static_cast<std::string>(list[i][4])});
  return true;
}

TEST(StackObjectSearch, FindsTheObjectSwitchesFromG0ToItAndSucceeds) {
  ros::NodeHandle nh, pnh("~");
  std::string query = "golf cart";
  double max_final_error = 2.5;
  pnh.getParam("query", query);
  pnh.getParam("object_x", watch.object_x);
  pnh.getParam("object_y", watch.object_y);
  pnh.getParam("max_final_error", max_final_error);
  auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch);
  auto b = nh.subscribe("planner_status", 100, &Watch::onStatus, &watch);
  auto c = nh.subscribe("goal_estimate", 100, &Watch::onEstimate, &watch);
  auto e = nh.subscribe("probe_a/received", 5000, &Probe::onLine, &watch.probe_a);
  auto f = nh.subscribe("probe_b/received", 5000, &Probe::onLine, &watch.probe_b);
  auto g = nh.subscribe("probe_far/received", 5000, &Probe::onLine, &watch.probe_far);
  auto h = nh.subscribe("odom", 10, &Watch::onOdom, &watch);
  // The operator's query, latched: the vision (the oracle in the simulator, or ExploRFM)
  // sees the object only once it has heard it.
  ros::Publisher query_pub = nh.advertise<std_msgs::String>("query", 1, true);
  std_msgs::String q;
  q.data = query;
  query_pub.publish(q);

  const ros::WallTime start = ros::WallTime::now(), deadline = start + ros::WallDuration(400.0);
  while (ros::ok() && watch.outcome.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  // The probes' last lines.
  for (const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(1.0); ros::WallTime::now() < until;) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  ROS_INFO("stack object search: %s after %.0f s wall; %zu estimates, the first %.1f m off at %.1f m range, "
           "the last %.1f m off; planner statuses: %zu on g0, %zu on the estimate",
           watch.outcome.c_str(), (ros::WallTime::now() - start).toSec(), watch.estimates,
           watch.first_error, watch.first_range, watch.last_error, watch.g0_statuses, watch.estimate_statuses);
  EXPECT_EQ(watch.outcome, "success");
  ASSERT_GT(watch.estimates, 0u) << "the object was never found";
  EXPECT_LT(watch.last_error, max_final_error);
  // Found from afar. Since session 15's planner (the LiDAR in the visual layer, the held
  // frontier kept against its neighbours) the robot drives straighter at g0 and the first
  // estimate comes at 44.9 m, 0.1 m off, where it came beyond the LiDAR's 50 m before: a
  // straight approach gives the triangulation little parallax (docs/RESULTS.md, issue 20).
  EXPECT_GT(watch.first_range, 40.0) << "the first estimate came only on the approach";
  EXPECT_GT(watch.g0_statuses, 0u) << "the planner never planned on g0";
  EXPECT_GT(watch.estimate_statuses, 0u) << "the planner never switched to the estimate";
  EXPECT_EQ(watch.back_to_g0, 0u) << "the planner went back to g0";
  // Within 0.5 m: the last estimate may come after the last plan, a few cm on.
  EXPECT_NEAR(watch.last_status_goal.x, watch.last_estimate.x, 0.5) << "the planner's goal is not the estimate";
  EXPECT_NEAR(watch.last_status_goal.y, watch.last_estimate.y, 0.5);
}

// (0)
TEST(StackObjectSearch, EveryStageRunsInTheOneManager) {
  const auto publishers = systemState(0), subscribers = systemState(1);
  for (const std::string& topic : stageOutputs()) {
    const auto it = publishers.find(topic);
    ASSERT_NE(it, publishers.end()) << topic << " has no publisher";
    EXPECT_EQ(it->second, std::set<std::string>{manager}) << topic << " is published outside " << manager;
  }
  if (!explorfm) {
    EXPECT_EQ(publishers.at("/vision_maps"), std::set<std::string>{"/wildos_sim"});
  }
  // The stages' inputs: scoring (nav_graph, vision_maps), triangulation (vision_maps),
  // planner (scored_nav_graph, goal_estimate).
  for (const std::string topic : {"/nav_graph", "/vision_maps", "/scored_nav_graph", "/goal_estimate"}) {
    const auto it = subscribers.find(topic);
    ASSERT_NE(it, subscribers.end()) << topic;
    EXPECT_EQ(it->second.count(manager), 1u) << manager << " does not subscribe " << topic;
  }
}

// (a)
TEST(StackObjectSearch, StageConnectionsInsideTheManagerAreIntraprocess) {
  std::string uri;
  std::vector<Connection> connections;
  ASSERT_TRUE(busInfo(manager, uri, connections)) << "no bus info from " << manager;
  std::map<std::string, int> inside;  // topic -> connections within the manager
  std::map<std::string, int> outside;
  for (const Connection& c : connections) {
    const bool self = c.direction == "o" ? c.peer == manager : c.peer == uri;
    const std::vector<std::string> topics = stageOutputs();
    if (std::find(topics.begin(), topics.end(), c.topic) == topics.end()) continue;
    if (self) {
      ++inside[c.topic];
      EXPECT_EQ(c.transport, "INTRAPROCESS") << c.topic << " (" << c.direction << ") within the manager";
    } else {
      ++outside[c.topic];
    }
  }
  for (const std::string& topic : stageOutputs()) {
    // One publication->subscription link, seen from both ends.
    EXPECT_GE(inside[topic], 2) << topic << ": no connection within the manager";
    ROS_INFO("%s: %d connection ends within %s (INTRAPROCESS), %d to other processes", topic.c_str(),
             inside[topic], manager.c_str(), outside[topic]);
  }
  // The control: the probe in the second manager is served over TCPROS.
  int far = 0;
  for (const Connection& c : connections)
    if (c.direction == "o" && c.peer == "/probe_manager" && c.topic == "/nav_graph") {
      ++far;
      EXPECT_EQ(c.transport, "TCPROS");
    }
  EXPECT_EQ(far, 1);
}

// Keys (stamps) of `topic` that both probes saw equally often, and how many of them hold
// the same addresses.
void compare(const Probe& x, const Probe& y, const std::string& topic, Addresses Probe::*side_x,
             size_t& keys, size_t& same) {
  keys = same = 0;
  const auto tx = (x.*side_x).find(topic);
  const auto ty = y.in.find(topic);
  if (tx == (x.*side_x).end() || ty == y.in.end()) return;
  for (const auto& [stamp, addresses] : tx->second) {
    const auto other = ty->second.find(stamp);
    if (other == ty->second.end() || other->second.size() != addresses.size()) continue;
    ++keys;
    same += other->second == addresses;
  }
}

// (b)
TEST(StackObjectSearch, SubscribersInTheManagerShareOneObjectPerMessage) {
  for (const std::string& global : stageOutputs()) {
    const std::string topic = global.substr(1);
    size_t keys = 0, same = 0, far_keys = 0, far_same = 0;
    compare(watch.probe_a, watch.probe_b, topic, &Probe::in, keys, same);
    compare(watch.probe_a, watch.probe_far, topic, &Probe::in, far_keys, far_same);
    ROS_INFO("%s: %zu messages both probes in the manager saw, %zu at the same address; %zu also seen "
             "in the second manager, %zu at the same address there", topic.c_str(), keys, same, far_keys, far_same);
    // Without an estimate (the mission test fails then) there is no goal_estimate to compare.
    const size_t least = topic != "goal_estimate" ? 5u : watch.estimates > 0 ? 1u : 0u;
    EXPECT_GE(keys, least) << topic << ": too few messages compared";
    EXPECT_EQ(same, keys) << topic << ": the probes in the manager were handed different objects";
    EXPECT_GE(far_keys, std::min<size_t>(least, 1u)) << topic;
    EXPECT_EQ(far_same, 0u) << topic << ": the second manager shares the address (the check is blind)";
  }
}

// (c)
TEST(StackObjectSearch, TheManagerHandsSubscribersThePublishersOwnObject) {
  size_t keys = 0, same = 0, far_keys = 0, far_same = 0;
  compare(watch.probe_a, watch.probe_b, "zero_copy_probe/ping", &Probe::out, keys, same);
  compare(watch.probe_a, watch.probe_far, "zero_copy_probe/ping", &Probe::out, far_keys, far_same);
  ROS_INFO("pings: %zu published and received in the manager, %zu at the published address; %zu received in "
           "the second manager, %zu at it", keys, same, far_keys, far_same);
  EXPECT_GE(keys, 10u);
  EXPECT_EQ(same, keys);
  EXPECT_GE(far_keys, 10u);
  EXPECT_EQ(far_same, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stack_object_search");
  ros::NodeHandle pnh("~");
  pnh.getParam("manager", manager);
  pnh.getParam("explorfm", explorfm);
  return RUN_ALL_TESTS();
}
