#include "wildos_octomap/ros/octomap_markers.h"

#include <algorithm>
#include <cmath>

namespace wildos_octomap {
namespace {

using visualization_msgs::Marker;

Marker make(const std::string& ns, int id, int type, const std::string& frame, const ros::Time& stamp) {
  Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0f;
  return m;
}

std_msgs::ColorRGBA colour(double h) {  // h in [0, 1): a hue wheel
  std_msgs::ColorRGBA c;
  const double r = std::fmod(h, 1.0) * 6.0;
  const int i = static_cast<int>(r);
  const float f = static_cast<float>(r - i);
  const float v[6][3] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
  c.r = v[i % 6][0];
  c.g = v[i % 6][1];
  c.b = v[i % 6][2];
  c.a = 1.0f;
  return c;
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

}  // namespace

visualization_msgs::MarkerArray occupiedVoxelMarkers(const OccupancyOctree& map, const std::string& frame,
                                                     const ros::Time& stamp, size_t max_voxels) {
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> sizes;
  map.occupiedLeaves(centres, sizes);
  Marker cubes = make("occupied_voxels", 0, Marker::CUBE_LIST, frame, stamp);
  cubes.scale.x = cubes.scale.y = cubes.scale.z = map.resolution();
  // Every k-th voxel when there are too many for rviz (pruned leaves drawn at the finest size).
  const size_t step = std::max<size_t>(1, centres.size() / std::max<size_t>(1, max_voxels));
  for (size_t i = 0; i < centres.size(); i += step) {
    cubes.points.push_back(point(centres[i].x(), centres[i].y(), centres[i].z()));
    cubes.colors.push_back(colour(0.66 * std::clamp(centres[i].z() / 3.0, 0.0, 1.0)));
  }
  visualization_msgs::MarkerArray out;
  if (cubes.points.empty()) cubes.action = Marker::DELETE;
  out.markers.push_back(cubes);
  return out;
}

visualization_msgs::MarkerArray frontierMarkers(const std::vector<FrontierCluster>& clusters, double z,
                                                double resolution, const std::optional<Eigen::Vector2d>& target,
                                                const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  Marker clear = make("frontier_clusters", 0, Marker::CUBE_LIST, frame, stamp);
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  Marker voxels = make("frontier_clusters", 1, Marker::CUBE_LIST, frame, stamp);
  voxels.scale.x = voxels.scale.y = voxels.scale.z = resolution;
  Marker centroids = make("frontier_centroids", 2, Marker::SPHERE_LIST, frame, stamp);
  centroids.scale.x = centroids.scale.y = centroids.scale.z = 0.5;
  for (size_t c = 0; c < clusters.size(); ++c) {
    const std_msgs::ColorRGBA col = colour(0.618034 * static_cast<double>(c));  // golden-ratio hues
    for (const Eigen::Vector2d& p : clusters[c].points) {
      voxels.points.push_back(point(p.x(), p.y(), z));
      voxels.colors.push_back(col);
    }
    centroids.points.push_back(point(clusters[c].centroid.x(), clusters[c].centroid.y(), z + 0.3));
    centroids.colors.push_back(col);
  }
  if (!voxels.points.empty()) out.markers.push_back(voxels);
  if (!centroids.points.empty()) out.markers.push_back(centroids);
  if (target) {
    Marker t = make("frontier_target", 3, Marker::SPHERE, frame, stamp);
    t.scale.x = t.scale.y = t.scale.z = 1.0;
    t.color.r = 1.0f;
    t.color.g = 0.8f;
    t.pose.position = point(target->x(), target->y(), z + 0.5);
    out.markers.push_back(t);
  }
  return out;
}

}  // namespace wildos_octomap
