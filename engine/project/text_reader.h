// A small tokenizer for the line-oriented text formats (FSP, FDP, FAP, VRML):
// tracks line numbers so every error names file and line.
#pragma once

#include <cstddef>

#include <string>
#include <string_view>
#include <vector>

namespace facestyler {

struct Token {
  enum Kind { Word, Number, String, Symbol, End } kind = End;
  std::string text;
  double number = 0.0;
  int line = 0;
};

class TextReader {
public:
  // Memory follows meaning, not bytes: 64 MiB of braces would otherwise be
  // 64 million tokens (~3.5 GB). The formats read this way are far smaller.
  static constexpr size_t kMaxTokens = 1'000'000;

  // `commentChar` starts a comment running to the end of the line.
  // `maxTokens`: more is an Error(Format) at the line where it is passed.
  TextReader(std::string_view source, std::string fileName, char commentChar = '#',
             std::string_view symbols = "{}[]=,", size_t maxTokens = kMaxTokens);

  const Token& peek() const { return tokens_[pos_]; }
  Token next();
  bool atEnd() const { return peek().kind == Token::End; }

  // Consume-and-check helpers; each throws Error(Format) "file:line: ...".
  void expectSymbol(char c);
  bool acceptSymbol(char c);
  std::string expectWord();
  void expectWord(std::string_view word);
  double expectNumber();
  std::string expectString();

  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void failAt(int line, const std::string& what) const;
  const std::string& fileName() const { return file_; }

private:
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::string file_;
};

// Reads a whole file (refusing more than `maxBytes`). Throws Error(Io/Limit).
std::string readTextFile(const std::string& path, size_t maxBytes = 64u << 20);

}  // namespace facestyler
