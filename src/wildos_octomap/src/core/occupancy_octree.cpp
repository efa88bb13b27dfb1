#include "wildos_octomap/occupancy_octree.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "wildos_core/util/atomic_file.h"

namespace wildos_octomap {

void Box3::extend(const Eigen::Vector3d& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Box3::extend(const Box3& other) {
  if (other.empty) return;
  extend(other.min);
  extend(other.max);
}

OccupancyOctree::OccupancyOctree(const OccupancyOctreeParams& params)
    : params_(params), tree_(std::make_unique<octomap::OcTree>(params.resolution)) {
  tree_->setProbHit(params_.prob_hit);
  tree_->setProbMiss(params_.prob_miss);
  tree_->setClampingThresMin(params_.clamp_min);
  tree_->setClampingThresMax(params_.clamp_max);
}

OccupancyOctree::OccupancyOctree(const OccupancyOctree& other)
    : params_(other.params_), tree_(std::make_unique<octomap::OcTree>(*other.tree_)) {}

OccupancyOctree& OccupancyOctree::operator=(const OccupancyOctree& other) {
  if (this != &other) {
    params_ = other.params_;
    tree_ = std::make_unique<octomap::OcTree>(*other.tree_);
  }
  return *this;
}

InsertStats OccupancyOctree::insertScan(const std::vector<Eigen::Vector3f>& points,
                                        const Eigen::Vector3d& origin, Box3* changed) {
  const auto t0 = std::chrono::steady_clock::now();
  InsertStats stats;
  stats.points = points.size();
  if (!origin.allFinite()) {
    stats.non_finite = points.size();
    return stats;
  }
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  Box3 swept;
  swept.extend(origin);
  const double range = params_.max_range;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) {
      ++stats.non_finite;
      continue;
    }
    if (p.z() > params_.max_point_z) continue;
    cloud.push_back(p.x(), p.y(), p.z());
    // The swept box: the endpoint, or where a truncated beam ends.
    Eigen::Vector3d q = p.cast<double>();
    const double d = (q - origin).norm();
    if (range > 0.0 && d > range) q = origin + (q - origin) * (range / d);
    swept.extend(q);
  }
  stats.inserted = cloud.size();
  if (cloud.size() > 0) {
    tree_->insertPointCloud(cloud, octomap::point3d(origin.x(), origin.y(), origin.z()), range,
                            false, params_.discretize);
    if (changed) {
      // One voxel of margin: the endpoint voxels' neighbours see a new state too.
      const Eigen::Vector3d pad = Eigen::Vector3d::Constant(2.0 * params_.resolution);
      swept.min -= pad;
      swept.max += pad;
      changed->extend(swept);
    }
  }
  stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

void OccupancyOctree::markOccupied(const std::vector<Eigen::Vector3f>& points, Box3* changed) {
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(2.0 * params_.resolution);
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    tree_->updateNode(octomap::point3d(p.x(), p.y(), p.z()), true);
    if (changed) {
      changed->extend(p.cast<double>() - pad);
      changed->extend(p.cast<double>() + pad);
    }
  }
}

VoxelState OccupancyOctree::state(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  if (!node) return VoxelState::kUnknown;
  return tree_->isNodeOccupied(node) ? VoxelState::kOccupied : VoxelState::kFree;
}

void OccupancyOctree::occupiedLeaves(std::vector<Eigen::Vector3d>& centres,
                                     std::vector<double>& sizes) const {
  centres.clear();
  sizes.clear();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    centres.emplace_back(it.getX(), it.getY(), it.getZ());
    sizes.push_back(it.getSize());
  }
}

bool OccupancyOctree::writeBinary(const std::string& path, std::string* error) const {
  try {
    // Atomic: a failed save (disk full) leaves the previous .bt as it was.
    wildos::writeFileAtomically(path, [&](std::ostream& out) {
      // The const variant: writeBinary() would first turn this tree to max-likelihood.
      if (!tree_->writeBinaryConst(out))
        throw std::runtime_error("cannot save " + path + ": OctoMap could not write the tree");
    });
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

bool OccupancyOctree::readBinary(const std::string& path) {
  auto loaded = std::make_unique<octomap::OcTree>(params_.resolution);
  if (!loaded->readBinary(path)) return false;
  params_.resolution = loaded->getResolution();
  loaded->setProbHit(params_.prob_hit);
  loaded->setProbMiss(params_.prob_miss);
  loaded->setClampingThresMin(params_.clamp_min);
  loaded->setClampingThresMax(params_.clamp_max);
  tree_ = std::move(loaded);
  return true;
}

}  // namespace wildos_octomap
