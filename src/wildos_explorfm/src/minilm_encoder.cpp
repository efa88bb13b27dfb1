// The second (and last) translation unit that includes libtorch.
#include "wildos_explorfm/minilm_encoder.h"

#include <fstream>

#include <nlohmann/json.hpp>
#include <torch/script.h>

#include "wildos_explorfm/wordpiece_tokenizer.h"

namespace wildos_explorfm {

struct MiniLMEncoder::Impl {
  torch::jit::Module module;
  std::unique_ptr<WordPieceTokenizer> tokenizer;
};

MiniLMEncoder::MiniLMEncoder(const std::string& path) : impl_(std::make_unique<Impl>()) {
  if (!std::ifstream(path).good()) throw TextEncoderError(path + ": the MiniLM encoder file does not exist");
  torch::jit::ExtraFilesMap extra{{"text_encoder.json", ""}, {"vocab.txt", ""}};
  try {
    impl_->module = torch::jit::load(path, c10::Device(c10::kCPU), extra);
  } catch (const std::exception& e) {
    throw TextEncoderError(path + ": not a TorchScript text encoder (" + e.what() + ")");
  }
  if (extra["text_encoder.json"].empty() || extra["vocab.txt"].empty())
    throw TextEncoderError(path + ": the file carries no text_encoder.json and vocab.txt (scripts/export_minilm.py)");
  try {
    const auto j = nlohmann::json::parse(extra["text_encoder.json"]);
    space_ = j.at("text_space").get<std::string>();
    dim_ = j.at("D").get<int>();
    max_len_ = j.value("max_len", 128);
    impl_->tokenizer = std::make_unique<WordPieceTokenizer>(WordPieceTokenizer::fromVocabText(extra["vocab.txt"]));
  } catch (const std::exception& e) {
    throw TextEncoderError(path + ": bad text_encoder.json or vocab.txt (" + e.what() + ")");
  }
  impl_->module.eval();
  const auto probe = encode("probe");
  if (static_cast<int>(probe.size()) != dim_)
    throw TextEncoderError(path + ": the encoder gives " + std::to_string(probe.size()) + " values, its metadata says D = " +
                           std::to_string(dim_));
}

MiniLMEncoder::~MiniLMEncoder() = default;

std::vector<int64_t> MiniLMEncoder::tokenIds(const std::string& text) const {
  return impl_->tokenizer->encode(text, max_len_);
}

std::vector<float> MiniLMEncoder::encode(const std::string& text) const {
  const std::vector<int64_t> ids = tokenIds(text);
  c10::InferenceMode guard;
  const at::Tensor t = at::tensor(ids, at::kLong).unsqueeze(0);
  const at::Tensor mask = at::ones({1, static_cast<int64_t>(ids.size())}, at::kFloat);
  at::Tensor out;
  try {
    out = impl_->module.forward({t, mask}).toTensor().to(at::kFloat).contiguous().view({-1});
  } catch (const c10::Error& e) {
    throw TextEncoderError("the MiniLM encoder failed on '" + text + "': " + e.what_without_backtrace());
  }
  return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
}

}  // namespace wildos_explorfm
