// The triangulation's side of the visual memory: the remembered rays of a retrospective
// query's best candidate enter the triangulator as views (one ray each), so the goal they
// give goes through the same estimator, gate, confirmation and forgetting as a live one,
// and goal_estimate keeps one publisher. Its source is "memory" until a live view is kept.
#include <string>

#include <boost/make_shared.hpp>

#include "wildos_core/memory/retrospective_query.h"
#include "wildos_triangulation/triangulation_nodelet.h"

namespace wildos_triangulation {

void TriangulationNodelet::onMemoryViews(const wildos_msgs::MemoryViews::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!triangulator_) return;
  const size_t n = msg->origins.size();
  if (msg->directions.size() != n || msg->stamps.size() != n) {
    if (throttle_.due("memory views sizes"))
      NODELET_ERROR("memory views: %zu origins, %zu directions, %zu stamps; ignoring them", n,
                    msg->directions.size(), msg->stamps.size());
    return;
  }
  if (msg->header.frame_id != fixed_frame_) {
    if (throttle_.due("memory views frame"))
      NODELET_ERROR("memory views in frame '%s', not the fixed frame '%s'; ignoring them",
                    msg->header.frame_id.c_str(), fixed_frame_.c_str());
    return;
  }
  // The answer to a new query comes before its first vision maps: the same reset.
  if (query_ && *query_ != msg->query) {
    if (confirmation_) confirmation_->clear();
    resetLocked("new query '" + msg->query + "'");
  }
  query_ = msg->query;
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto& o = msg->origins[i];
    const auto& d = msg->directions[i];
    wildos::CentroidRay ray{{o.x, o.y, o.z}, {d.x, d.y, d.z}};
    if (!ray.origin.allFinite() || !ray.direction.allFinite() || !(ray.direction.norm() > 1e-6)) {
      if (throttle_.due("memory ray"))
        NODELET_ERROR("memory view %zu: origin or direction not finite or zero; skipping it", i);
      continue;
    }
    ray.direction.normalize();
    const wildos::RayView v = wildos::viewOfRay(ray);
    try {
      kept += triangulator_->addView(v.K, v.T_world_optical, v.mask, msg->stamps[i]) ? 1 : 0;
    } catch (const std::invalid_argument& e) {
      if (throttle_.due(std::string("memory view ") + e.what()))
        NODELET_ERROR("memory view %zu refused (%s)", i, e.what());
    }
  }
  if (n > 0) NODELET_INFO("query '%s': %zu of %zu remembered views taken from the visual memory", msg->query.c_str(), kept, n);
  if (kept == 0) return;
  from_memory_ = true;
  try {
    publish(msg->header);
  } catch (const std::exception& e) {
    NODELET_ERROR_THROTTLE(5.0, "goal from memory not published (%s)", e.what());
  }
}

}  // namespace wildos_triangulation
