// BERT's uncased WordPiece tokenizer (the one of all-MiniLM-L6-v2) in C++, so that the
// MiniLM text encoder runs without Python: clean the text, lower-case, strip accents,
// split on whitespace and punctuation, then greedy longest-match WordPiece with "##".
// Unicode coverage: ASCII and Latin-1 fully, combining marks, general and CJK
// punctuation, CJK ideographs; other scripts pass through unchanged.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace wildos_explorfm {

class WordPieceTokenizer {
 public:
  // token -> id; must hold [CLS], [SEP] and [UNK]. Throws std::invalid_argument otherwise.
  explicit WordPieceTokenizer(std::unordered_map<std::string, int64_t> vocab, size_t max_word_chars = 100);
  // One token per line, the line number is the id (BERT's vocab.txt).
  static WordPieceTokenizer fromVocabText(const std::string& text);

  // The words after cleaning, lower-casing, accent stripping and punctuation splitting.
  std::vector<std::string> basicTokens(const std::string& text) const;
  // [CLS] pieces... [SEP], at most max_len ids (pieces are cut, [SEP] is kept).
  std::vector<int64_t> encode(const std::string& text, size_t max_len = 128) const;

 private:
  void wordPieces(const std::string& word, std::vector<int64_t>& out) const;
  std::unordered_map<std::string, int64_t> vocab_;
  size_t max_word_chars_;
  int64_t cls_, sep_, unk_;
};

}  // namespace wildos_explorfm
