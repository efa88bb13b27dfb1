// Text encoders psi_text (paper Sec. IV-C): a query phrase -> q_goal in the model's text
// space. The embedding table serves spaces whose text model cannot run here (SigLIP-2);
// a MiniLM TorchScript encoder implements the same interface.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace wildos_explorfm {

class TextEncoderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TextEncoder {
 public:
  virtual ~TextEncoder() = default;
  virtual std::string space() const = 0;  // compared with the model's text_space
  virtual int dim() const = 0;
  // q_goal for a phrase; throws TextEncoderError if it cannot be embedded.
  virtual std::vector<float> encode(const std::string& text) const = 0;
};

// Phrases -> vectors from a JSON file {"text_space": s, "D": n, "phrases": {"p": [..]}},
// written by scripts/write_embedding_table.py. Lookup ignores case and extra spaces.
class EmbeddingTableEncoder : public TextEncoder {
 public:
  explicit EmbeddingTableEncoder(const std::string& path);
  std::string space() const override { return space_; }
  int dim() const override { return dim_; }
  std::vector<float> encode(const std::string& text) const override;
  size_t size() const { return table_.size(); }

 private:
  std::string path_, space_;
  int dim_ = 0;
  std::map<std::string, std::vector<float>> table_;
};

// Lower case, single spaces, no leading or trailing blanks: the table's key form.
std::string normalisePhrase(const std::string& text);

// type "table" (path: the JSON table) or "minilm" (path: scripts/export_minilm.py output).
std::unique_ptr<TextEncoder> makeTextEncoder(const std::string& type, const std::string& path);

}  // namespace wildos_explorfm
