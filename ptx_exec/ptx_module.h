// The syntax tree of one PTX module, as the parser (parser.h) reads it from text: module
// directives, module-scope variables, kernels (.entry) and functions (.func) with their
// parameters, and each function's body as a flat list of statements (register and variable
// declarations, labels, instructions). Nothing here is interpreted: an instruction keeps its
// opcode and its dot-modifiers as written ("ld" + {".global", ".v4", ".f32"}); the decoder
// (decode.h) gives them meaning. Every node carries the line and column it came from, so a
// later error can point at the source. Grammar: PTX ISA 9.0, chapters 4 (syntax), 5 (state
// spaces, types, variables), 9 (instructions) and 11 (directives).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vksim::ptx_exec {

struct SourceLocation {
  uint32_t line = 0;    // 1-based
  uint32_t column = 0;  // 1-based, in bytes
};

enum class StateSpace { kReg, kSreg, kConst, kGlobal, kLocal, kParam, kShared, kGeneric };
const char* StateSpaceName(StateSpace space);  // ".global"...; "" for kGeneric

// A fundamental type as written (.u32, .f16x2, .pred, ...), kept as its spelling without the dot.
struct DataType {
  std::string name;  // "u32", "b64", "pred", "f16x2"; empty when no type was written
  bool empty() const { return name.empty(); }
};

// One operand of an instruction.
struct Operand {
  enum class Kind {
    kRegister,   // %r1, %tid.x (a special register's component is part of the name)
    kPredicatePair,  // %p|%q: setp's two destinations (name | second)
    kInteger,    // 42, -1, 0xff, 0b101, 017 (integer_bits holds the 64-bit pattern)
    kFloat,      // 0f3F800000 (f32 bits), 0d3FF0000000000000 or 1.5 (f64 bits)
    kSymbol,     // a variable, parameter, function or label name
    kAddress,    // [base+offset], [base], [offset]: base is a register or symbol (or empty)
    kImageAddress,  // [a, c] / [a, b, c] of tex, tld4, suld, sust: name is a; elements b?, c
    kVector,     // {a, b, ...}: elements are registers, immediates or the sink
    kSink,       // _
  };
  Kind kind = Kind::kRegister;
  SourceLocation where;
  std::string name;            // register, symbol, or address base ("" for an absolute address)
  std::string second;          // kPredicatePair: the second predicate
  bool negated = false;        // !%p (predicate operands of setp/selp/and.pred ...)
  uint64_t integer_bits = 0;   // kInteger value; kFloat bits; kAddress byte offset
  bool is_f32_literal = false; // kFloat written as 0f...: integer_bits holds 32 bits
  bool base_is_register = false;  // kAddress: name is a register (else a symbol or empty)
  std::vector<Operand> elements;  // kVector; kImageAddress: the operands after the handle
};

struct Instruction {
  SourceLocation where;
  std::optional<std::string> guard;  // @%p or @!%p: the predicate register
  bool guard_negated = false;
  std::string opcode;                   // "ld", "setp", "shfl"
  std::vector<std::string> modifiers;   // {".sync", ".down", ".b32"}, in written order
  std::vector<Operand> operands;
  // call only: (ret0, ...) before the callee and (arg0, ...) after it. The callee is operands[0].
  std::vector<Operand> call_results;
  std::vector<Operand> call_arguments;
  bool call_has_result_list = false;
};

// A variable declaration: .reg, .local, .shared, .global, .const or .param, at module scope,
// in a function body or as a parameter.
struct Variable {
  SourceLocation where;
  StateSpace space = StateSpace::kReg;
  DataType type;
  uint32_t vector_width = 1;    // .v2/.v4 variables
  uint32_t alignment = 0;       // .align N (0: natural)
  std::string name;
  // "%r<8>": a range of registers %r0..%r7 (parameterized name); 0 for a single variable.
  uint32_t range_count = 0;
  // Array dimensions: [16] -> {16}; [] -> {0} (size from the initializer, or .extern dynamic).
  std::vector<uint64_t> dimensions;
  bool has_unsized_dimension = false;
  // Initializer values in order (flattened): integers or float bits, or symbol names (generic
  // addresses of other variables).
  std::vector<Operand> initializer;
  bool is_extern = false, is_visible = false, is_weak = false, is_common = false;
  // Parameter attributes (kernel .ptr parameters): .ptr .global/.shared/... .align N
  bool is_pointer = false;
  StateSpace pointee_space = StateSpace::kGeneric;
};

enum class StatementKind { kInstruction, kLabel, kVariable, kBlockBegin, kBlockEnd };

struct Statement {
  StatementKind kind = StatementKind::kInstruction;
  SourceLocation where;
  Instruction instruction;  // kInstruction
  std::string label;        // kLabel
  Variable variable;        // kVariable
};

// Performance-tuning directives on a kernel (section 11.4): kept because .reqntid gives the
// CTA shape a kernel needs.
struct KernelDirectives {
  std::vector<uint32_t> maxntid, reqntid;
  std::optional<uint32_t> minnctapersm, maxnreg, maxnctapersm;
};

struct Function {
  SourceLocation where;
  bool is_entry = false;  // .entry (kernel) or .func
  bool is_visible = false, is_extern = false, is_weak = false;
  bool has_body = false;  // false: a prototype ("... ;")
  std::string name;
  std::vector<Variable> results;     // .func (.param .b32 ret) name(...)
  std::vector<Variable> parameters;
  KernelDirectives directives;
  std::vector<Statement> body;  // statements in order; nested { } appear as kBlockBegin/End
};

struct Module {
  std::string version;         // "9.0"
  std::string target;          // "sm_90" (first target; more are kept in target_options)
  std::vector<std::string> target_options;  // e.g. "texmode_independent", "debug"
  uint32_t address_size = 64;  // 32 or 64
  bool has_address_size = false;
  std::vector<Variable> variables;  // module-scope .global/.const/.shared variables
  std::vector<Function> functions;  // in module order; prototypes included

  const Function* FindFunction(const std::string& name) const;  // the one with a body first
};

}  // namespace vksim::ptx_exec
