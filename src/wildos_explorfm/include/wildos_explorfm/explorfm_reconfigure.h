// What a user tunes on ExploRFM while it runs (dynamic_reconfigure's Explorfm.cfg): the
// inference rate, the model's input size and tau_sim. ROS-free: validate() refuses a bad
// value with the reason (std::invalid_argument), and the nodelet keeps the old values.
#pragma once

#include <opencv2/core.hpp>

#include "wildos_core/util/reconfigure_changes.h"

namespace wildos_explorfm {

struct ExploRFMTuning {
  double rate = 1.4;      // [Hz] inference rate; <= 0: every synchronised camera set
  int input_width = 0;    // [px] model input; 0 x 0: the camera's
  int input_height = 0;
  double tau_sim = -1.0;  // S_vis = cos(F_lang, q_goal) > tau_sim; < 0: the model's calibration
};

// Throws std::invalid_argument unless the rate and tau_sim are finite, tau_sim < 1 (a
// cosine above 1 masks nothing), and the input size is 0 x 0 or both sides in
// [stride, 4096] (at least one patch of the model).
void validate(const ExploRFMTuning& tuning, int stride);

cv::Size inputSize(const ExploRFMTuning& tuning);
// The threshold S_vis uses: tau_sim, or the model's calibration for tau_sim < 0.
float effectiveTauSim(const ExploRFMTuning& tuning, float model_tau_sim);

wildos::ReconfigureChanges changes(const ExploRFMTuning& before, const ExploRFMTuning& after);

}  // namespace wildos_explorfm
