// CameraRenderer: depth, labels, masks and the visual frontier ground truth of
// rendered pixels against geometry worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "wildos_sim/sensors/camera_renderer.h"

namespace wildos_sim {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kHeight = 0.7;

// 161 x 121 with a 90 deg field of view: the principal point is pixel (80, 60)
// and fx = fy = 80.5.
PinholeCamera smallCamera() { return PinholeCamera::fromFov(161, 121, M_PI / 2); }

// Optical frame at (0, 0, 0.7) looking along +x.
Eigen::Isometry3d lookingEast() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1,
      -1, 0, 0,
      0, -1, 0;
  t.translation() = Vector3d(0, 0, kHeight);
  return t;
}

World grassField() {
  World w;
  w.min = Vec2(-60, -60);
  w.max = Vec2(60, 60);
  w.default_ground = GroundClass::kGrass;
  return w;
}

Obstacle wallAt(double x, double y0, double y1, double height) {
  Obstacle o;
  o.kind = ObstacleKind::kWall;
  o.shape = Obstacle::Shape::kPolyline;
  o.points = {Vec2(x, y0), Vec2(x, y1)};
  o.thickness = 0.2;
  o.height = height;
  o.colour = Eigen::Vector3f(0.6f, 0.6f, 0.6f);
  return o;
}

struct Scene {
  explicit Scene(World w, RenderSettings s = RenderSettings())
      : world(std::move(w)), raster(world), index(world), renderer(world, raster, index, s) {}
  CameraFrame render(const std::string& target = "") const {
    CameraFrame f;
    renderer.render(smallCamera(), lookingEast(), f, target);
    return f;
  }
  World world;
  WorldRaster raster;
  ObstacleIndex index;
  CameraRenderer renderer;
};

size_t count(const std::vector<uint8_t>& mask) {
  size_t n = 0;
  for (uint8_t m : mask) n += m;
  return n;
}

TEST(CameraRenderer, WallGroundAndSkyPixels) {
  World w = grassField();
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kBox;
  wall.center = Vec2(10.25, 0);  // near face at x = 10
  wall.half_size = Vec2(0.25, 40);
  wall.height = 3.0;
  w.obstacles.push_back(wall);
  const Scene scene(w);
  const CameraFrame f = scene.render();
  ASSERT_EQ(f.width, 161);
  ASSERT_EQ(f.height, 121);
  ASSERT_EQ(f.rgb.size(), 3u * 161 * 121);

  // The wall is a plane 10 m ahead: depth (optical z) 10 m at every wall pixel.
  for (int u : {5, 80, 150}) {
    const size_t i = f.index(u, 60);
    EXPECT_NEAR(f.depth[i], 10.0, 1e-4) << u;
    EXPECT_EQ(f.label[i], obstacleLabel(ObstacleKind::kWall));
    EXPECT_EQ(f.instance[i], 0);
    EXPECT_EQ(f.traversability[i], 0.0f);
  }
  // Its top edge is 2.3 m above the camera at 10 m: 18.5 rows above the centre.
  EXPECT_EQ(f.label[f.index(80, 43)], obstacleLabel(ObstacleKind::kWall));
  EXPECT_EQ(f.label[f.index(80, 40)], kLabelSky);

  // Ground 20 rows below the centre: depression atan(20 / 80.5), distance h / tan.
  const size_t g = f.index(80, 80);
  EXPECT_NEAR(f.depth[g], kHeight * 80.5 / 20.0, 1e-4);
  EXPECT_EQ(f.label[g], static_cast<uint8_t>(GroundClass::kGrass));
  EXPECT_EQ(f.instance[g], -1);
  EXPECT_FLOAT_EQ(f.traversability[g], groundTraversability(GroundClass::kGrass));
  // Off-axis ground pixels keep the optical depth of their row (level camera).
  EXPECT_NEAR(f.depth[f.index(10, 80)], kHeight * 80.5 / 20.0, 1e-4);

  // Sky above the wall: infinite depth, no instance, nothing traversable.
  const size_t s = f.index(80, 5);
  EXPECT_TRUE(std::isinf(f.depth[s]));
  EXPECT_EQ(f.label[s], kLabelSky);
  EXPECT_EQ(f.instance[s], -1);
  EXPECT_EQ(f.traversability[s], 0.0f);
  // Sky is brighter and bluer than grass.
  EXPECT_GT(f.rgb[3 * s + 2], f.rgb[3 * g + 2]);
}

