// Recursive-descent PTX parser (parser.h) over the tokens of lexer.h. The grammar follows PTX
// ISA 9.0: module directives (section 11.1-11.2), linking directives (11.6), kernel and
// function declarations (11.3), performance-tuning directives (11.4), variable declarations
// (5.4: state space, .align, .v2/.v4, type, name, <range>, [dims], = initializer), and
// instructions (9.1: [@[!]pred] opcode{.modifier} operand, ...;). The first error ends the
// parse; internally it unwinds with an exception that never leaves ParsePtx.
#include "ptx_exec/parser.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "ptx_exec/lexer.h"

namespace vksim::ptx_exec {

const char* StateSpaceName(StateSpace space) {
  switch (space) {
    case StateSpace::kReg: return ".reg";
    case StateSpace::kSreg: return ".sreg";
    case StateSpace::kConst: return ".const";
    case StateSpace::kGlobal: return ".global";
    case StateSpace::kLocal: return ".local";
    case StateSpace::kParam: return ".param";
    case StateSpace::kShared: return ".shared";
    case StateSpace::kGeneric: return "";
  }
  return "";
}

const Function* Module::FindFunction(const std::string& function_name) const {
  const Function* prototype = nullptr;
  for (const Function& function : functions) {
    if (function.name != function_name) continue;
    if (function.has_body) return &function;
    prototype = &function;
  }
  return prototype;
}

std::string ParseError::ToString() const {
  return std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + message;
}

namespace {

struct ParseFailure {
  ParseError error;
};

bool IsTypeName(std::string_view name) {
  static constexpr std::string_view kTypes[] = {
      "s8",  "s16", "s32", "s64", "u8",  "u16",  "u32",   "u64",   "b8",   "b16",  "b32",
      "b64", "b128", "f16", "f16x2", "bf16", "bf16x2", "f32", "f64", "pred", "tf32", "e4m3",
      "e5m2", "e4m3x2", "e5m2x2", "s16x2", "u16x2"};
  for (std::string_view type : kTypes) {
    if (name == type) return true;
  }
  return false;
}

std::optional<StateSpace> StateSpaceOf(std::string_view dot_word) {
  if (dot_word == ".reg") return StateSpace::kReg;
  if (dot_word == ".sreg") return StateSpace::kSreg;
  if (dot_word == ".const") return StateSpace::kConst;
  if (dot_word == ".global") return StateSpace::kGlobal;
  if (dot_word == ".local") return StateSpace::kLocal;
  if (dot_word == ".param") return StateSpace::kParam;
  if (dot_word == ".shared") return StateSpace::kShared;
  return std::nullopt;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  Module ParseModule() {
    Module module;
    bool seen_version = false;
    while (Current().kind != TokenKind::kEnd) {
      const Token& token = Current();
      if (token.Is(TokenKind::kDotWord, ".version")) {
        Next();
        const Token& number = Current();
        if (number.kind != TokenKind::kFloat && number.kind != TokenKind::kInteger) {
          Fail(number, "expected a version number after .version");
        }
        module.version = number.text;
        seen_version = true;
        Next();
      } else if (!seen_version) {
        Fail(token, "a PTX module starts with .version, found " + DescribeToken(token));
      } else if (token.Is(TokenKind::kDotWord, ".target")) {
        Next();
        module.target = ExpectIdentifier("a target (sm_90) after .target");
        while (AcceptPunct(',')) {
          module.target_options.push_back(ExpectIdentifier("a target option after ','"));
        }
      } else if (token.Is(TokenKind::kDotWord, ".address_size")) {
        Next();
        uint64_t size = ExpectInteger("32 or 64 after .address_size");
        if (size != 32 && size != 64) Fail(Previous(), ".address_size must be 32 or 64");
        module.address_size = static_cast<uint32_t>(size);
        module.has_address_size = true;
      } else {
        ParseModuleDeclaration(module);
      }
    }
    if (!seen_version) Fail(Current(), "a PTX module starts with .version, found end of input");
    return module;
  }

 private:
  // --- Token access ------------------------------------------------------------------------
  const Token& Current() const { return tokens_[index_]; }
  const Token& Peek(size_t ahead) const {
    return tokens_[std::min(index_ + ahead, tokens_.size() - 1)];
  }
  const Token& Previous() const { return tokens_[index_ == 0 ? 0 : index_ - 1]; }
  void Next() {
    if (index_ + 1 < tokens_.size()) ++index_;
  }
  [[noreturn]] void Fail(const Token& at, std::string message) {
    throw ParseFailure{ParseError{at.where, std::move(message)}};
  }
  bool AcceptPunct(char c) {
    if (!Current().IsPunct(c)) return false;
    Next();
    return true;
  }
  void ExpectPunct(char c, std::string_view context) {
    if (!AcceptPunct(c)) {
      Fail(Current(), std::string("expected '") + c + "' " + std::string(context) + ", found " +
                          DescribeToken(Current()));
    }
  }
  bool AcceptDotWord(std::string_view word) {
    if (!Current().Is(TokenKind::kDotWord, word)) return false;
    Next();
    return true;
  }
  std::string ExpectIdentifier(std::string_view what) {
    if (Current().kind != TokenKind::kIdentifier) {
      Fail(Current(), "expected " + std::string(what) + ", found " + DescribeToken(Current()));
    }
    std::string text = Current().text;
    Next();
    return text;
  }
  uint64_t ExpectInteger(std::string_view what) {
    if (Current().kind != TokenKind::kInteger) {
      Fail(Current(), "expected " + std::string(what) + ", found " + DescribeToken(Current()));
    }
    uint64_t value = IntegerValue(Current());
    Next();
    return value;
  }
  uint32_t ExpectSmallInteger(std::string_view what, uint64_t limit) {
    const Token& at = Current();
    uint64_t value = ExpectInteger(what);
    if (value > limit) {
      Fail(at, std::string(what) + " is too large (" + std::to_string(value) + " > " +
                   std::to_string(limit) + ")");
    }
    return static_cast<uint32_t>(value);
  }

  uint64_t IntegerValue(const Token& token) {
    std::string_view text = token.text;
    if (!text.empty() && (text.back() == 'U' || text.back() == 'u')) text.remove_suffix(1);
    int base = 10;
    if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
      base = 16;
      text.remove_prefix(2);
    } else if (text.size() > 2 && text[0] == '0' && (text[1] == 'b' || text[1] == 'B')) {
      base = 2;
      text.remove_prefix(2);
    } else if (text.size() > 1 && text[0] == '0') {
      base = 8;
      text.remove_prefix(1);
    }
    uint64_t value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
    if (ec != std::errc() || end != text.data() + text.size()) {
      Fail(token, "integer constant " + DescribeToken(token) + " does not fit 64 bits");
    }
    return value;
  }

