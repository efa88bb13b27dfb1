#include "wildos_explorfm/trained_vocabulary.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wildos_explorfm {

namespace {

std::vector<float> unit(std::vector<float> v) {
  const double n = std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("an embedding of zero or non-finite length");
  for (float& x : v) x = static_cast<float>(x / n);
  return v;
}

float dot(const std::vector<float>& a, const std::vector<float>& b) {
  return static_cast<float>(std::inner_product(a.begin(), a.end(), b.begin(), 0.0));
}

}  // namespace

TrainedVocabulary::TrainedVocabulary(std::vector<std::string> names, std::vector<std::vector<float>> embeddings,
                                     float read_ratio)
    : names_(std::move(names)), read_ratio_(read_ratio) {
  if (!(read_ratio_ > 0.0f && read_ratio_ <= 1.0f))
    throw std::invalid_argument("trained vocabulary: read_ratio must lie in (0, 1]");
  if (names_.size() != embeddings.size())
    throw std::invalid_argument("trained vocabulary: " + std::to_string(names_.size()) + " names but " +
                                std::to_string(embeddings.size()) + " embeddings");
  for (auto& e : embeddings) {
    if (!unit_.empty() && e.size() != unit_.front().size())
      throw std::invalid_argument("trained vocabulary: embeddings of different dimensions");
    unit_.push_back(unit(std::move(e)));
  }
  // With one name there is nothing to tell apart: a neighbourhood of cosine 1 reads nothing.
  neighbourhood_.assign(unit_.size(), unit_.size() < 2 ? 1.0f : -1.0f);
  for (size_t i = 0; i < unit_.size(); ++i)
    for (size_t j = i + 1; j < unit_.size(); ++j) {
      const float c = dot(unit_[i], unit_[j]);
      neighbourhood_[i] = std::max(neighbourhood_[i], c);
      neighbourhood_[j] = std::max(neighbourhood_[j], c);
    }
}

TrainedVocabulary::Reading TrainedVocabulary::read(const std::vector<float>& query) const {
  Reading r;
  r.embedding = unit(query);
  if (unit_.empty()) return r;
  if (query.size() != unit_.front().size())
    throw std::invalid_argument("trained vocabulary: a query of D = " + std::to_string(query.size()) +
                                ", the names have D = " + std::to_string(unit_.front().size()));
  size_t best = 0;
  r.cosine = r.second_cosine = -1.0f;
  for (size_t i = 0; i < unit_.size(); ++i) {
    const float c = dot(r.embedding, unit_[i]);
    if (c > r.cosine) {
      r.second_cosine = r.cosine;
      r.cosine = c;
      best = i;
    } else {
      r.second_cosine = std::max(r.second_cosine, c);
    }
  }
  const bool in_neighbourhood = r.cosine > neighbourhood_[best];
  const bool unambiguous = 1.0f - r.cosine < read_ratio_ * (1.0f - r.second_cosine);
  if (in_neighbourhood && unambiguous) {
    r.embedding = unit_[best];
    r.name = names_[best];
  }
  return r;
}

}  // namespace wildos_explorfm
