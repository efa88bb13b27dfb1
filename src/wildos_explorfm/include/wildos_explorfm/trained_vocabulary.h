// The names a closed-vocabulary language head was trained on (ExploRFM-Lite: the simulator's
// class and object names), for reading a free-text query as one of them.
//
// Such a head puts an object's patches on its trained name's embedding, so a query that the
// text encoder places near that name ("trash bin" beside "garbage container") still scores
// below tau_sim on them. A query is read as its nearest trained name n when both hold:
// - it lies in n's own neighbourhood: nearer to n than any other trained name is;
// - it is unambiguous (Lowe's ratio test): its cosine distance to n is below read_ratio
//   times its distance to the second-nearest name.
// The thresholds are the names' own (and the ratio test's customary 0.8), not tuned on
// queries. The real ExploRFM's head is open-vocabulary and carries no list: nothing is read.
#pragma once

#include <string>
#include <vector>

namespace wildos_explorfm {

class TrainedVocabulary {
 public:
  struct Reading {
    std::vector<float> embedding;  // unit length; the query's own or its trained name's
    std::string name;              // the trained name read, "" when the query stands as given
    float cosine = 0.0f;           // of the query with its nearest trained name
    float second_cosine = 0.0f;    // with the second-nearest (-1 with fewer than two names)
  };

  TrainedVocabulary() = default;
  static constexpr float kReadRatio = 0.8f;

  // names[i] embeds as embeddings[i] (any length, same D); throws std::invalid_argument
  // otherwise, or unless 0 < read_ratio <= 1.
  TrainedVocabulary(std::vector<std::string> names, std::vector<std::vector<float>> embeddings,
                    float read_ratio = kReadRatio);

  bool empty() const { return names_.empty(); }
  size_t size() const { return names_.size(); }
  // The largest cosine between names[i] and another trained name: a query read as names[i]
  // must lie nearer to it than this.
  float neighbourhoodCosine(size_t i) const { return neighbourhood_.at(i); }
  Reading read(const std::vector<float>& query) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<float>> unit_;  // unit-length embeddings
  std::vector<float> neighbourhood_;      // per name; 1 (never read) with fewer than two names
  float read_ratio_ = kReadRatio;
};

}  // namespace wildos_explorfm
