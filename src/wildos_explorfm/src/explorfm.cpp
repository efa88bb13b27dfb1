// The only translation unit that includes libtorch (each costs ~20 s to compile).
#include "wildos_explorfm/explorfm.h"

#include <fstream>

#include <ATen/Parallel.h>
#include <opencv2/imgproc.hpp>
#include <torch/script.h>

namespace wildos_explorfm {
namespace {

constexpr const char* kMetaFile = "explorfm.json";

std::string shapeOf(const at::Tensor& t) {
  std::string s = "[";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? "," : "") + std::to_string(t.size(i));
  return s + "]";
}

// Outputs as a tuple (traversability, frontiers, text_feats) or a dict with those keys.
void unpack(const c10::IValue& out, at::Tensor& t, at::Tensor& f, at::Tensor& feats) {
  if (out.isTuple()) {
    const auto& elems = out.toTupleRef().elements();
    if (elems.size() != 3 || !elems[0].isTensor() || !elems[1].isTensor() || !elems[2].isTensor())
      throw ExploRFMError("the model returns a tuple that is not (traversability, frontiers, text_feats)");
    t = elems[0].toTensor();
    f = elems[1].toTensor();
    feats = elems[2].toTensor();
    return;
  }
  if (out.isGenericDict()) {
    const auto dict = out.toGenericDict();
    auto get = [&](const char* key) {
      if (!dict.contains(key)) throw ExploRFMError(std::string("the model's output has no '") + key + "'");
      const c10::IValue& v = dict.at(key);
      if (!v.isTensor())
        throw ExploRFMError(std::string("the model's output '") + key + "' is a " + v.tagKind() + ", not a tensor");
      return v.toTensor();
    };
    t = get("traversability");
    f = get("frontiers");
    feats = get("text_feats");
    return;
  }
  throw ExploRFMError("the model returns neither a tuple nor a dict of tensors");
}

void checkMap(const at::Tensor& m, const char* name, int64_t b, int64_t h, int64_t w, bool ranges) {
  if (m.dim() != 4 || m.size(0) != b || m.size(1) != 1 || m.size(2) != h || m.size(3) != w)
    throw ExploRFMError(std::string(name) + " has shape " + shapeOf(m) + ", the contract wants [" +
                        std::to_string(b) + ",1," + std::to_string(h) + "," + std::to_string(w) + "]");
  if (!ranges) return;
  const auto mn = m.min().item<float>(), mx = m.max().item<float>();
  if (!(mn >= 0.f && mx <= 1.f))  // also catches NaN
    throw ExploRFMError(std::string(name) + " has values in [" + std::to_string(mn) + ", " +
                        std::to_string(mx) + "], the contract wants [0, 1]");
}

// Runs f, turning whatever libtorch throws (c10::Error, a TorchScript `raise`, which is
// a std::runtime_error) into an ExploRFMError: callers catch one type.
template <class F>
void libtorch(const std::string& doing, F&& f) {
  try {
    f();
  } catch (const ExploRFMError&) {
    throw;
  } catch (const c10::Error& e) {
    throw ExploRFMError(doing + ": " + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw ExploRFMError(doing + ": " + e.what());
  }
}

}  // namespace

struct ExploRFM::Impl {
  torch::jit::Module module;
  c10::Device device{c10::kCPU};
  bool half = false;

  // Runs [B,3,H,W] float RGB in [0,1]; returns float32 CPU tensors, checked against the contract.
  void run(const at::Tensor& input, const ModelInfo& info, bool ranges, at::Tensor& t, at::Tensor& f,
           at::Tensor& feats) {
    c10::InferenceMode guard;
    c10::IValue out;
    libtorch("the model failed on input " + shapeOf(input), [&] {
      at::Tensor x = input.to(device);
      if (half) x = x.to(at::kHalf);
      out = module.forward({x});
    });
    libtorch("the model's output", [&] { check(out, input, info, ranges, t, f, feats); });
  }

