// Splits PTX text into tokens (PTX ISA 9.0 section 4: identifiers, dot-words such as .u32 or
// .L1::no_allocate, integer and float constants, strings, punctuation). Comments are dropped.
// Each token knows where it starts and whether whitespace came before it, because PTX's
// modifiers and register components are glued on without it (mov.u32, %tid.x).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ptx_exec/ptx_module.h"

namespace vksim::ptx_exec {

enum class TokenKind {
  kIdentifier,  // foo, %r1, $L__BB0_2, _
  kDotWord,     // .u32, .global, .x (text includes the dot)
  kInteger,     // 42, 0xff, 017, 0b1, 7U (text as written)
  kFloat,       // 0f3F800000, 0d..., 1.5, 2e3
  kString,      // "..." (text without the quotes)
  kPunct,       // one of , ; : { } [ ] ( ) + - ! @ | < > =
  kEnd,
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;
  SourceLocation where;
  bool space_before = true;  // whitespace, a comment or the start of the text precedes it
  bool Is(TokenKind k, std::string_view t) const { return kind == k && text == t; }
  bool IsPunct(char c) const { return kind == TokenKind::kPunct && text.size() == 1 && text[0] == c; }
};

struct LexResult {
  std::vector<Token> tokens;  // ends with one kEnd token
  bool ok = true;
  SourceLocation error_where;
  std::string error;
};

LexResult LexPtx(std::string_view text);

// How a token reads in a message: 'text', "end of input", or "string \"...\"".
std::string DescribeToken(const Token& token);

}  // namespace vksim::ptx_exec
