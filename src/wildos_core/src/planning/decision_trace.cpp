#include "wildos_core/planning/decision_trace.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace wildos {
namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json point(const Eigen::Vector2d& p) { return json::array({number(p.x()), number(p.y())}); }

json choice(const std::optional<FrontierChoice>& c) {
  if (!c) return nullptr;
  return {{"id", c->id},       {"position", point(c->position)},
          {"bin", c->bin},     {"s", number(c->score)},
          {"z", number(c->z)}, {"d_safe", number(c->safe_distance)},
          {"path_cost", number(c->path_cost)}, {"cost", number(c->cost)}};
}

std::string metres(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m", d);
  return buf;
}

}  // namespace

DecisionTrace::DecisionTrace(const DecisionTraceParams& params) : params_(params) {
  for (double v : {params.reversal_angle_deg, params.min_local_goal_distance,
                   params.goal_move_distance, params.frontier_separation})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("DecisionTrace: parameters must be finite and >= 0");
}

void DecisionTrace::reset() {
  last_.reset();
  last_direction_.reset();
  reversals_ = 0;
}

void DecisionTrace::add(DecisionRecord& r) {
  r.first = !last_ && !r.goal_source.empty();
  if (r.first) r.why = "first decision";
  if (last_) {
    const DecisionRecord& l = *last_;
    if (r.goal_source != l.goal_source ||
        (r.goal - l.goal).norm() > params_.goal_move_distance) {
      r.goal_switch = true;
      r.why = !r.goal_event.empty()       ? r.goal_event
              : r.goal_source != l.goal_source ? "goal source " + l.goal_source + " -> " + r.goal_source
                                               : "goal moved " + metres((r.goal - l.goal).norm());
    }
    if (r.chosen && l.chosen && r.chosen->id != l.chosen->id &&
        (r.chosen->position - l.chosen->position).norm() > params_.frontier_separation) {
      r.frontier_switch = true;
      if (!r.goal_switch) {
        r.why = r.blacklisted.empty() ? "frontier " + std::to_string(l.chosen->id) + " -> " +
                                            std::to_string(r.chosen->id) + " (cheaper now)"
                                      : "frontier " + std::to_string(l.chosen->id) +
                                            " blacklisted (no progress)";
      }
    }
  }
  const Eigen::Vector2d offset = r.local_goal - r.robot;
  const double d = offset.norm();
  if (std::isfinite(d) && d >= params_.min_local_goal_distance) {
    const Eigen::Vector2d direction = offset / d;
    if (last_direction_ &&
        last_direction_->dot(direction) < std::cos(params_.reversal_angle_deg * M_PI / 180.0)) {
      r.reversal = true;
      ++reversals_;
      if (r.why.empty()) r.why = "local goal reversed";
    }
    last_direction_ = direction;
  }
  if (!r.goal_source.empty()) last_ = r;
}

std::string toJsonLine(const DecisionRecord& r) {
  json blacklisted = json::array();
  for (NodeId id : r.blacklisted) blacklisted.push_back(id);
  json rejected = json::array();
  for (const Eigen::Vector2d& g : r.rejected_goals) rejected.push_back(point(g));
  json nearby = json::array();
  for (const DecisionRecord::NearbyExit& e : r.nearby)
    nearby.push_back({{"id", e.id}, {"position", point(e.position)}, {"s", number(e.score)},
                      {"d_safe", number(e.safe_distance)}, {"exit_cost", number(e.exit_cost)}});
  const json j = {{"stamp", number(r.stamp)},
                  {"robot", point(r.robot)},
                  {"goal", point(r.goal)},
                  {"goal_source", r.goal_source},
                  {"status", r.status},
                  {"local_goal", point(r.local_goal)},
                  {"chosen", choice(r.chosen)},
                  {"runner_up", choice(r.runner_up)},
                  {"nearby", nearby},
                  {"held_by_commitment", r.held_by_commitment},
                  {"visual_layer_ignored", r.visual_layer_ignored},
                  {"blacklisted", blacklisted},
                  {"rejected_goals", rejected},
                  {"first", r.first},
                  {"frontier_switch", r.frontier_switch},
                  {"goal_switch", r.goal_switch},
                  {"reversal", r.reversal},
                  {"why", r.why},
                  {"planning_time_ms", number(r.planning_time_ms)}};
  return j.dump();
}

}  // namespace wildos