TEST(CameraRenderer, ObjectMaskCoversTheNamedObject) {
  World w = grassField();
  Obstacle flag;
  flag.kind = ObstacleKind::kObject;
  flag.shape = Obstacle::Shape::kCylinder;
  flag.center = Vec2(6, 1.5);
  flag.radius = 0.5;
  flag.height = 2.0;
  flag.colour = Eigen::Vector3f(1.0f, 0.5f, 0.0f);
  flag.object = 0;
  w.obstacles.push_back(wallAt(20, -30, 30, 2.0));
  w.obstacles.push_back(flag);
  TargetObject obj;
  obj.name = "orange flag";
  obj.obstacle = 1;
  obj.position = flag.center;
  w.objects.push_back(obj);
  const Scene scene(w);
  const CameraFrame f = scene.render("orange flag");

  Vector2d px;
  ASSERT_TRUE(smallCamera().project(lookingEast().inverse() * Vector3d(5.5, 1.5, 1.0), px));
  const size_t c =
      f.index(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  EXPECT_EQ(f.object_mask[c], 1);
  EXPECT_EQ(f.instance[c], 1);
  EXPECT_NEAR(f.depth[c], 5.5, 0.05);
  EXPECT_EQ(f.label[c], obstacleLabel(ObstacleKind::kObject));
  size_t on_object = 0;
  for (size_t i = 0; i < f.object_mask.size(); ++i) {
    EXPECT_EQ(f.object_mask[i] == 1, f.instance[i] == 1);
    on_object += f.object_mask[i];
  }
  // About 1 m wide at 5.5 m and 2 m tall: roughly 14 x 20 px.
  EXPECT_GT(on_object, 150u);
  EXPECT_LT(on_object, 450u);
  EXPECT_EQ(count(scene.render().object_mask), 0u);
  EXPECT_EQ(count(scene.render("no such thing").object_mask), 0u);
}

TEST(CameraRenderer, GroundClassesLabelsAndTextures) {
  World w = grassField();
  GroundRegion gravel, asphalt;
  gravel.ground = GroundClass::kGravel;
  gravel.shape = GroundRegion::Shape::kRectangle;
  gravel.center = Vec2(4, 2.5);
  gravel.radii = Vec2(2, 2);
  asphalt = gravel;
  asphalt.ground = GroundClass::kAsphalt;
  asphalt.center = Vec2(4, -2.5);
  w.ground = {gravel, asphalt};
  const Scene scene(w);
  const CameraFrame f = scene.render();
  // Ground at (4, +-2.5) projects to u = 80 -+ 80.5 * 2.5 / 4, v = 60 + 80.5 * 0.7 / 4.
  const int v = static_cast<int>(std::lround(60 + 80.5 * kHeight / 4));
  const size_t on_gravel = f.index(static_cast<int>(std::lround(80 - 80.5 * 2.5 / 4)), v);
  const size_t on_asphalt = f.index(static_cast<int>(std::lround(80 + 80.5 * 2.5 / 4)), v);
  EXPECT_EQ(f.label[on_gravel], static_cast<uint8_t>(GroundClass::kGravel));
  EXPECT_EQ(f.label[on_asphalt], static_cast<uint8_t>(GroundClass::kAsphalt));
  EXPECT_FLOAT_EQ(f.traversability[on_gravel], groundTraversability(GroundClass::kGravel));
  EXPECT_FLOAT_EQ(f.traversability[on_asphalt], groundTraversability(GroundClass::kAsphalt));
  // Mean brightness and texture contrast differ by class.
  double sum[2] = {0, 0}, sq[2] = {0, 0};
  size_t n[2] = {0, 0};
  for (size_t i = 0; i < f.label.size(); ++i) {
    const int k = f.label[i] == static_cast<uint8_t>(GroundClass::kGravel)    ? 0
                  : f.label[i] == static_cast<uint8_t>(GroundClass::kAsphalt) ? 1
                                                                             : -1;
    if (k < 0) continue;
    const double y = (f.rgb[3 * i] + f.rgb[3 * i + 1] + f.rgb[3 * i + 2]) / 3.0;
    sum[k] += y;
    sq[k] += y * y;
    ++n[k];
  }
  ASSERT_GT(n[0], 100u);
  ASSERT_GT(n[1], 100u);
  const double mean_gravel = sum[0] / n[0], mean_asphalt = sum[1] / n[1];
  EXPECT_GT(mean_gravel, mean_asphalt + 30);
  EXPECT_GT(std::sqrt(sq[0] / n[0] - mean_gravel * mean_gravel), 3.0);  // textured, not flat
}

TEST(CameraRenderer, FrontierAtTheSidesOfAGapAndNotInTheOpenField) {
  // A wall across the view at 15 m with a 4 m opening; grass beyond it up to the
  // world's edge at 60 m.
  World w = grassField();
  w.obstacles.push_back(wallAt(15, -40, -2, 2.5));
  w.obstacles.push_back(wallAt(15, 2, 40, 2.5));
  const Scene scene(w);
  const CameraFrame f = scene.render();
  // The wall ends (at y = +-1.9 with the half-thickness caps) project to these columns.
  const double left_edge = 80 - 80.5 * 1.9 / 15, right_edge = 80 + 80.5 * 1.9 / 15;
  const int reach = scene.renderer.settings().frontier_reach;
  size_t by_left_end = 0, by_right_end = 0, below_sky = 0;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const size_t i = f.index(u, v);
      if (!f.frontier[i]) continue;
      // Only traversable ground seen through the opening, beyond the wall, is a frontier:
      // beside the wall's ends (the opening's sides) or where the field seen through it
      // meets the sky at the horizon (row 60 looks level; row 61 meets the ground at 56 m).
      EXPECT_EQ(f.label[i], static_cast<uint8_t>(GroundClass::kGrass));
      EXPECT_GT(f.depth[i], 15.5) << u << "," << v;
      EXPECT_GT(u, left_edge - reach - 1);
      EXPECT_LT(u, right_edge + reach + 1);
      const bool by_left = std::abs(u - left_edge) <= reach + 1;
      const bool by_right = std::abs(u - right_edge) <= reach + 1;
      const bool horizon = v - 60 <= reach && f.label[f.index(u, 60)] == kLabelSky;
      EXPECT_TRUE(by_left || by_right || horizon) << u << "," << v;
      by_left_end += by_left && !horizon;
      by_right_end += by_right && !horizon;
      below_sky += horizon;
    }
  }
  EXPECT_GT(by_left_end, 0u);
  EXPECT_GT(by_right_end, 0u);
  EXPECT_GT(below_sky, 4u);
}