  // Float constant bits: 0f -> 32-bit pattern (is_f32), 0d or decimal -> 64-bit pattern.
  uint64_t FloatBits(const Token& token, bool& is_f32) {
    const std::string& text = token.text;
    is_f32 = false;
    if (text.size() > 2 && text[0] == '0' && std::strchr("fFdD", text[1]) != nullptr) {
      is_f32 = text[1] == 'f' || text[1] == 'F';
      uint64_t bits = 0;
      std::from_chars(text.data() + 2, text.data() + text.size(), bits, 16);
      return bits;
    }
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) Fail(token, "bad float constant " + text);
    return std::bit_cast<uint64_t>(value);
  }

  // --- Module scope --------------------------------------------------------------------------
  void ParseModuleDeclaration(Module& module) {
    const Token& start = Current();
    if (start.kind == TokenKind::kDotWord && SkipIgnoredDirective()) return;
    bool is_visible = false, is_extern = false, is_weak = false, is_common = false;
    while (true) {
      if (AcceptDotWord(".visible")) {
        is_visible = true;
      } else if (AcceptDotWord(".extern")) {
        is_extern = true;
      } else if (AcceptDotWord(".weak")) {
        is_weak = true;
      } else if (AcceptDotWord(".common")) {
        is_common = true;
      } else {
        break;
      }
    }
    const Token& token = Current();
    if (token.Is(TokenKind::kDotWord, ".entry") || token.Is(TokenKind::kDotWord, ".func")) {
      Function function = ParseFunction();
      function.is_visible = is_visible;
      function.is_extern = is_extern;
      function.is_weak = is_weak;
      module.functions.push_back(std::move(function));
      return;
    }
    if (token.kind == TokenKind::kDotWord) {
      std::optional<StateSpace> space = StateSpaceOf(token.text);
      if (space && (*space == StateSpace::kGlobal || *space == StateSpace::kConst ||
                    *space == StateSpace::kShared)) {
        std::vector<Variable> variables = ParseVariableDeclaration();
        for (Variable& variable : variables) {
          variable.is_extern = is_extern;
          variable.is_visible = is_visible;
          variable.is_weak = is_weak;
          variable.is_common = is_common;
          module.variables.push_back(std::move(variable));
        }
        return;
      }
      if (space) {
        Fail(token, std::string(token.text) + " variables are not allowed at module scope");
      }
      Fail(token, "unsupported directive " + token.text + " at module scope");
    }
    Fail(token, "expected a directive, .entry, .func or a variable at module scope, found " +
                    DescribeToken(token));
  }

