// OracleVision: the vision maps of Sec. IV-C (T_vis, F_vis, S_vis) made from the
// simulator's ground truth, optionally degraded the way a learned model errs, so
// that navigation can be judged apart from the model and its robustness to
// perception quality measured. The degradations, in order: a Gaussian blur (a
// model's coarse stride-16 features), additive Gaussian noise, missed frontiers
// (whole connected frontier regions dropped) and false frontiers (blobs of
// frontier confidence on random pixels). These are independent from frame to frame;
// the "correlated" preset adds errors that stick to places in the world and last
// (correlated_vision_errors.h), made before the blur and the noise.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "wildos_sim/sensors/camera_renderer.h"
#include "wildos_sim/sensors/correlated_vision_errors.h"

namespace wildos_sim {

struct OracleVisionParams {
  // T_vis is the paper's safe label (what ExploRFM is trained on): 1 where the ground
  // truth's traversability reaches this (every drivable ground class), else 0. The
  // raster's graded values (grass 0.9, sand 0.75) would sit at or below tau_trav = 0.9
  // and make ordinary grass impassable for the scorer.
  float safe_threshold = 0.5f;  // = RenderSettings::traversable_threshold
  // The truth's frontier band is 2-3 px wide; a model's (stride-16 features, upsampling
  // heads) is a thick blob, and the scorer and LRN clean F_vis with an opening of 2 %
  // of the image width that would erase a thin band. So the band is widened by a disc
  // of this radius, a fraction of the image width (14 px at 480). 0: the raw truth.
  double frontier_radius = 0.03;
  double blur_sigma = 0.0;           // [px] at the image's resolution; 0: none
  double noise_sigma = 0.0;          // std. dev. of the noise added to T_vis and F_vis
  double missed_frontier_rate = 0.0; // probability that a frontier region is dropped
  double false_frontiers = 0.0;      // mean number of false frontier blobs per image
  double false_frontier_radius = 0.02;  // blob radius as a fraction of the image width
  uint32_t seed = 0;
  // Errors anchored in the world and in time (its seed is replaced by `seed`); unset: none.
  std::optional<CorrelatedErrorParams> correlated;

  // "none", "mild", "strong" (the levels of docs/RESULTS.md) or "correlated" (a model's
  // kind of errors: persistent world blobs, misread regions, no far frontiers, look-alike
  // masks); throws std::invalid_argument for another name.
  static OracleVisionParams preset(const std::string& level, uint32_t seed = 0);
};

// One camera's maps, row-major like CameraFrame.
struct VisionMapsImage {
  int width = 0;
  int height = 0;
  std::vector<float> traversability;  // T_vis in [0, 1]
  std::vector<float> frontiers;       // F_vis in [0, 1]
  std::vector<uint8_t> object_mask;   // S_vis: 255 on the target object
};

class OracleVision {
 public:
  // Throws std::invalid_argument for negative parameters or a rate outside [0, 1].
  explicit OracleVision(const OracleVisionParams& params = OracleVisionParams());

  // The maps of one rendered frame; each call draws new noise (deterministic from
  // the seed and the call count). Without the view's pose and time the correlated errors
  // cannot be placed: this overload leaves them out.
  void makeMaps(const CameraFrame& frame, VisionMapsImage& out);
  // The same with the correlated errors, for a frame seen by `camera` at world_from_optical
  // at simulated time `time` [s].
  void makeMaps(const CameraFrame& frame, const PinholeCamera& camera,
                const Eigen::Isometry3d& world_from_optical, double time, VisionMapsImage& out);

 private:
  struct View {
    const PinholeCamera& camera;
    const Eigen::Isometry3d& world_from_optical;
    double time;
  };
  void makeMaps(const CameraFrame& frame, const View* view, VisionMapsImage& out);

  OracleVisionParams params_;
  std::mt19937 rng_;
  std::optional<CorrelatedVisionErrors> correlated_;
};

}  // namespace wildos_sim