TEST(CameraRenderer, NoFrontierWhereTheFieldEndsAtAWallOrWater) {
  World w = grassField();
  GroundRegion pond;
  pond.ground = GroundClass::kWater;
  pond.shape = GroundRegion::Shape::kRectangle;
  pond.center = Vec2(6.5, 0);
  pond.radii = Vec2(1.5, 50);  // water from 5 to 8 m across the whole view
  w.ground.push_back(pond);
  w.obstacles.push_back(wallAt(12, -50, 50, 3.0));
  const Scene scene(w);
  const CameraFrame f = scene.render();
  EXPECT_EQ(count(f.frontier), 0u);
  // The water is seen, and is not traversable.
  const size_t water = f.index(80, static_cast<int>(std::lround(60 + 80.5 * kHeight / 6.5)));
  EXPECT_EQ(f.label[water], static_cast<uint8_t>(GroundClass::kWater));
  EXPECT_EQ(f.traversability[water], 0.0f);
}

TEST(CameraRenderer, FrontierWhereTheFieldRunsOutOfSight) {
  // With a 30 m visual range the open field ends in "sky" at 30 m: the region
  // goes on out of sight there, and nowhere else.
  RenderSettings s;
  s.max_range = 30.0;
  const Scene scene(grassField(), s);
  const CameraFrame f = scene.render();
  // At the centre column, rows 62 and 63 are ground at 28.2 m and 18.8 m; row 61 would be 56 m.
  EXPECT_EQ(f.label[f.index(80, 61)], kLabelSky);
  EXPECT_EQ(f.frontier[f.index(80, 62)], 1);
  EXPECT_EQ(f.frontier[f.index(80, 63)], 1);
  EXPECT_EQ(f.frontier[f.index(80, 64)], 0);
  for (int u = 0; u < f.width; ++u) {
    int in_column = 0;
    for (int v = 0; v < f.height; ++v) {
      const size_t i = f.index(u, v);
      in_column += f.frontier[i];
      if (f.frontier[i]) {
        EXPECT_GT(f.depth[i], 12.0);  // the band is 2 rows deep: 18.8 m and 14.1 m at most
      }
    }
    EXPECT_GE(in_column, 1) << u;
    EXPECT_LE(in_column, 2) << u;
  }
}

TEST(CameraRenderer, RigAtBothResolutionsIsDeterministic) {
  World w = grassField();
  w.obstacles.push_back(wallAt(8, -3, 3, 2.0));
  const Scene scene(w);
  for (const CameraRig& rig : {CameraRig(), CameraRig().resized(480, 270)}) {
    std::vector<CameraFrame> a, b;
    scene.renderer.renderRig(rig, wildos::Pose2D{}, a);
    scene.renderer.renderRig(rig, wildos::Pose2D{}, b);
    ASSERT_EQ(a.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(a[k].width, rig.camera(k).width);
      EXPECT_EQ(a[k].height, rig.camera(k).height);
      EXPECT_EQ(a[k].rgb, b[k].rgb);
      EXPECT_EQ(a[k].label, b[k].label);
    }
    // The front camera looks at the wall's centre, 7.7 m ahead of the lens.
    const CameraFrame& front = a[1];
    const size_t centre = front.index(front.width / 2, front.height / 2);
    EXPECT_EQ(front.label[centre], obstacleLabel(ObstacleKind::kWall));
    EXPECT_NEAR(front.depth[centre], 8.0 - 0.1 - 0.3, 1e-3);
  }
}

}  // namespace
}  // namespace wildos_sim
