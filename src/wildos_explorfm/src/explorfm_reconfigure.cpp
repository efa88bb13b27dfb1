#include "wildos_explorfm/explorfm_reconfigure.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wildos_explorfm {

void validate(const ExploRFMTuning& t, int stride) {
  if (!std::isfinite(t.rate)) throw std::invalid_argument("rate must be finite (<= 0: every camera set)");
  if (!std::isfinite(t.tau_sim) || !(t.tau_sim < 1.0))
    throw std::invalid_argument("tau_sim must be below 1 (a cosine above it masks nothing; < 0: the model's)");
  if (t.input_width == 0 && t.input_height == 0) return;
  const auto side = [stride](int v) { return v >= stride && v <= 4096; };
  if (!side(t.input_width) || !side(t.input_height))
    throw std::invalid_argument("input_width x input_height must be 0 x 0 (the camera's) or each from the "
                                "model's stride " + std::to_string(stride) + " px (one patch) to 4096, not " +
                                std::to_string(t.input_width) + " x " + std::to_string(t.input_height));
}

cv::Size inputSize(const ExploRFMTuning& t) { return {t.input_width, t.input_height}; }

float effectiveTauSim(const ExploRFMTuning& t, float model_tau_sim) {
  return t.tau_sim >= 0.0 ? static_cast<float>(t.tau_sim) : model_tau_sim;
}

wildos::ReconfigureChanges changes(const ExploRFMTuning& a, const ExploRFMTuning& b) {
  wildos::ReconfigureChanges c;
  c.add("rate", a.rate, b.rate);
  c.add("input_width", a.input_width, b.input_width);
  c.add("input_height", a.input_height, b.input_height);
  c.add("tau_sim", a.tau_sim, b.tau_sim);
  return c;
}

}  // namespace wildos_explorfm
