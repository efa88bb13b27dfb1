// synthetic_drive: a robot driving along a straight route through a synthetic
// scene (a walled corridor with rocks and a side opening, or a forest),
// publishing what elevation mapping and odometry would: a robot-centric
// OccupancyGrid in `odom` that remembers what it saw inside its window, and TF map -> odom -> base_link. With ~lockstep it
// waits for the graph of each map before sending the next, so that no map is
// dropped however busy the machine is.
#include <cmath>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <wildos_msgs/NavGraph.h>

#include "wildos_core/synthetic/rolling_map.h"
#include "wildos_core/synthetic/synthetic_scene.h"

using wildos::SyntheticScene;

namespace {

SyntheticScene corridorScene(double length) {
  SyntheticScene scene;
  const double half_width = 5.0;
  // Walls along the corridor, with a 4 m opening on the left at x = 20 m.
  scene.walls.push_back({{-6.0, half_width}, {18.0, half_width}, 0.4});
  scene.walls.push_back({{22.0, half_width}, {length + 30.0, half_width}, 0.4});
  scene.walls.push_back({{-6.0, -half_width}, {length + 30.0, -half_width}, 0.4});
  scene.walls.push_back({{-6.0, -half_width}, {-6.0, half_width}, 0.4});
  for (double x = 6.0; x < length; x += 9.0) {  // rocks on alternating sides
    const double side = std::fmod(x, 18.0) < 9.0 ? 1.0 : -1.0;
    scene.circles.push_back({{x, side * 2.5}, 0.35});
  }
  return scene;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const ros::Time& stamp, double x, double y) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.rotation.w = 1.0;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "synthetic_drive");
  ros::NodeHandle nh, pnh("~");
  double length = 40.0, speed = 1.0, rate = 5.0;
  std::string scene_name = "corridor";
  bool lockstep = true;
  int seed = 1;
  pnh.param("route_length", length, length);
  pnh.param("speed", speed, speed);
  pnh.param("map_rate", rate, rate);
  pnh.param("scene", scene_name, scene_name);
  pnh.param("lockstep", lockstep, lockstep);
  pnh.param("seed", seed, seed);

  const std::vector<Eigen::Vector2d> route{{0.0, 0.0}, {length, 0.0}};
  const SyntheticScene scene =
      scene_name == "forest"
          ? SyntheticScene::forest(seed, {-15, -25}, {length + 15, 25}, 6.0, 0.4, route, 2.0)
          : corridorScene(length);

  auto map_pub = nh.advertise<nav_msgs::OccupancyGrid>("local_map", 1);
  auto done_pub = nh.advertise<std_msgs::Bool>("synthetic_drive/done", 1, true);
  tf2_ros::StaticTransformBroadcaster static_tf;
  tf2_ros::TransformBroadcaster tf;
  static_tf.sendTransform(transform("map", "odom", ros::Time::now(), 0.0, 0.0));

  ros::Time last_graph_stamp;
  auto graph_sub = nh.subscribe<wildos_msgs::NavGraph>(
      "nav_graph", 1, [&](const wildos_msgs::NavGraph::ConstPtr& g) { last_graph_stamp = g->header.stamp; });
  // Give subscribers a moment to connect before the first map.
  ros::Duration(1.0).sleep();

  const auto poses = wildos::resampleRoute(route, speed / rate);
  wildos::RollingMap rolling;  // elevation mapping keeps what it saw inside its window
  ros::Rate loop(rate);
  for (size_t k = 0; k < poses.size() && ros::ok(); ++k) {
    const ros::Time stamp = ros::Time::now();
    const Eigen::Vector2d& p = poses[k];
    tf.sendTransform(transform("odom", "base_link", stamp, p.x(), p.y()));
    const wildos::LocalMap& map = rolling.integrate(scene.sense(p, wildos::LocalMapSensor{}));
    nav_msgs::OccupancyGrid grid;
    grid.header.stamp = stamp;
    grid.header.frame_id = "odom";
    grid.info.map_load_time = stamp;
    grid.info.resolution = static_cast<float>(map.resolution());
    grid.info.width = static_cast<uint32_t>(map.width());
    grid.info.height = static_cast<uint32_t>(map.height());
    grid.info.origin.position.x = map.origin().x;
    grid.info.origin.position.y = map.origin().y;
    grid.info.origin.orientation.w = 1.0;
    grid.data = wildos::toOccupancy(map);
    map_pub.publish(grid);
    if (lockstep) {
      const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
      while (ros::ok() && last_graph_stamp != stamp && ros::WallTime::now() < deadline) {
        ros::spinOnce();
        ros::WallDuration(0.002).sleep();
      }
    }
    ros::spinOnce();
    loop.sleep();
  }
  std_msgs::Bool done;
  done.data = true;
  done_pub.publish(done);
  ROS_INFO("synthetic drive finished after %.1f m", length);
  ros::spin();
  return 0;
}
