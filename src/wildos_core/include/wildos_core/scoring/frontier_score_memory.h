// FrontierScoreMemory: S_t and D_t of the scored navigation graph, per frontier node
// id — Algorithm 8's bookkeeping around the scorer:
//  - pi(v) invalid and v new (not in F^geo_{t-1}): S = s_def, D = +inf;
//  - pi(v) valid and (v new or d(x_T, v) < D_{t-1}(v)): S = the fresh scores, D = d;
//  - otherwise S, D are kept (also while v is not visible).
// A node that leaves F^geo_t keeps its entry (keep_left_frontiers, the authors' per-id
// memory) and finds it again if it becomes a frontier again; without that option it is
// forgotten and comes back new, as in the literal Algorithm 8.
// Distances are on the ground plane (xy), as the scorer's d^score_max.
#pragma once

#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/scoring/scoring_types.h"

namespace wildos {

struct FrontierScoreMemoryParams {
  int n_bins = 16;     // N_bins
  float s_def = 0.3f;  // s_def: default score of a never-scored frontier
  // Authors' refinement: the default is s_def * exp(-dtheta^2 / (2 sigma^2)), dtheta
  // the angle between bin k and the node's frontier heading — unseen frontiers rank
  // by where they open to rather than all alike. 0 = flat s_def (the paper); a node
  // without a frontier heading gets the flat default either way.
  double s_def_sigma_deg = 80.0;
  // Authors' refinement: frontier nodes within r_removed [m] of a removed frontier
  // (one the caller gave up on, e.g. blacklisted by the planner) score 0, for good.
  double r_removed = 0.75;
  // Keep the entries of nodes that leave F^geo_t. The navigation graph's frontier flag
  // flickers as the rolling map changes at its edge; forgetting resets such a node to
  // s_def, which made the planner switch between frontiers every few graphs
  // (docs/RESULTS.md). false = the literal Algorithm 8.
  bool keep_left_frontiers = true;
  // Fuse a node's scores over the views that scored it (a mean weighted by 1 / distance,
  // so nearer views count more) instead of the nearest view's alone. With the last view
  // winning, one noisy frame moved a score by 0.3 and, through alpha = 20, the planner's
  // choice; false = Algorithm 8's replacement.
  bool fuse_views = false;
  // [m] Beyond the paper: a new frontier node that no camera has scored yet takes the
  // scores of the nearest scored node this close (until a camera scores it). The graph
  // adds the next node of a frontier where the robot stands, a frame or more before a
  // camera scores it; at s_def (0.3 against 0.8-0.95 for the open ground it carries on)
  // the frontier ahead cost three times more for that moment, and the robot turned
  // back. 0: the paper's s_def.
  double inherit_radius = 0.0;
};

class FrontierScoreMemory {
 public:
  enum class Source { kDefault, kInherited, kScored, kRemoved };
  struct Entry {
    std::vector<float> scores;  // S(v): N_bins values
    float D = 0.0f;             // D(v): robot distance when scored; +inf for a default
    Source source = Source::kDefault;
    float weight = 0.0f;        // sum of the fused views' weights (fuse_views)
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the node's, at its last update
  };

  // Throws std::invalid_argument for invalid parameters.
  explicit FrontierScoreMemory(const FrontierScoreMemoryParams& params = {});

  // Whether Algorithm 8 takes fresh scores for this node now: it is new, or the robot
  // is closer to it than at its last scoring. Lets the caller skip the others.
  bool wantsScore(const FrontierNode& node, const Eigen::Vector3d& robot) const;

  // One frame of Algorithm 8 over F^geo_t = frontiers; fresh[i] is the scorer's
  // answer for frontiers[i] (valid = false when not visible or not asked). Throws
  // std::invalid_argument when the sizes differ, an id repeats, a valid answer has
  // the wrong number of bins or a position is not finite; nothing changes then.
  void update(const std::vector<FrontierNode>& frontiers, const std::vector<NodeScore>& fresh,
              const Eigen::Vector3d& robot);

  // Frontier nodes within r_removed of `position` score 0 from the next update on.
  // Throws std::invalid_argument for a non-finite position.
  void addRemovedFrontier(const Eigen::Vector2d& position);

  // The entry of a node in the last update's F^geo_t, or nullptr.
  const Entry* find(NodeId id) const;
  const std::unordered_map<NodeId, Entry>& entries() const { return entries_; }
  size_t size() const { return entries_.size(); }

  // The nearest entry scored by a camera within inherit_radius of `position`, or nullptr.
  const Entry* nearestScored(const Eigen::Vector2d& position) const;

  // s_def per bin for a node with this frontier heading (zero = unknown).
  std::vector<float> defaultScores(const Eigen::Vector2d& frontier_heading) const;

  const FrontierScoreMemoryParams& params() const { return params_; }
  // New parameters from the next update on, the scores kept (a live reconfiguration).
  // Default-scored nodes take the new s_def at once (their scores are s_def times the
  // heading's weight); from s_def 0 they stay 0 until scored. Throws
  // std::invalid_argument as the constructor does, or when N_bins changes; nothing
  // changes then.
  void setParams(const FrontierScoreMemoryParams& params);

 private:
  bool nearRemoved(const Eigen::Vector3d& position) const;
  // The entry after a fresh scoring at distance d (fused with `previous` if asked).
  Entry scored(const Entry* previous, const std::vector<float>& scores, float d) const;

  FrontierScoreMemoryParams params_;
  std::unordered_map<NodeId, Entry> entries_;
  std::vector<Eigen::Vector2d> removed_;
};

}  // namespace wildos