  // .pragma "...";  .file N "name"[, t, s]  .loc ...  .section name { ... }: nothing to run.
  bool SkipIgnoredDirective() {
    const Token& token = Current();
    if (token.text == ".pragma") {
      Next();
      if (Current().kind != TokenKind::kString) Fail(Current(), "expected a string after .pragma");
      while (Current().kind == TokenKind::kString || Current().IsPunct(',')) Next();
      ExpectPunct(';', "after .pragma");
      return true;
    }
    if (token.text == ".file" || token.text == ".loc") {
      // Line-oriented: everything up to the end of the line.
      uint32_t line = token.where.line;
      Next();
      while (Current().kind != TokenKind::kEnd && Current().where.line == line) Next();
      return true;
    }
    if (token.text == ".section") {
      Next();
      if (Current().kind != TokenKind::kDotWord && Current().kind != TokenKind::kIdentifier) {
        Fail(Current(), "expected a section name after .section");
      }
      Next();
      ExpectPunct('{', "to open the .section");
      int depth = 1;
      while (depth > 0) {
        if (Current().kind == TokenKind::kEnd) Fail(Current(), "unterminated .section");
        if (Current().IsPunct('{')) ++depth;
        if (Current().IsPunct('}')) --depth;
        Next();
      }
      return true;
    }
    return false;
  }

  Function ParseFunction() {
    Function function;
    function.where = Current().where;
    function.is_entry = Current().text == ".entry";
    Next();
    if (!function.is_entry && Current().IsPunct('(')) {
      function.results = ParseParameterList("result");
    }
    function.name = ExpectIdentifier(function.is_entry ? "the kernel's name after .entry"
                                                       : "the function's name after .func");
    if (Current().IsPunct('(')) function.parameters = ParseParameterList("parameter");
    ParseKernelDirectives(function);
    if (AcceptPunct(';')) return function;
    if (!Current().IsPunct('{')) {
      Fail(Current(), "expected '{' or ';' after the declaration of " + function.name +
                          ", found " + DescribeToken(Current()));
    }
    function.has_body = true;
    ParseBody(function);
    return function;
  }

  std::vector<Variable> ParseParameterList(std::string_view what) {
    ExpectPunct('(', "to open the parameter list");
    std::vector<Variable> list;
    if (AcceptPunct(')')) return list;
    do {
      const Token& at = Current();
      if (!at.Is(TokenKind::kDotWord, ".param") && !at.Is(TokenKind::kDotWord, ".reg")) {
        Fail(at, "expected .param or .reg to declare a " + std::string(what) + ", found " +
                     DescribeToken(at));
      }
      Variable variable = ParseOneVariable(/*allow_initializer=*/false);
      list.push_back(std::move(variable));
    } while (AcceptPunct(','));
    ExpectPunct(')', "to close the parameter list");
    return list;
  }

