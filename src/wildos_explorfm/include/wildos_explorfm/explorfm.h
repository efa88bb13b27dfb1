// ExploRFM (paper Sec. IV-C): runs a TorchScript model of the ExploRFM contract on a batch
// of camera images and gives T_vis, F_vis (per pixel) and the language-aligned patch
// features F_lang. libtorch stays inside explorfm.cpp; this header is plain C++ + OpenCV.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wildos_explorfm {

// Any model or input the contract refuses; the message says what and where.
class ExploRFMError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Metadata that travels inside the model file (_extra_files "explorfm.json").
struct ModelInfo {
  std::string contract;    // "explorfm-v1"
  std::string backbone;    // e.g. "efficientnet-lite0", "c-radio-v3-b"
  int stride = 16;         // p: patch size of text_feats [px]
  int text_dim = 0;        // D_l: dimension of the text space
  std::string text_space;  // name of the text encoder's space, e.g. "all-minilm-l6-v2"
  float tau_sim = 0.09f;   // tau_sim the model was calibrated for
  std::vector<std::string> trained_names;  // a closed-vocabulary head's names (optional; trained_vocabulary.h)
};

struct ExploRFMParams {
  std::string model_path;
  int num_threads = 2;      // intra-op threads (at::set_num_threads); <= 0 keeps libtorch's
  std::string device = "auto";  // auto | cpu | cuda (cuda runs fp16, as the paper)
  cv::Size input_size{0, 0};    // model input W x H; 0 x 0 = the first image's size
  bool check_ranges = true;     // refuse outputs outside [0, 1] or not finite
};

// Patch features of one image, channel-last [h][w][D], each L2-normalised.
struct FeatureMap {
  int height = 0, width = 0, dim = 0;
  std::vector<float> data;
  const float* at(int y, int x) const { return data.data() + (static_cast<size_t>(y) * width + x) * dim; }
};

// One camera's outputs at the size of its input image.
struct CameraOutput {
  cv::Mat traversability;  // T_vis, CV_32FC1 in [0, 1]
  cv::Mat frontiers;       // F_vis, CV_32FC1 in [0, 1]
  FeatureMap text_feats;   // F_lang at patch resolution
};

class ExploRFM {
 public:
  // Loads and validates the model (metadata, a dry run on a small input); throws ExploRFMError.
  explicit ExploRFM(const ExploRFMParams& params);
  ~ExploRFM();
  ExploRFM(const ExploRFM&) = delete;
  ExploRFM& operator=(const ExploRFM&) = delete;

  const ModelInfo& info() const { return info_; }
  // The model input W x H from the next infer() (0 x 0: each image's own); a live
  // reconfiguration (explorfm_reconfigure.h validates it).
  void setInputSize(const cv::Size& size) { params_.input_size = size; }
  cv::Size inputSize() const { return params_.input_size; }
  std::string deviceName() const;

  // Throws unless a text encoder of this space and dimension can be used with the model.
  void checkTextSpace(const std::string& space, int dim) const;

  // libtorch's intra-op threads (process-wide, like at::set_num_threads).
  static void setNumThreads(int threads);

  // One batch: CV_8UC3 RGB images (any sizes; resized to the input size and back).
  // Throws ExploRFMError only, whatever failed (the input, libtorch, the model's output).
  std::vector<CameraOutput> infer(const std::vector<cv::Mat>& rgb);

 private:
  std::vector<CameraOutput> inferBatch(const std::vector<cv::Mat>& rgb);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  ModelInfo info_;
  ExploRFMParams params_;
};

// Parses and checks the metadata JSON; throws ExploRFMError.
ModelInfo parseModelInfo(const std::string& json, const std::string& source);

}  // namespace wildos_explorfm
