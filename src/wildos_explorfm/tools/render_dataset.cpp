// render_dataset: ExploRFM training and evaluation frames from wildos_sim's procedural
// worlds (or one world file), with the simulator's ground truth as labels (paper Sec. V-B
// "Training ExploRFM": traversability from the safe labels, frontiers from the
// visual-frontier truth).
//
//   render_dataset --out DIR [--frames N] [--worlds K] [--seed S] [--kind offroad|urban|mixed]
//                  [--width W] [--height H] [--object-range MIN,MAX] [--distractor-fences N]
//                  [--world FILE]
//
// Per frame: NNNNN_rgb.png (RGB), NNNNN_trav.png (255 = safe label), NNNNN_frontier.png
// (255 = visual frontier), NNNNN_sem.png (semantic id, names in index.json) and
// NNNNN_object.png (255 = the world's goal object), NNNNN_depth.png (uint16 [cm], 0 = sky or
// beyond 655 m). index.json lists frames and names.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "wildos_sim/sensors/camera_renderer.h"
#include "wildos_sim/world/procedural.h"
#include "wildos_sim/world/world_loader.h"
#include "wildos_sim/world/world_raster.h"

using namespace wildos_sim;

namespace {

struct Options {
  std::string out;
  int frames = 20, worlds = 2, width = 256, height = 144;
  uint32_t seed = 1;
  std::string kind = "offroad";
  // [m] half of the frames view the goal object from this range. The default model of
  // 2026-12-17 was trained from 8-40 m, and its masks of the flag and the golf cart
  // faded at 2-8 m, where a robot confirms the object before it reaches it.
  double object_min = 2.0, object_max = 40.0;
  // Grey fence rings and arcs added to each world, a fifth of the views facing one: hard
  // negatives. The procedural worlds have orange fences in towns only, and the default model
  // of 2026-12-21, which had never seen a grey fence, read fence_corridor's rings as the
  // white water tank.
  int distractor_fences = 0;
  // A world file instead of procedural worlds (--worlds and --kind then do not apply): frames
  // of a mission world, e.g. fence_corridor's rings for the water tank's false positives.
  std::string world_file;
};

bool parseRange(const std::string& v, double& lo, double& hi) {
  return std::sscanf(v.c_str(), "%lf,%lf", &lo, &hi) == 2 && lo > 0.0 && hi > lo;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--out") o.out = v;
    else if (k == "--frames") o.frames = std::stoi(v);
    else if (k == "--worlds") o.worlds = std::stoi(v);
    else if (k == "--seed") o.seed = static_cast<uint32_t>(std::stoul(v));
    else if (k == "--kind") o.kind = v;
    else if (k == "--width") o.width = std::stoi(v);
    else if (k == "--height") o.height = std::stoi(v);
    else if (k == "--world") o.world_file = v;
    else if (k == "--distractor-fences") o.distractor_fences = std::stoi(v);
    else if (k == "--object-range") { if (!parseRange(v, o.object_min, o.object_max)) return false; }
    else return false;
  }
  return !o.out.empty() && o.frames > 0 && o.worlds > 0 && o.distractor_fences >= 0 && (o.kind == "offroad" || o.kind == "urban" || o.kind == "mixed");
}