  void ParseKernelDirectives(Function& function) {
    while (Current().kind == TokenKind::kDotWord) {
      const std::string& word = Current().text;
      auto dims = [&](std::vector<uint32_t>& out) {
        Next();
        out.clear();
        do {
          out.push_back(ExpectSmallInteger("a thread count", 1u << 20));
        } while (out.size() < 3 && AcceptPunct(','));
      };
      if (word == ".maxntid") {
        dims(function.directives.maxntid);
      } else if (word == ".reqntid") {
        dims(function.directives.reqntid);
      } else if (word == ".minnctapersm") {
        Next();
        function.directives.minnctapersm = ExpectSmallInteger("a CTA count", 1u << 20);
      } else if (word == ".maxnctapersm") {
        Next();
        function.directives.maxnctapersm = ExpectSmallInteger("a CTA count", 1u << 20);
      } else if (word == ".maxnreg") {
        Next();
        function.directives.maxnreg = ExpectSmallInteger("a register count", 1u << 20);
      } else if (word == ".noreturn") {
        Next();
      } else if (word == ".pragma") {
        SkipIgnoredDirective();
      } else {
        Fail(Current(), "unsupported directive " + word + " on " + function.name);
      }
    }
  }

  // --- Variables -----------------------------------------------------------------------------
  // space {.align N | .vN | .ptr [space] | .attribute(...)} type name[<n>][dims][= init]
  // {, name...} ;
  std::vector<Variable> ParseVariableDeclaration() {
    std::vector<Variable> variables;
    Variable first = ParseOneVariable(/*allow_initializer=*/true);
    variables.push_back(first);
    while (AcceptPunct(',')) {
      Variable more = first;
      more.where = Current().where;
      more.initializer.clear();
      more.dimensions.clear();
      more.has_unsized_dimension = false;
      more.range_count = 0;
      ParseVariableNameAndRest(more, /*allow_initializer=*/true);
      variables.push_back(std::move(more));
    }
    ExpectPunct(';', "after the declaration");
    return variables;
  }

  Variable ParseOneVariable(bool allow_initializer) {
    Variable variable;
    variable.where = Current().where;
    std::optional<StateSpace> space = StateSpaceOf(Current().text);
    if (!space || Current().kind != TokenKind::kDotWord) {
      Fail(Current(), "expected a state space, found " + DescribeToken(Current()));
    }
    variable.space = *space;
    Next();
    while (Current().kind == TokenKind::kDotWord) {
      const Token& word = Current();
      std::string_view name = std::string_view(word.text).substr(1);
      if (word.text == ".align") {
        Next();
        const Token& at = Current();
        uint32_t alignment = ExpectSmallInteger("an alignment after .align", 1u << 16);
        if (alignment == 0 || (alignment & (alignment - 1)) != 0) {
          Fail(at, ".align needs a power of two");
        }
        variable.alignment = alignment;
      } else if (word.text == ".v2" || word.text == ".v4" || word.text == ".v8") {
        variable.vector_width = static_cast<uint32_t>(word.text[2] - '0');
        Next();
      } else if (word.text == ".ptr") {
        variable.is_pointer = true;
        Next();
        if (Current().kind == TokenKind::kDotWord) {
          if (std::optional<StateSpace> pointee = StateSpaceOf(Current().text)) {
            variable.pointee_space = *pointee;
            Next();
          }
        }
      } else if (IsTypeName(name)) {
        variable.type.name = std::string(name);
        Next();
        break;
      } else {
        Fail(word, "unsupported attribute " + word.text + " in a variable declaration");
      }
    }
    if (variable.type.empty()) {
      Fail(Current(), "expected a type in the declaration, found " + DescribeToken(Current()));
    }
    // Kernel pointer parameters carry their attributes after the type (section 5.1.6.1):
    // .param .u64 .ptr .global .align 4 name
    while (Current().kind == TokenKind::kDotWord) {
      if (AcceptDotWord(".ptr")) {
        variable.is_pointer = true;
      } else if (AcceptDotWord(".align")) {
        const Token& at = Current();
        uint32_t alignment = ExpectSmallInteger("an alignment after .align", 1u << 16);
        if (alignment == 0 || (alignment & (alignment - 1)) != 0) {
          Fail(at, ".align needs a power of two");
        }
        variable.alignment = alignment;
      } else if (std::optional<StateSpace> pointee = StateSpaceOf(Current().text);
                 pointee && variable.is_pointer) {
        variable.pointee_space = *pointee;
        Next();
      } else {
        Fail(Current(), "unsupported attribute " + Current().text + " after the type");
      }
    }
    ParseVariableNameAndRest(variable, allow_initializer);
    return variable;
  }

