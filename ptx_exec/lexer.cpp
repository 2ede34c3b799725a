// PTX tokenizer (lexer.h). Follows PTX ISA 9.0 section 4.3 for identifiers
// ([a-zA-Z][a-zA-Z0-9_$]* or [_$%][a-zA-Z0-9_$]+) and 4.5 for constants (decimal, 0x hex,
// leading-zero octal, 0b binary, optional U suffix; 0f/0F + 8 hex digits for f32 bits, 0d/0D +
// 16 for f64 bits, decimal floats with a point or an exponent).
#include "ptx_exec/lexer.h"

#include <cctype>

namespace vksim::ptx_exec {
namespace {

bool IsIdentStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$' || c == '%';
}
bool IsIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
}
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsHex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  LexResult Run() {
    LexResult result;
    bool space = true;
    while (true) {
      space = SkipSpaceAndComments() || space;
      if (!error_.empty()) break;
      if (pos_ >= text_.size()) break;
      Token token;
      token.where = Here();
      token.space_before = space;
      space = false;
      if (!LexOne(token)) break;
      result.tokens.push_back(std::move(token));
    }
    Token end;
    end.kind = TokenKind::kEnd;
    end.where = Here();
    result.tokens.push_back(end);
    if (!error_.empty()) {
      result.ok = false;
      result.error = error_;
      result.error_where = error_where_;
    }
    return result;
  }

 private:
  SourceLocation Here() const { return {line_, column_}; }
  char Peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void Fail(SourceLocation where, std::string message) {
    if (error_.empty()) {
      error_ = std::move(message);
      error_where_ = where;
    }
  }

  // Returns whether anything was skipped.
  bool SkipSpaceAndComments() {
    bool skipped = false;
    while (pos_ < text_.size()) {
      char c = Peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        Advance();
      } else if (c == '/' && Peek(1) == '/') {
        while (pos_ < text_.size() && Peek() != '\n') Advance();
      } else if (c == '/' && Peek(1) == '*') {
        SourceLocation start = Here();
        Advance();
        Advance();
        while (pos_ < text_.size() && !(Peek() == '*' && Peek(1) == '/')) Advance();
        if (pos_ >= text_.size()) {
          Fail(start, "unterminated /* comment");
          return true;
        }
        Advance();
        Advance();
      } else {
        break;
      }
      skipped = true;
    }
    return skipped;
  }

  bool LexOne(Token& token) {
    size_t start = pos_;
    char c = Peek();
    if (c == '.' && (IsIdentChar(Peek(1)))) {
      token.kind = TokenKind::kDotWord;
      Advance();
      // Dot-words may hold "::" (.L1::no_allocate, .L2::cache_hint).
      while (IsIdentChar(Peek()) || (Peek() == ':' && Peek(1) == ':' && IsIdentChar(Peek(2)))) {
        if (Peek() == ':') Advance();
        Advance();
      }
    } else if (IsIdentStart(c) && !(c == '%' && !IsIdentChar(Peek(1)))) {
      token.kind = TokenKind::kIdentifier;
      Advance();
      while (IsIdentChar(Peek())) Advance();
    } else if (IsDigit(c)) {
      return LexNumber(token);
    } else if (c == '"') {
      token.kind = TokenKind::kString;
      Advance();
      while (pos_ < text_.size() && Peek() != '"' && Peek() != '\n') {
        if (Peek() == '\\' && pos_ + 1 < text_.size()) Advance();
        Advance();
      }
      if (Peek() != '"') {
        Fail(token.where, "unterminated string");
        return false;
      }
      Advance();
      token.text = std::string(text_.substr(start + 1, pos_ - start - 2));
      return true;
    } else if (std::string_view(",;:{}[]()+-!@|<>=").find(c) != std::string_view::npos) {
      token.kind = TokenKind::kPunct;
      Advance();
    } else {
      std::string shown = std::isprint(static_cast<unsigned char>(c))
                              ? std::string("'") + c + "'"
                              : "byte " + std::to_string(static_cast<unsigned char>(c));
      Fail(token.where, "unexpected character " + shown);
      return false;
    }
    token.text = std::string(text_.substr(start, pos_ - start));
    return true;
  }

  bool LexNumber(Token& token) {
    size_t start = pos_;
    char c1 = Peek(1);
    if (Peek() == '0' && (c1 == 'f' || c1 == 'F' || c1 == 'd' || c1 == 'D')) {
      size_t digits = (c1 == 'f' || c1 == 'F') ? 8 : 16;
      Advance();
      Advance();
      size_t count = 0;
      while (IsHex(Peek())) {
        Advance();
        ++count;
      }
      if (count != digits) {
        Fail(token.where, std::string("a 0") + c1 + " float constant needs exactly " +
                              std::to_string(digits) + " hex digits");
        return false;
      }
      token.kind = TokenKind::kFloat;
    } else if (Peek() == '0' && (c1 == 'x' || c1 == 'X')) {
      Advance();
      Advance();
      if (!IsHex(Peek())) {
        Fail(token.where, "0x needs hex digits");
        return false;
      }
      while (IsHex(Peek())) Advance();
      token.kind = TokenKind::kInteger;
    } else if (Peek() == '0' && (c1 == 'b' || c1 == 'B')) {
      Advance();
      Advance();
      if (Peek() != '0' && Peek() != '1') {
        Fail(token.where, "0b needs binary digits");
        return false;
      }
      while (Peek() == '0' || Peek() == '1') Advance();
      token.kind = TokenKind::kInteger;
    } else {
      while (IsDigit(Peek())) Advance();
      token.kind = TokenKind::kInteger;
      if (Peek() == '.' && !IsIdentStart(Peek(1))) {
        Advance();
        while (IsDigit(Peek())) Advance();
        token.kind = TokenKind::kFloat;
      }
      if (Peek() == 'e' || Peek() == 'E') {
        size_t ahead = (Peek(1) == '+' || Peek(1) == '-') ? 2 : 1;
        if (IsDigit(Peek(ahead))) {
          for (size_t i = 0; i < ahead; ++i) Advance();
          while (IsDigit(Peek())) Advance();
          token.kind = TokenKind::kFloat;
        }
      }
    }
    if (token.kind == TokenKind::kInteger && (Peek() == 'U' || Peek() == 'u')) Advance();
    if (IsIdentChar(Peek())) {
      Fail(Here(), std::string("unexpected '") + Peek() + "' after a number");
      return false;
    }
    token.text = std::string(text_.substr(start, pos_ - start));
    return true;
  }

  std::string_view text_;
  size_t pos_ = 0;
  uint32_t line_ = 1, column_ = 1;
  std::string error_;
  SourceLocation error_where_;
};

}  // namespace

LexResult LexPtx(std::string_view text) { return Lexer(text).Run(); }

std::string DescribeToken(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd:
      return "end of input";
    case TokenKind::kString:
      return "string \"" + token.text.substr(0, 40) + "\"";
    case TokenKind::kIdentifier:
    case TokenKind::kDotWord:
    case TokenKind::kInteger:
    case TokenKind::kFloat:
    case TokenKind::kPunct:
      break;
  }
  return "'" + token.text.substr(0, 60) + "'";
}

}  // namespace vksim::ptx_exec
