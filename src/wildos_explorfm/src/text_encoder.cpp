#include "wildos_explorfm/text_encoder.h"

#include <cctype>
#include <fstream>

#include <nlohmann/json.hpp>

#include "wildos_explorfm/minilm_encoder.h"

namespace wildos_explorfm {

std::string normalisePhrase(const std::string& text) {
  std::string out;
  bool space = false;
  for (unsigned char c : text) {
    if (std::isspace(c)) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += static_cast<char>(std::tolower(c));
  }
  return out;
}

EmbeddingTableEncoder::EmbeddingTableEncoder(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw TextEncoderError(path + ": embedding table does not exist or cannot be read");
  nlohmann::json j;
  try {
    in >> j;
    space_ = j.at("text_space").get<std::string>();
    dim_ = j.at("D").get<int>();
    for (const auto& [phrase, vec] : j.at("phrases").items()) {
      std::vector<float> v = vec.get<std::vector<float>>();
      if (static_cast<int>(v.size()) != dim_)
        throw TextEncoderError(path + ": phrase '" + phrase + "' has " + std::to_string(v.size()) +
                               " values, the table's D is " + std::to_string(dim_));
      table_[normalisePhrase(phrase)] = std::move(v);
    }
  } catch (const nlohmann::json::exception& e) {
    throw TextEncoderError(path + ": not an embedding table {text_space, D, phrases} (" + e.what() + ")");
  }
  if (dim_ <= 0 || space_.empty()) throw TextEncoderError(path + ": the table needs D > 0 and a text_space");
}

std::vector<float> EmbeddingTableEncoder::encode(const std::string& text) const {
  const auto it = table_.find(normalisePhrase(text));
  if (it == table_.end())
    throw TextEncoderError("'" + text + "' is not in the embedding table " + path_ +
                           " (add it with scripts/write_embedding_table.py)");
  return it->second;
}

std::unique_ptr<TextEncoder> makeTextEncoder(const std::string& type, const std::string& path) {
  if (type == "table") return std::make_unique<EmbeddingTableEncoder>(path);
  if (type == "minilm") return std::make_unique<MiniLMEncoder>(path);
  throw TextEncoderError("text encoder type '" + type + "' is unknown (known: table, minilm)");
}

}  // namespace wildos_explorfm
