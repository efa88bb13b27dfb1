#include "wildos_core/scoring/frontier_score_memory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace wildos {

FrontierScoreMemory::FrontierScoreMemory(const FrontierScoreMemoryParams& params)
    : params_(params) {
  if (params.n_bins < 1) throw std::invalid_argument("FrontierScoreMemory: N_bins must be >= 1");
  if (!(params.s_def >= 0.0f && params.s_def <= 1.0f))
    throw std::invalid_argument("FrontierScoreMemory: s_def must be in [0, 1]");
  if (!(std::isfinite(params.s_def_sigma_deg) && params.s_def_sigma_deg >= 0.0))
    throw std::invalid_argument("FrontierScoreMemory: s_def_sigma_deg must be >= 0");
  if (!(std::isfinite(params.r_removed) && params.r_removed >= 0.0))
    throw std::invalid_argument("FrontierScoreMemory: r_removed must be >= 0");
  if (!(std::isfinite(params.inherit_radius) && params.inherit_radius >= 0.0))
    throw std::invalid_argument("FrontierScoreMemory: inherit_radius must be >= 0");
}

void FrontierScoreMemory::setParams(const FrontierScoreMemoryParams& params) {
  FrontierScoreMemory check(params);  // the constructor's validation
  if (params.n_bins != params_.n_bins)
    throw std::invalid_argument("FrontierScoreMemory: N_bins cannot change while scores are kept");
  if (params.s_def != params_.s_def && params_.s_def > 0.0f) {
    const float scale = params.s_def / params_.s_def;
    for (auto& kv : entries_)
      if (kv.second.source == Source::kDefault)
        for (float& s : kv.second.scores) s *= scale;
  }
  params_ = params;
}

bool FrontierScoreMemory::wantsScore(const FrontierNode& node, const Eigen::Vector3d& robot) const {
  const Entry* e = find(node.id);
  // In float, as D is stored: the same position must not count as closer.
  return e == nullptr || float(groundDistance(robot, node.position)) < e->D;
}

void FrontierScoreMemory::update(const std::vector<FrontierNode>& frontiers,
                                 const std::vector<NodeScore>& fresh,
                                 const Eigen::Vector3d& robot) {
  if (fresh.size() != frontiers.size())
    throw std::invalid_argument("FrontierScoreMemory: " + std::to_string(fresh.size()) +
                                " answers for " + std::to_string(frontiers.size()) + " frontiers");
  if (!robot.allFinite())
    throw std::invalid_argument("FrontierScoreMemory: the robot position is not finite");
  std::unordered_set<NodeId> ids;
  for (size_t i = 0; i < frontiers.size(); ++i) {
    const NodeId id = frontiers[i].id;
    if (!ids.insert(id).second)
      throw std::invalid_argument("FrontierScoreMemory: frontier node " + std::to_string(id) +
                                  " appears twice");
    if (!frontiers[i].position.allFinite() || !frontiers[i].frontier_heading.allFinite())
      throw std::invalid_argument("FrontierScoreMemory: frontier node " + std::to_string(id) +
                                  " has a non-finite position or heading");
    if (fresh[i].valid && fresh[i].scores.size() != size_t(params_.n_bins))
      throw std::invalid_argument("FrontierScoreMemory: node " + std::to_string(id) + " has " +
                                  std::to_string(fresh[i].scores.size()) + " scores, N_bins is " +
                                  std::to_string(params_.n_bins));
  }

  // The authors keep scores per node id; the literal Algorithm 8 forgets a node that
  // leaves F^geo_t, so a frontier flag that flickers with the map resets it to s_def.
  std::unordered_map<NodeId, Entry> next;
  if (params_.keep_left_frontiers) next = entries_;
  next.reserve(frontiers.size());
  for (size_t i = 0; i < frontiers.size(); ++i) {
    const FrontierNode& v = frontiers[i];
    const auto previous = entries_.find(v.id);
    const bool is_new = previous == entries_.end();
    const float d = float(groundDistance(robot, v.position));
    Entry e;
    if (fresh[i].valid && (is_new || d < previous->second.D))
      e = scored(is_new ? nullptr : &previous->second, fresh[i].scores, d);
    else if (!is_new)
      e = previous->second;
    else if (const Entry* near = nearestScored(v.position.head<2>()))
      e = {near->scores, std::numeric_limits<float>::infinity(), Source::kInherited};
    else
      e = {defaultScores(v.frontier_heading), std::numeric_limits<float>::infinity(),
           Source::kDefault};
    // D = 0 can never be undercut: a removed neighbourhood is never re-scored.
    if (e.source != Source::kRemoved && nearRemoved(v.position))
      e = {std::vector<float>(params_.n_bins, 0.0f), 0.0f, Source::kRemoved};
    e.position = v.position.head<2>();
    next[v.id] = std::move(e);
  }
  entries_ = std::move(next);
}

const FrontierScoreMemory::Entry* FrontierScoreMemory::nearestScored(const Eigen::Vector2d& position) const {
  const Entry* best = nullptr;
  double best_distance = params_.inherit_radius;
  if (!(best_distance > 0.0)) return nullptr;
  for (const auto& [id, e] : entries_) {
    const double d = (e.position - position).norm();
    if (e.source == Source::kScored && d <= best_distance) {
      best = &e;
      best_distance = d;
    }
  }
  return best;
}

FrontierScoreMemory::Entry FrontierScoreMemory::scored(const Entry* previous,
                                                       const std::vector<float>& scores, float d) const {
  const float w = 1.0f / std::max(d, 1.0f);
  if (!params_.fuse_views || previous == nullptr || previous->source != Source::kScored)
    return {scores, d, Source::kScored, w};
  Entry e{previous->scores, d, Source::kScored, previous->weight + w};
  for (size_t k = 0; k < e.scores.size(); ++k)
    e.scores[k] = (previous->weight * previous->scores[k] + w * scores[k]) / e.weight;
  return e;
}

void FrontierScoreMemory::addRemovedFrontier(const Eigen::Vector2d& position) {
  if (!position.allFinite())
    throw std::invalid_argument("FrontierScoreMemory: the removed frontier is not finite");
  removed_.push_back(position);
}

const FrontierScoreMemory::Entry* FrontierScoreMemory::find(NodeId id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<float> FrontierScoreMemory::defaultScores(const Eigen::Vector2d& frontier_heading) const {
  std::vector<float> s(params_.n_bins, params_.s_def);
  if (params_.s_def_sigma_deg <= 0.0 || frontier_heading.norm() < 1e-9) return s;
  const double heading = std::atan2(frontier_heading.y(), frontier_heading.x());
  const double sigma = params_.s_def_sigma_deg * M_PI / 180.0;
  for (int k = 0; k < params_.n_bins; ++k) {
    const double diff = std::remainder(2.0 * M_PI * k / params_.n_bins - heading, 2.0 * M_PI);
    s[k] = float(params_.s_def * std::exp(-diff * diff / (2.0 * sigma * sigma)));
  }
  return s;
}

bool FrontierScoreMemory::nearRemoved(const Eigen::Vector3d& position) const {
  for (const Eigen::Vector2d& r : removed_)
    if ((r - position.head<2>()).norm() <= params_.r_removed) return true;
  return false;
}

}  // namespace wildos
