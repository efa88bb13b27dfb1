#include "wildos_sim/mission/fault_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace wildos_sim {

namespace {

const char* const kUsage =
    "camera_silent:CAMERA:at=T:for=D | tf_missing:at=T:for=D | clock_back:at=T:by=N | "
    "malformed:at=T:for=D (T, D, N in mission seconds)";

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
}

std::vector<std::string> split(const std::string& s, const std::string& separators) {
  std::vector<std::string> out;
  std::string part;
  for (char c : s) {
    if (separators.find(c) != std::string::npos) {
      out.push_back(trim(part));
      part.clear();
    } else {
      part += c;
    }
  }
  out.push_back(trim(part));
  return out;
}

[[noreturn]] void refuse(const std::string& fault, const std::string& why) {
  throw std::invalid_argument("fault '" + fault + "': " + why + " (expected " + kUsage + ")");
}

double seconds(const std::string& fault, const std::string& key, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < 0.0)
    refuse(fault, key + "=" + text + " is not a finite number of seconds >= 0");
  return v;
}

Fault parseOne(const std::string& text) {
  const std::vector<std::string> fields = split(text, ":");
  static const std::map<std::string, FaultKind> kinds{{"camera_silent", FaultKind::kCameraSilent},
                                                      {"tf_missing", FaultKind::kTfMissing},
                                                      {"clock_back", FaultKind::kClockBack},
                                                      {"malformed", FaultKind::kMalformed}};
  const auto kind = kinds.find(fields[0]);
  if (kind == kinds.end()) refuse(text, "unknown kind '" + fields[0] + "'");
  Fault f;
  f.kind = kind->second;
  size_t first_key = 1;
  if (f.kind == FaultKind::kCameraSilent) {
    if (fields.size() < 2 || fields[1].empty() || fields[1].find('=') != std::string::npos)
      refuse(text, "camera_silent needs a camera name after the kind");
    f.camera = fields[1].rfind("camera_", 0) == 0 ? fields[1].substr(7) : fields[1];
    first_key = 2;
  }
  std::map<std::string, double> values;
  for (size_t i = first_key; i < fields.size(); ++i) {
    const size_t eq = fields[i].find('=');
    if (eq == std::string::npos) refuse(text, "'" + fields[i] + "' is not KEY=SECONDS");
    const std::string key = fields[i].substr(0, eq);
    const bool known = key == "at" || (key == "by" ? f.kind == FaultKind::kClockBack
                                                   : key == "for" && f.kind != FaultKind::kClockBack);
    if (!known) refuse(text, "no key '" + key + "' for " + FaultSchedule::name(f.kind));
    if (values.count(key)) refuse(text, "'" + key + "' given twice");
    values[key] = seconds(text, key, fields[i].substr(eq + 1));
  }
  const std::string length_key = f.kind == FaultKind::kClockBack ? "by" : "for";
  for (const std::string& key : {std::string("at"), length_key})
    if (!values.count(key)) refuse(text, "'" + key + "=' is missing");
  f.at = values["at"];
  if (f.kind == FaultKind::kClockBack) f.by = values["by"];
  else f.duration = values["for"];
  if (values[length_key] <= 0.0) refuse(text, length_key + " must be > 0 s");
  return f;
}

}  // namespace

FaultSchedule FaultSchedule::parse(const std::string& spec) {
  FaultSchedule schedule;
  const std::string all = trim(spec);
  if (all.empty() || all == "none") return schedule;
  for (const std::string& text : split(all, ";,")) {
    if (text.empty()) continue;  // "a;;b" or a trailing ';'
    schedule.faults_.push_back(parseOne(text));
  }
  // ROS time cannot go below 0: every jump must leave the stack's clock positive.
  for (const Fault& f : schedule.faults_) {
    if (f.kind != FaultKind::kClockBack) continue;
    const double lag = schedule.clockLag(f.at);
    if (lag >= f.at)
      refuse(describe(f), "the clock would jump back to " + std::to_string(f.at - lag) +
                              " s; a jump back must leave it above 0 (by < at minus earlier jumps)");
  }
  return schedule;
}

void FaultSchedule::checkCameras(const std::vector<std::string>& cameras) const {
  for (const Fault& f : faults_) {
    if (f.kind != FaultKind::kCameraSilent) continue;
    if (std::find(cameras.begin(), cameras.end(), f.camera) != cameras.end()) continue;
    std::string names;
    for (const std::string& c : cameras) names += (names.empty() ? "camera_" : ", camera_") + c;
    throw std::invalid_argument("fault '" + describe(f) + "': no camera 'camera_" + f.camera +
                                "'; the cameras are " + (names.empty() ? "none (cameras off)" : names));
  }
}

bool FaultSchedule::cameraSilent(const std::string& camera, double t) const {
  return std::any_of(faults_.begin(), faults_.end(), [&](const Fault& f) {
    return f.kind == FaultKind::kCameraSilent && f.camera == camera && f.activeAt(t);
  });
}

bool FaultSchedule::tfMissing(double t) const {
  return std::any_of(faults_.begin(), faults_.end(),
                     [&](const Fault& f) { return f.kind == FaultKind::kTfMissing && f.activeAt(t); });
}

bool FaultSchedule::malformed(double t) const {
  return std::any_of(faults_.begin(), faults_.end(),
                     [&](const Fault& f) { return f.kind == FaultKind::kMalformed && f.activeAt(t); });
}

double FaultSchedule::clockLag(double t) const {
  double lag = 0.0;
  for (const Fault& f : faults_)
    if (f.kind == FaultKind::kClockBack && t >= f.at) lag += f.by;
  return lag;
}

std::vector<std::string> FaultSchedule::transitions(double from, double to) const {
  std::vector<std::string> out;
  for (const Fault& f : faults_) {
    if (f.at > from && f.at <= to) out.push_back("start " + describe(f));
    if (f.duration > 0.0 && f.end() > from && f.end() <= to) out.push_back("end " + describe(f));
  }
  return out;
}

Corruption FaultSchedule::corruption(uint64_t message_index) {
  static const Corruption order[] = {Corruption::kTruncatedData, Corruption::kWrongStep,
                                     Corruption::kWrongEncoding, Corruption::kNanValues,
                                     Corruption::kMismatchedSize};
  return order[message_index % 5];
}

const char* FaultSchedule::name(Corruption c) {
  switch (c) {
    case Corruption::kTruncatedData: return "truncated data";
    case Corruption::kWrongStep: return "wrong step";
    case Corruption::kWrongEncoding: return "wrong encoding";
    case Corruption::kNanValues: return "NaN values";
    case Corruption::kMismatchedSize: return "mismatched size";
  }
  return "?";
}

const char* FaultSchedule::name(FaultKind k) {
  switch (k) {
    case FaultKind::kCameraSilent: return "camera_silent";
    case FaultKind::kTfMissing: return "tf_missing";
    case FaultKind::kClockBack: return "clock_back";
    case FaultKind::kMalformed: return "malformed";
  }
  return "?";
}

std::string FaultSchedule::describe(const Fault& f) {
  char buf[160];
  if (f.kind == FaultKind::kClockBack)
    std::snprintf(buf, sizeof(buf), "clock_back:at=%g:by=%g", f.at, f.by);
  else if (f.kind == FaultKind::kCameraSilent)
    std::snprintf(buf, sizeof(buf), "camera_silent:camera_%s:at=%g:for=%g", f.camera.c_str(), f.at, f.duration);
  else
    std::snprintf(buf, sizeof(buf), "%s:at=%g:for=%g", name(f.kind), f.at, f.duration);
  return buf;
}

}  // namespace wildos_sim