// Semantic ids: ground classes and obstacle kinds keep their label values; the goal
// objects get their own ids from kFirstObjectId on, so language targets can name them.
constexpr int kFirstObjectId = 64;

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return o + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) {
    std::cerr << "usage: render_dataset --out DIR [--frames N] [--worlds K] [--seed S] "
                 "[--kind offroad|urban|mixed] [--width W] [--height H] [--object-range MIN,MAX] "
                 "[--distractor-fences N] [--world FILE]\n";
    return 2;
  }
  std::map<int, std::string> names;
  for (int g = 0; g < static_cast<int>(GroundClass::kCount); ++g) names[g] = groundClassName(static_cast<GroundClass>(g));
  for (int k = 0; k < static_cast<int>(ObstacleKind::kCount); ++k)
    names[obstacleLabel(static_cast<ObstacleKind>(k))] = obstacleKindName(static_cast<ObstacleKind>(k));
  names[kLabelSky] = "sky";
  const std::vector<std::string> objects{"water tank", "orange flag", "garbage container", "golf cart", "sign"};

  CameraRigConfig rig_config;
  rig_config.width = opt.width;
  rig_config.height = opt.height;
  const CameraRig rig(rig_config);
  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::ofstream index(opt.out + "/index.json");
  if (!index) {
    std::cerr << "render_dataset: cannot write " << opt.out << "/index.json (does the folder exist?)\n";
    return 1;
  }
  index << "{\"width\": " << opt.width << ", \"height\": " << opt.height << ", \"frames\": [";
  int written = 0;
  const int worlds = opt.world_file.empty() ? opt.worlds : 1;
  for (int wi = 0; wi < worlds; ++wi) {
    ProceduralSpec spec;
    spec.seed = opt.seed * 1000 + static_cast<uint32_t>(wi);
    spec.kind = opt.kind == "urban" || (opt.kind == "mixed" && wi % 2 == 1) ? ProceduralSpec::Kind::kUrban
                                                                              : ProceduralSpec::Kind::kOffRoad;
    spec.size = Vec2(140, 140);
    spec.goal_distance = 60.0;
    spec.goal_object = objects[wi % objects.size()];
    World world;
    try {
      world = opt.world_file.empty() ? generateWorld(spec) : loadWorld(opt.world_file);
    } catch (const std::exception& e) {
      std::cerr << "render_dataset: " << e.what() << "\n";
      return 1;
    }
    const std::string kind = !opt.world_file.empty() ? world.name
                             : spec.kind == ProceduralSpec::Kind::kUrban ? "urban" : "offroad";
    spec.goal_object = world.mission.goal_object;
    const Vec2 goal = world.goalPosition();
    const std::vector<Vec2> fence_points = addDistractorFences(world, opt.distractor_fences, spec.seed);
    const WorldRaster raster(world, 0.2);
    const ObstacleIndex obstacles(world);
    RenderSettings settings;
    settings.texture_seed = spec.seed;
    const CameraRenderer renderer(world, raster, obstacles, settings);
    const auto known = std::find(objects.begin(), objects.end(), spec.goal_object);
    const int object_id = kFirstObjectId + static_cast<int>(known - objects.begin());
    names[object_id] = spec.goal_object;
    const int frames = opt.frames / worlds + (wi < opt.frames % worlds ? 1 : 0);
    CameraFrame frame;
    for (int fi = 0; fi < frames;) {
      // Half of the views look at the goal object from the object range through a random
      // camera of the rig (the robot turned so that this camera faces it), so that language
      // targets see it often enough; with distractors a fifth look at a point of a fence from
      // the same range; the rest are anywhere, facing anywhere.
      const size_t cam = static_cast<size_t>(rng() % rig.size());
      Vec2 p;
      double yaw;
      const double view = unit(rng);
      if (view < 0.5 || (view < 0.7 && !fence_points.empty())) {
        const Vec2 target = view < 0.5 ? goal : fence_points[rng() % fence_points.size()];
        const double r = opt.object_min + (opt.object_max - opt.object_min) * unit(rng);
        const double a = 2.0 * M_PI * unit(rng);
        p = target + r * Vec2(std::cos(a), std::sin(a));
        yaw = std::atan2(target.y() - p.y(), target.x() - p.x()) - rig.mount(cam).yaw + 0.4 * (unit(rng) - 0.5);
      } else {
        p = world.min + Vec2(unit(rng) * (world.max - world.min).x(), unit(rng) * (world.max - world.min).y());
        yaw = 2.0 * M_PI * unit(rng);
      }
      if (raster.blockedAt(p)) continue;
      const wildos::Pose2D robot{p.x(), p.y(), yaw};
      renderer.render(rig.camera(cam), rig.opticalInWorld(cam, robot), frame, spec.goal_object);
      const int w = frame.width, h = frame.height;
      cv::Mat rgb(h, w, CV_8UC3, frame.rgb.data()), bgr, trav(h, w, CV_8UC1), front(h, w, CV_8UC1),
          sem(h, w, CV_8UC1), object(h, w, CV_8UC1), depth(h, w, CV_16UC1);
      int near = 0;
      for (int i = 0; i < w * h; ++i) {
        // The safe label the oracle uses too: drivable ground, whatever its grade.
        trav.data[i] = frame.traversability[i] >= settings.traversable_threshold ? 255 : 0;
        front.data[i] = frame.frontier[i] ? 255 : 0;
        object.data[i] = frame.object_mask[i] ? 255 : 0;
        sem.data[i] = frame.object_mask[i] ? static_cast<uint8_t>(object_id) : frame.label[i];
        near += frame.depth[i] < 1.5f;
        const float cm = frame.depth[i] * 100.f;
        depth.at<uint16_t>(i / w, i % w) = std::isfinite(cm) && cm < 65535.f ? static_cast<uint16_t>(cm) : 0;
      }
      if (near > w * h / 2) continue;  // facing a wall from up close teaches nothing
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      char stem[32];
      std::snprintf(stem, sizeof(stem), "%05d", written);
      const std::string base = opt.out + "/" + stem;
      cv::imwrite(base + "_rgb.png", bgr);
      cv::imwrite(base + "_trav.png", trav);
      cv::imwrite(base + "_frontier.png", front);
      cv::imwrite(base + "_sem.png", sem);
      cv::imwrite(base + "_object.png", object);
      cv::imwrite(base + "_depth.png", depth);
      index << (written ? ", " : "") << "{\"stem\": \"" << stem << "\", \"world_seed\": " << spec.seed
            << ", \"kind\": " << jsonString(kind) << ", \"object\": " << jsonString(spec.goal_object) << "}";
      ++written;
      ++fi;
    }
  }
  index << "], \"names\": {";
  bool first = true;
  for (const auto& [id, name] : names) {
    index << (first ? "" : ", ") << "\"" << id << "\": " << jsonString(name);
    first = false;
  }
  index << "}}\n";
  std::cout << "render_dataset: " << written << " frames of " << opt.width << " x " << opt.height << " in "
            << opt.out << "\n";
  return 0;
}