  void ParseVariableNameAndRest(Variable& variable, bool allow_initializer) {
    variable.name = ExpectIdentifier("a variable name");
    if (AcceptPunct('<')) {
      variable.range_count = ExpectSmallInteger("a register count", 1u << 24);
      ExpectPunct('>', "after the register count");
    }
    while (AcceptPunct('[')) {
      if (variable.dimensions.size() >= 8) Fail(Previous(), "too many array dimensions");
      if (AcceptPunct(']')) {
        variable.dimensions.push_back(0);
        variable.has_unsized_dimension = true;
        continue;
      }
      variable.dimensions.push_back(ExpectInteger("an array size"));
      ExpectPunct(']', "after the array size");
    }
    if (Current().IsPunct('=')) {
      if (!allow_initializer) Fail(Current(), "a parameter cannot have an initializer");
      Next();
      ParseInitializer(variable.initializer, 0);
    }
  }

  void ParseInitializer(std::vector<Operand>& out, int depth) {
    if (depth > kMaxPtxNesting) Fail(Current(), "initializer nested too deeply");
    if (AcceptPunct('{')) {
      if (!Current().IsPunct('}')) {
        do {
          ParseInitializer(out, depth + 1);
        } while (AcceptPunct(','));
      }
      ExpectPunct('}', "to close the initializer");
      return;
    }
    if (Current().kind == TokenKind::kIdentifier && Current().text == "generic" &&
        Peek(1).IsPunct('(')) {
      Next();
      Next();
      Operand symbol;
      symbol.kind = Operand::Kind::kSymbol;
      symbol.where = Current().where;
      symbol.name = ExpectIdentifier("a variable name in generic()");
      ExpectPunct(')', "after generic(name");
      out.push_back(std::move(symbol));
      return;
    }
    out.push_back(ParseScalarOperand("an initializer value"));
  }

  // --- Function bodies -----------------------------------------------------------------------
  void ParseBody(Function& function) {
    ExpectPunct('{', "to open the body");
    int depth = 1;
    while (depth > 0) {
      const Token& token = Current();
      if (token.kind == TokenKind::kEnd) {
        Fail(token, "the body of " + function.name + " is not closed with '}'");
      }
      if (token.IsPunct('{')) {
        if (++depth > kMaxPtxNesting) Fail(token, "scopes nested too deeply");
        Statement statement;
        statement.kind = StatementKind::kBlockBegin;
        statement.where = token.where;
        function.body.push_back(std::move(statement));
        Next();
        continue;
      }
      if (token.IsPunct('}')) {
        Next();
        if (--depth == 0) break;
        Statement statement;
        statement.kind = StatementKind::kBlockEnd;
        statement.where = token.where;
        function.body.push_back(std::move(statement));
        continue;
      }
      if (token.kind == TokenKind::kDotWord) {
        if (SkipIgnoredDirective()) continue;
        std::optional<StateSpace> space = StateSpaceOf(token.text);
        if (!space) Fail(token, "unsupported directive " + token.text + " in a function body");
        for (Variable& variable : ParseVariableDeclaration()) {
          Statement statement;
          statement.kind = StatementKind::kVariable;
          statement.where = variable.where;
          statement.variable = std::move(variable);
          function.body.push_back(std::move(statement));
        }
        continue;
      }
      if (token.kind == TokenKind::kIdentifier && Peek(1).IsPunct(':')) {
        Statement statement;
        statement.kind = StatementKind::kLabel;
        statement.where = token.where;
        statement.label = token.text;
        if (statement.label[0] == '%') Fail(token, "a label cannot start with '%'");
        Next();
        Next();
        function.body.push_back(std::move(statement));
        continue;
      }
      Statement statement;
      statement.kind = StatementKind::kInstruction;
      statement.where = token.where;
      statement.instruction = ParseInstruction();
      function.body.push_back(std::move(statement));
    }
  }

