#include "wildos_explorfm/wordpiece_tokenizer.h"

#include <sstream>
#include <stdexcept>

namespace wildos_explorfm {
namespace {

// UTF-8 -> code points; invalid bytes become U+FFFD (which cleaning then drops).
std::vector<char32_t> decode(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (n < 0 || i + n >= s.size() + (n == 0 ? 1 : 0)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = n == 0 ? c : c & (0x3F >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      ok = ok && (cc >> 6) == 0x2;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? n + 1 : 1;
  }
  return out;
}

void append(std::string& s, char32_t cp) {
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

bool isWhitespace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0xA0 || c == 0x1680 || (c >= 0x2000 && c <= 0x200A) ||
         c == 0x2028 || c == 0x2029 || c == 0x202F || c == 0x205F || c == 0x3000;
}

bool isControl(char32_t c) {
  if (c == '\t' || c == '\n' || c == '\r') return false;
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0xAD || (c >= 0x200B && c <= 0x200F) || c == 0xFEFF;
}

bool isPunctuation(char32_t c) {
  if ((c >= 33 && c <= 47) || (c >= 58 && c <= 64) || (c >= 91 && c <= 96) || (c >= 123 && c <= 126)) return true;
  switch (c) {  // Latin-1 punctuation (Unicode category P*)
    case 0xA1: case 0xA7: case 0xAB: case 0xB6: case 0xB7: case 0xBB: case 0xBF: return true;
    default: break;
  }
  return (c >= 0x2010 && c <= 0x2027) || (c >= 0x2030 && c <= 0x205E) || (c >= 0x3001 && c <= 0x3003) ||
         (c >= 0x3008 && c <= 0x3011);
}

bool isCjk(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x20000 && c <= 0x2A6DF) ||
         (c >= 0x2A700 && c <= 0x2CEAF) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0x2F800 && c <= 0x2FA1F);
}

bool isCombiningMark(char32_t c) { return (c >= 0x300 && c <= 0x36F) || (c >= 0x1AB0 && c <= 0x1AFF); }

// Lower case, then the base letter of a Latin-1 letter with an accent (NFD without Mn).
char32_t lowerNoAccent(char32_t c) {
  if (c >= 'A' && c <= 'Z') return c + 32;
  if (c >= 0xC0 && c <= 0xDE && c != 0xD7) c += 32;
  if (c < 0xE0 || c > 0xFF) return c;
  static const char kBase[] = "aaaaaa?ceeeeiiii?nooooo??uuuuy?y";  // U+00E0..U+00FF
  const char b = kBase[c - 0xE0];
  return b == '?' ? c : static_cast<char32_t>(b);
}

}  // namespace

WordPieceTokenizer::WordPieceTokenizer(std::unordered_map<std::string, int64_t> vocab, size_t max_word_chars)
    : vocab_(std::move(vocab)), max_word_chars_(max_word_chars) {
  auto id = [&](const char* t) {
    const auto it = vocab_.find(t);
    if (it == vocab_.end()) throw std::invalid_argument(std::string("WordPiece vocabulary lacks ") + t);
    return it->second;
  };
  cls_ = id("[CLS]");
  sep_ = id("[SEP]");
  unk_ = id("[UNK]");
}

WordPieceTokenizer WordPieceTokenizer::fromVocabText(const std::string& text) {
  std::unordered_map<std::string, int64_t> vocab;
  std::istringstream in(text);
  int64_t i = 0;
  for (std::string line; std::getline(in, line); ++i) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    vocab.emplace(line, i);
  }
  return WordPieceTokenizer(std::move(vocab));
}

std::vector<std::string> WordPieceTokenizer::basicTokens(const std::string& text) const {
  std::vector<std::string> words;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) words.push_back(cur);
    cur.clear();
  };
  for (char32_t c : decode(text)) {
    if (c == 0 || c == 0xFFFD || isControl(c)) continue;
    if (isWhitespace(c)) {
      flush();
      continue;
    }
    c = lowerNoAccent(c);
    if (isCombiningMark(c)) continue;
    if (isPunctuation(c) || isCjk(c)) {
      flush();
      append(cur, c);
      flush();
      continue;
    }
    append(cur, c);
  }
  flush();
  return words;
}

void WordPieceTokenizer::wordPieces(const std::string& word, std::vector<int64_t>& out) const {
  // Offsets of code points, so pieces never split a UTF-8 sequence.
  std::vector<size_t> at;
  for (size_t i = 0; i < word.size(); ++i)
    if ((static_cast<unsigned char>(word[i]) & 0xC0) != 0x80) at.push_back(i);
  at.push_back(word.size());
  const size_t n = at.size() - 1;
  if (n > max_word_chars_) {
    out.push_back(unk_);
    return;
  }
  std::vector<int64_t> pieces;
  for (size_t start = 0; start < n;) {
    size_t end = n;
    int64_t id = -1;
    for (; end > start; --end) {
      const std::string sub = (start ? "##" : "") + word.substr(at[start], at[end] - at[start]);
      const auto it = vocab_.find(sub);
      if (it != vocab_.end()) {
        id = it->second;
        break;
      }
    }
    if (id < 0) {  // a word with an unknown part is one [UNK], as BERT does
      out.push_back(unk_);
      return;
    }
    pieces.push_back(id);
    start = end;
  }
  out.insert(out.end(), pieces.begin(), pieces.end());
}

std::vector<int64_t> WordPieceTokenizer::encode(const std::string& text, size_t max_len) const {
  std::vector<int64_t> ids{cls_};
  for (const std::string& w : basicTokens(text)) wordPieces(w, ids);
  if (max_len >= 2 && ids.size() > max_len - 1) ids.resize(max_len - 1);
  ids.push_back(sep_);
  return ids;
}

}  // namespace wildos_explorfm
