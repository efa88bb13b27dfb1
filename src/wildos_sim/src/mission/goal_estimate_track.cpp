#include "wildos_sim/mission/goal_estimate_track.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace wildos_sim {

GoalEstimateTrack::GoalEstimateTrack(const Vec2& object, double near_range)
    : object_(object), near_range_(near_range) {}

void GoalEstimateTrack::addRobot(double t, const Vec2& robot) {
  if (near_time_ || (robot - object_).norm() > near_range_) return;
  near_time_ = t;
  if (!estimates_.empty()) at_near_ = estimates_.back();
}

void GoalEstimateTrack::addEstimate(double t, const Vec2& robot, const Vec2& estimate) {
  if (!std::isfinite(estimate.x()) || !std::isfinite(estimate.y())) return;
  addRobot(t, robot);
  Estimate e;
  e.time_s = t;
  e.position = estimate;
  e.error_m = (estimate - object_).norm();
  e.range_m = (robot - object_).norm();
  estimates_.push_back(e);
}

void GoalEstimateTrack::addGoalSource(double t, bool from_estimate) {
  if (from_estimate && !switch_time_) switch_time_ = t;
}

std::optional<GoalEstimateTrack::Estimate> GoalEstimateTrack::first() const {
  if (estimates_.empty()) return std::nullopt;
  return estimates_.front();
}

std::optional<GoalEstimateTrack::Estimate> GoalEstimateTrack::last() const {
  if (estimates_.empty()) return std::nullopt;
  return estimates_.back();
}

namespace {

std::string number(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return "null";
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << *v;
  return s.str();
}

}  // namespace

void GoalEstimateTrack::writeJson(std::ostream& out, const std::string& indent) const {
  const std::string in = indent + "  ";
  const std::optional<Estimate> a = first(), z = last();
  auto field = [&](const std::optional<Estimate>& e, double Estimate::*member) {
    return number(e ? std::optional<double>((*e).*member) : std::nullopt);
  };
  // Named after the range, e.g. "error_at_50m_m": what a reader of results.json looks for.
  const std::string near = std::to_string(std::lround(near_range_)) + "m";
  out << "{\n"
      << in << "\"object\": [" << number(object_.x()) << ", " << number(object_.y()) << "],\n"
      << in << "\"estimates\": " << estimates_.size() << ",\n"
      << in << "\"first_time_s\": " << field(a, &Estimate::time_s) << ",\n"
      << in << "\"first_error_m\": " << field(a, &Estimate::error_m) << ",\n"
      << in << "\"first_range_m\": " << field(a, &Estimate::range_m) << ",\n"
      << in << "\"time_at_" << near << "_s\": " << number(near_time_) << ",\n"
      << in << "\"error_at_" << near << "_m\": " << field(at_near_, &Estimate::error_m) << ",\n"
      << in << "\"final_error_m\": " << field(z, &Estimate::error_m) << ",\n"
      << in << "\"final_position\": "
      << (z ? "[" + number(z->position.x()) + ", " + number(z->position.y()) + "]" : "null") << ",\n"
      << in << "\"goal_switch_time_s\": " << number(switch_time_) << "\n"
      << indent << "}";
}

}  // namespace wildos_sim