  Instruction ParseInstruction() {
    Instruction instruction;
    instruction.where = Current().where;
    if (AcceptPunct('@')) {
      instruction.guard_negated = AcceptPunct('!');
      if (Current().kind != TokenKind::kIdentifier || Current().text[0] != '%') {
        Fail(Current(), "expected a predicate register after '@', found " +
                            DescribeToken(Current()));
      }
      instruction.guard = ExpectIdentifier("a predicate register after '@'");
    }
    const Token& opcode = Current();
    if (opcode.kind != TokenKind::kIdentifier || opcode.text[0] == '%' ||
        opcode.text[0] == '$') {
      Fail(opcode, "expected an instruction, found " + DescribeToken(opcode));
    }
    instruction.where = opcode.where;
    instruction.opcode = opcode.text;
    Next();
    while (Current().kind == TokenKind::kDotWord && !Current().space_before) {
      instruction.modifiers.push_back(Current().text);
      Next();
    }
    if (instruction.opcode == "call") {
      ParseCallOperands(instruction);
    } else if (!Current().IsPunct(';')) {
      do {
        instruction.operands.push_back(ParseOperand());
      } while (AcceptPunct(','));
    }
    if (!Current().IsPunct(';')) {
      Fail(Current(), "expected ';' after the instruction, found " + DescribeToken(Current()));
    }
    Next();
    return instruction;
  }

  // call{.uni} [(results),] callee [, (arguments)] [, prototype];
  void ParseCallOperands(Instruction& instruction) {
    auto list = [&](std::vector<Operand>& out) {
      ExpectPunct('(', "to open a call's list");
      if (!Current().IsPunct(')')) {
        do {
          out.push_back(ParseOperand());
        } while (AcceptPunct(','));
      }
      ExpectPunct(')', "to close a call's list");
    };
    if (Current().IsPunct('(')) {
      instruction.call_has_result_list = true;
      list(instruction.call_results);
      ExpectPunct(',', "after a call's results");
    }
    instruction.operands.push_back(ParseOperand());
    if (AcceptPunct(',')) {
      if (Current().IsPunct('(')) {
        list(instruction.call_arguments);
        if (AcceptPunct(',')) instruction.operands.push_back(ParseOperand());
      } else {
        instruction.operands.push_back(ParseOperand());
      }
    }
  }

  Operand ParseOperand() {
    const Token& token = Current();
    if (token.IsPunct('[')) return ParseAddress();
    if (token.IsPunct('{')) {
      Operand vector;
      vector.kind = Operand::Kind::kVector;
      vector.where = token.where;
      Next();
      do {
        if (vector.elements.size() >= 8) Fail(Current(), "a vector operand has at most 8 elements");
        vector.elements.push_back(ParseScalarOperand("a vector element"));
      } while (AcceptPunct(','));
      ExpectPunct('}', "to close the vector operand");
      return vector;
    }
    Operand operand = ParseScalarOperand("an operand");
    if (operand.kind == Operand::Kind::kRegister && Current().IsPunct('|')) {
      Next();
      operand.kind = Operand::Kind::kPredicatePair;
      operand.second = ExpectIdentifier("a predicate register after '|'");
    }
    return operand;
  }

