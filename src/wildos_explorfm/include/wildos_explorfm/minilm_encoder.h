// The MiniLM sentence encoder (all-MiniLM-L6-v2, 384-d, mean pooling + L2 norm) as a
// TextEncoder: a TorchScript file from scripts/export_minilm.py that carries its
// vocabulary, tokenised here by WordPieceTokenizer. libtorch stays in minilm_encoder.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wildos_explorfm/text_encoder.h"

namespace wildos_explorfm {

class MiniLMEncoder : public TextEncoder {
 public:
  explicit MiniLMEncoder(const std::string& path);  // throws TextEncoderError
  ~MiniLMEncoder() override;
  std::string space() const override { return space_; }
  int dim() const override { return dim_; }
  std::vector<float> encode(const std::string& text) const override;
  std::vector<int64_t> tokenIds(const std::string& text) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string space_;
  int dim_ = 0;
  size_t max_len_ = 128;
};

}  // namespace wildos_explorfm
