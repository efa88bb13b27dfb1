#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "wildos_explorfm/wordpiece_tokenizer.h"

using wildos_explorfm::WordPieceTokenizer;

namespace {
// Reference ids from Hugging Face `tokenizers` on all-MiniLM-L6-v2's tokenizer.json, and
// the part of its vocabulary these phrases reach (scripts/make_wordpiece_reference.py).
nlohmann::json reference() {
  std::ifstream in(std::string(TEST_DATA) + "/wordpiece_reference.json");
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(WordPieceTokenizer, GivesTheReferenceTokenIdsOnTheTestPhrases) {
  const auto ref = reference();
  const WordPieceTokenizer tok(ref.at("vocab").get<std::unordered_map<std::string, int64_t>>());
  ASSERT_GE(ref.at("cases").size(), 20u);
  for (const auto& c : ref.at("cases")) {
    const std::string text = c.at("text");
    EXPECT_EQ(tok.encode(text), c.at("ids").get<std::vector<int64_t>>()) << "phrase '" << text << "'";
  }
}

TEST(WordPieceTokenizer, LowersStripsAccentsAndSplitsPunctuation) {
  const WordPieceTokenizer tok({{"[CLS]", 1}, {"[SEP]", 2}, {"[UNK]", 3}});
  EXPECT_EQ(tok.basicTokens("  Café,RÉSUMÉ!\tx "), (std::vector<std::string>{"cafe", ",", "resume", "!", "x"}));
  EXPECT_EQ(tok.basicTokens("e\xCC\x81t\xC3\xB8"), (std::vector<std::string>{"et\xC3\xB8"}));  // é as e + U+0301; ø stays
}

TEST(WordPieceTokenizer, MatchesTheLongestPieceAndMarksUnknownWords) {
  const WordPieceTokenizer tok({{"[CLS]", 1}, {"[SEP]", 2}, {"[UNK]", 3}, {"water", 10}, {"wat", 11}, {"##er", 12},
                                {"##s", 13}, {"tank", 14}});
  EXPECT_EQ(tok.encode("waters tank"), (std::vector<int64_t>{1, 10, 13, 14, 2}));
  EXPECT_EQ(tok.encode("watqq"), (std::vector<int64_t>{1, 3, 2}));
  EXPECT_EQ(tok.encode("tank tank tank", 3), (std::vector<int64_t>{1, 14, 2}));  // cut, [SEP] kept
}

TEST(WordPieceTokenizer, ReadsVocabTextAndRefusesOneWithoutSpecialTokens) {
  const auto tok = WordPieceTokenizer::fromVocabText("[PAD]\n[UNK]\n[CLS]\n[SEP]\nflag\n");
  EXPECT_EQ(tok.encode("Flag"), (std::vector<int64_t>{2, 4, 3}));
  EXPECT_THROW(WordPieceTokenizer::fromVocabText("a\nb\n"), std::invalid_argument);
}