  // A register (with component), !register, symbol, integer, float, -number or the sink _.
  Operand ParseScalarOperand(std::string_view what) {
    Operand operand;
    operand.where = Current().where;
    if (AcceptPunct('!')) {
      operand.negated = true;
      if (Current().kind != TokenKind::kIdentifier || Current().text[0] != '%') {
        Fail(Current(), "expected a predicate register after '!'");
      }
    }
    bool minus = false;
    if (!operand.negated && Current().IsPunct('-')) {
      minus = true;
      Next();
      if (Current().kind != TokenKind::kInteger && Current().kind != TokenKind::kFloat) {
        Fail(Current(), "expected a number after '-'");
      }
    }
    const Token& token = Current();
    switch (token.kind) {
      case TokenKind::kIdentifier:
        if (token.text == "_") {
          operand.kind = Operand::Kind::kSink;
          Next();
          return operand;
        }
        operand.name = token.text;
        operand.kind =
            token.text[0] == '%' ? Operand::Kind::kRegister : Operand::Kind::kSymbol;
        Next();
        // Special-register components: %tid.x, %ntid.y ...
        if (operand.kind == Operand::Kind::kRegister && Current().kind == TokenKind::kDotWord &&
            !Current().space_before &&
            (Current().text == ".x" || Current().text == ".y" || Current().text == ".z" ||
             Current().text == ".w")) {
          operand.name += Current().text;
          Next();
        }
        return operand;
      case TokenKind::kInteger:
        operand.kind = Operand::Kind::kInteger;
        operand.integer_bits = IntegerValue(token);
        if (minus) operand.integer_bits = ~operand.integer_bits + 1;
        Next();
        return operand;
      case TokenKind::kFloat: {
        operand.kind = Operand::Kind::kFloat;
        operand.integer_bits = FloatBits(token, operand.is_f32_literal);
        if (minus) operand.integer_bits ^= operand.is_f32_literal ? 0x80000000ull : (1ull << 63);
        Next();
        return operand;
      }
      case TokenKind::kDotWord:
      case TokenKind::kString:
      case TokenKind::kPunct:
      case TokenKind::kEnd:
        break;
    }
    Fail(token, "expected " + std::string(what) + ", found " + DescribeToken(token));
  }

  // [reg], [reg+imm], [reg+-imm], [reg-imm], [symbol+imm], [imm], and image addresses [a, {b,} c]
  Operand ParseAddress() {
    Operand address;
    address.kind = Operand::Kind::kAddress;
    address.where = Current().where;
    ExpectPunct('[', "to open an address");
    if (Current().kind == TokenKind::kIdentifier) {
      address.name = Current().text;
      address.base_is_register = address.name[0] == '%';
      Next();
      if (AcceptPunct(',')) {
        // [texture, coordinates] or [texture, sampler, coordinates] (tex, tld4, suld, sust).
        address.kind = Operand::Kind::kImageAddress;
        do {
          if (address.elements.size() >= 2) Fail(Current(), "an image address has at most three parts");
          address.elements.push_back(ParseOperand());
        } while (AcceptPunct(','));
        ExpectPunct(']', "to close the image address");
        return address;
      }
      if (Current().IsPunct('+') || Current().IsPunct('-')) {
        bool minus = Current().IsPunct('-');
        Next();
        if (AcceptPunct('-')) minus = !minus;
        uint64_t offset = ExpectInteger("an offset in the address");
        address.integer_bits = minus ? ~offset + 1 : offset;
      }
    } else {
      bool minus = AcceptPunct('-');
      uint64_t offset = ExpectInteger("a register, variable or offset in the address");
      address.integer_bits = minus ? ~offset + 1 : offset;
    }
    ExpectPunct(']', "to close the address");
    return address;
  }

  std::vector<Token> tokens_;
  size_t index_ = 0;
};

}  // namespace

ParseResult ParsePtx(std::string_view text) {
  ParseResult result;
  LexResult lexed = LexPtx(text);
  if (!lexed.ok) {
    result.error = ParseError{lexed.error_where, lexed.error};
    return result;
  }
  try {
    Parser parser(std::move(lexed.tokens));
    result.module = parser.ParseModule();
  } catch (const ParseFailure& failure) {
    result.error = failure.error;
    result.module.reset();
  }
  return result;
}

}  // namespace vksim::ptx_exec
