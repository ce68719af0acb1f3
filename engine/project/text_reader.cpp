#include "project/text_reader.h"

#include "core/error.h"
#include "core/quote.h"
#include "core/input_file.h"

#include <cctype>
#include <cmath>
#include <charconv>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace facestyler {

TextReader::TextReader(std::string_view src, std::string fileName, char commentChar, std::string_view symbols,
                       size_t maxTokens)
    : file_(std::move(fileName)) {
  int line = 1;
  size_t i = 0;
  while (i < src.size()) {
    if (tokens_.size() == maxTokens)
      failAt(line, "more than " + std::to_string(maxTokens) +
                       (maxTokens == kMaxTokens ? " tokens (a project or hair file has a few thousand)"
                                                : " fields on one line"));
    const char c = src[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == commentChar) {
      while (i < src.size() && src[i] != '\n') ++i;
    } else if (c == '"') {
      const int startLine = line;
      std::string text;
      ++i;
      while (i < src.size() && src[i] != '"') {
        if (src[i] == '\n') failAt(startLine, "unterminated string");
        text += src[i++];
      }
      if (i >= src.size()) failAt(startLine, "unterminated string");
      ++i;
      tokens_.push_back({Token::String, text, 0.0, startLine});
    } else if (symbols.find(c) != std::string_view::npos) {
      tokens_.push_back({Token::Symbol, std::string(1, c), 0.0, line});
      ++i;
    } else {
      size_t j = i;
      while (j < src.size() && !std::isspace(static_cast<unsigned char>(src[j])) && src[j] != commentChar &&
             src[j] != '"' && symbols.find(src[j]) == std::string_view::npos)
        ++j;
      std::string text(src.substr(i, j - i));
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      const bool isNumber = ec == std::errc() && ptr == text.data() + text.size();
      // Every number these formats hold is a float: one beyond its range would
      // not convert (undefined behaviour), so it is refused here, once.
      if (isNumber && !(std::abs(value) <= double(std::numeric_limits<float>::max())))
        failAt(line, "number out of range: " + text + " (beyond a float's range)");
      tokens_.push_back({isNumber ? Token::Number : Token::Word, text, value, line});
      i = j;
    }
  }
  tokens_.push_back({Token::End, "", 0.0, line});
}

Token TextReader::next() {
  Token t = tokens_[pos_];
  if (pos_ + 1 < tokens_.size()) ++pos_;
  return t;
}

void TextReader::failAt(int line, const std::string& what) const {
  throw Error(ErrorKind::Format, file_ + ":" + std::to_string(line) + ": " + what);
}

void TextReader::fail(const std::string& what) const { failAt(peek().line, what); }

namespace {
std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::End: return "end of file";
    case Token::String: return quoteInput(t.text, '"');
    default: return quoteInput(t.text);
  }
}
}  // namespace

void TextReader::expectSymbol(char c) {
  if (!acceptSymbol(c)) fail(std::string("expected '") + c + "', found " + describe(peek()));
}

bool TextReader::acceptSymbol(char c) {
  if (peek().kind == Token::Symbol && peek().text[0] == c) {
    next();
    return true;
  }
  return false;
}

std::string TextReader::expectWord() {
  if (peek().kind != Token::Word) fail("expected a keyword, found " + describe(peek()));
  return next().text;
}

void TextReader::expectWord(std::string_view word) {
  if (peek().kind != Token::Word || peek().text != word)
    fail("expected '" + std::string(word) + "', found " + describe(peek()));
  next();
}

double TextReader::expectNumber() {
  if (peek().kind != Token::Number) fail("expected a number, found " + describe(peek()));
  return next().number;
}

std::string TextReader::expectString() {
  if (peek().kind != Token::String) fail("expected a quoted string, found " + describe(peek()));
  return next().text;
}

std::string readTextFile(const std::string& path, size_t maxBytes) {
  std::error_code ec;
  checkInputFile(path);
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throwFileError(ErrorKind::Io, path, "cannot read: " + ec.message());
  if (size > maxBytes)
    throwFileError(ErrorKind::Limit, path, "file is larger than " + std::to_string(maxBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path, "cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace facestyler