  // The model's output against the contract.
  void check(const c10::IValue& out, const at::Tensor& input, const ModelInfo& info, bool ranges, at::Tensor& t,
             at::Tensor& f, at::Tensor& feats) {
    unpack(out, t, f, feats);
    t = t.to(c10::kCPU, at::kFloat).contiguous();
    f = f.to(c10::kCPU, at::kFloat).contiguous();
    feats = feats.to(c10::kCPU, at::kFloat);
    const int64_t b = input.size(0), h = input.size(2), w = input.size(3);
    checkMap(t, "traversability", b, h, w, ranges);
    checkMap(f, "frontiers", b, h, w, ranges);
    if (feats.dim() != 4 || feats.size(0) != b || feats.size(1) != info.text_dim || feats.size(2) < 1 ||
        feats.size(3) < 1)
      throw ExploRFMError("text_feats has shape " + shapeOf(feats) + ", the contract wants [" + std::to_string(b) +
                          "," + std::to_string(info.text_dim) + ",h,w] (D from the metadata)");
    // Normalised once here so that S_vis is a plain dot product per patch. A NaN or inf in a
    // patch makes its norm so: checking the norms costs nothing, feats.isfinite() 33 ms a batch.
    const at::Tensor norm = feats.norm(2, {1}, true);
    if (ranges && !norm.isfinite().all().item<bool>()) throw ExploRFMError("text_feats is not finite");
    feats = feats / norm.clamp_min(1e-12);
    feats = feats.permute({0, 2, 3, 1}).contiguous();
  }
};

ExploRFM::ExploRFM(const ExploRFMParams& params) : impl_(std::make_unique<Impl>()), params_(params) {
  const std::string& path = params.model_path;
  if (path.empty()) throw ExploRFMError("no ExploRFM model file given (parameter model_path)");
  if (!std::ifstream(path).good()) throw ExploRFMError(path + ": the ExploRFM model file does not exist or cannot be read");
  if (params.num_threads > 0) at::set_num_threads(params.num_threads);
  const bool cuda = params.device == "cuda" || (params.device == "auto" && at::hasCUDA());
  if (params.device == "cuda" && !at::hasCUDA())
    throw ExploRFMError("device cuda asked for, but this libtorch has no CUDA device");
  if (params.device != "auto" && params.device != "cpu" && params.device != "cuda")
    throw ExploRFMError("device '" + params.device + "' is not one of auto, cpu, cuda");
  torch::jit::ExtraFilesMap extra{{kMetaFile, ""}};
  try {
    impl_->module = torch::jit::load(path, c10::Device(c10::kCPU), extra);
  } catch (const c10::Error& e) {
    throw ExploRFMError(path + ": not a TorchScript model file (" + e.what_without_backtrace() + ")");
  } catch (const std::exception& e) {
    throw ExploRFMError(path + ": not a TorchScript model file (" + e.what() + ")");
  }
  if (extra[kMetaFile].empty())
    throw ExploRFMError(path + ": the model file carries no explorfm.json metadata (_extra_files)");
  info_ = parseModelInfo(extra[kMetaFile], path);
  impl_->module.eval();
  if (cuda) {
    impl_->device = c10::Device(c10::kCUDA);
    impl_->half = true;
    libtorch(path + ": moving the model to cuda", [&] { impl_->module.to(impl_->device, at::kHalf); });
  }
  // A dry run on a small input of many colours so a wrong-shaped model fails here, once,
  // not on every frame.
  const int64_t side = 4 * info_.stride;
  const at::Tensor channel_offset = at::arange(3, at::kFloat).mul_(101.f).reshape({1, 3, 1, 1});
  const at::Tensor probe =
      (at::arange(3 * side * side, at::kFloat).mul_(37.f).reshape({1, 3, side, side}) + channel_offset)
          .remainder_(256.f)
          .div_(255.f);
  at::Tensor t, f, feats;
  try {
    impl_->run(probe, info_, params_.check_ranges, t, f, feats);
  } catch (const ExploRFMError& e) {
    throw ExploRFMError(path + ": " + e.what());
  }
}

ExploRFM::~ExploRFM() = default;

std::string ExploRFM::deviceName() const {
  return impl_->device.is_cuda() ? "cuda (fp16)" : "cpu (fp32, " + std::to_string(at::get_num_threads()) + " threads)";
}

void ExploRFM::setNumThreads(int threads) {
  if (threads > 0) at::set_num_threads(threads);
}

void ExploRFM::checkTextSpace(const std::string& space, int dim) const {
  if (space != info_.text_space || dim != info_.text_dim)
    throw ExploRFMError("text encoder space '" + space + "' (D = " + std::to_string(dim) + ") differs from the model's '" +
                        info_.text_space + "' (D = " + std::to_string(info_.text_dim) + ")");
}

std::vector<CameraOutput> ExploRFM::infer(const std::vector<cv::Mat>& rgb) {
  std::vector<CameraOutput> outs;
  libtorch("inference", [&] { outs = inferBatch(rgb); });
  return outs;
}

std::vector<CameraOutput> ExploRFM::inferBatch(const std::vector<cv::Mat>& rgb) {
  if (rgb.empty()) return {};
  const cv::Size in = params_.input_size.area() > 0 ? params_.input_size : rgb.front().size();
  const int64_t b = static_cast<int64_t>(rgb.size());
  at::Tensor batch = at::empty({b, in.height, in.width, 3}, at::kByte);
  for (int64_t i = 0; i < b; ++i) {
    const cv::Mat& img = rgb[i];
    if (img.type() != CV_8UC3 || img.empty())
      throw ExploRFMError("camera " + std::to_string(i) + ": ExploRFM takes 8-bit RGB images (CV_8UC3)");
    cv::Mat dst(in, CV_8UC3, batch[i].data_ptr<uint8_t>());
    if (img.size() == in) img.copyTo(dst);
    else cv::resize(img, dst, in, 0, 0, cv::INTER_AREA);
  }
  // NCHW in shape, channels-last in memory (the HWC images as they are): libtorch's CPU
  // convolutions run the frozen model 1.4-1.9 x faster on it than on contiguous NCHW.
  const at::Tensor input =
      batch.permute({0, 3, 1, 2}).to(at::kFloat).div_(255.f).contiguous(at::MemoryFormat::ChannelsLast);
  at::Tensor t, f, feats;
  impl_->run(input, info_, params_.check_ranges, t, f, feats);
  std::vector<CameraOutput> outs(rgb.size());
  for (int64_t i = 0; i < b; ++i) {
    CameraOutput& o = outs[i];
    const cv::Mat ti(in, CV_32FC1, t[i].data_ptr<float>()), fi(in, CV_32FC1, f[i].data_ptr<float>());
    if (rgb[i].size() == in) {
      o.traversability = ti.clone();
      o.frontiers = fi.clone();
    } else {
      cv::resize(ti, o.traversability, rgb[i].size(), 0, 0, cv::INTER_LINEAR);
      cv::resize(fi, o.frontiers, rgb[i].size(), 0, 0, cv::INTER_LINEAR);
    }
    FeatureMap& fm = o.text_feats;
    fm.height = static_cast<int>(feats.size(1));
    fm.width = static_cast<int>(feats.size(2));
    fm.dim = static_cast<int>(feats.size(3));
    const float* p = feats[i].data_ptr<float>();
    fm.data.assign(p, p + static_cast<size_t>(fm.height) * fm.width * fm.dim);
  }
  return outs;
}

}  // namespace wildos_explorfm
