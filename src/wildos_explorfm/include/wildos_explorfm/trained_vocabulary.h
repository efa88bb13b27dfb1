// The names a closed-vocabulary language head was trained on (ExploRFM-Lite: the simulator's
// class and object names), for reading a free-text query as one of them.
//
// Such a head puts an object's patches on its trained name's embedding, so a query that the
// text encoder places near that name ("trash bin" beside "garbage container") still scores
// below tau_sim on them. A query is read as its nearest trained name when it lies nearer to it
// than any two trained names lie to each other: the snap cannot confuse two trained things.
// The real ExploRFM's head is open-vocabulary and carries no list: nothing is snapped.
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
  };

  TrainedVocabulary() = default;
  // names[i] embeds as embeddings[i] (any length, same D); throws std::invalid_argument otherwise.
  TrainedVocabulary(std::vector<std::string> names, std::vector<std::vector<float>> embeddings);

  bool empty() const { return names_.empty(); }
  size_t size() const { return names_.size(); }
  // The largest cosine between two distinct trained names: a query must lie nearer than this.
  float snapCosine() const { return snap_cosine_; }
  Reading read(const std::vector<float>& query) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<float>> unit_;  // unit-length embeddings
  float snap_cosine_ = 1.0f;
};

}  // namespace wildos_explorfm
