// Runs the accuracy suite's operations through the SPIR-V executor (tests/support's
// ShaderRun: a Program built once per shader, dispatched over host vectors) and measures each
// result against the MPFR reference, on `threads` host threads. Conversions and packing have
// integer operands and results and are measured here too, by their own small tables.
#include "tests/accuracy/accuracy_suite.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "tests/accuracy/accuracy_operations.h"
#include "tests/support/shader_runner.h"

namespace vksim::accuracy {
namespace {

constexpr uint64_t kChunk = uint64_t{1} << 20;  // invocations per dispatch (bounds host memory)
constexpr uint32_t kGroupSize = 64;             // local_size_x of every accuracy shader

struct Params {
  uint32_t op;
  uint32_t count;
};

// Error statistics of one operation, mergeable across threads and chunks.
struct Stats {
  uint64_t samples = 0, finite = 0;
  double max_error = 0, sum_error = 0;
  std::string worst;
  uint64_t spec_checked = 0, spec_violations = 0, claim_violations = 0, signed_zero = 0;
  std::string first_violation, first_spec_violation;

  void Merge(const Stats& o) {
    samples += o.samples;
    finite += o.finite;
    sum_error += o.sum_error;
    if (o.max_error > max_error || (worst.empty() && !o.worst.empty() && o.max_error == max_error)) {
      max_error = o.max_error;
      worst = o.worst;
    }
    spec_checked += o.spec_checked;
    spec_violations += o.spec_violations;
    claim_violations += o.claim_violations;
    signed_zero += o.signed_zero;
    if (first_violation.empty()) first_violation = o.first_violation;
    if (first_spec_violation.empty()) first_spec_violation = o.first_spec_violation;
  }
};

std::string DescribeInputs(Inputs in, size_t limit = 4) {
  std::string text;
  for (size_t i = 0; i < std::min(in.size(), limit); ++i) text += (i ? ", " : "") + HexFloat(in[i]);
  if (in.size() > limit) text += ", ...";
  return text;
}

// Splits [0, count) over `threads` workers, each filling its own Stats.
template <typename Fn>
Stats ParallelStats(uint64_t count, uint32_t threads, Fn fn) {
  threads = std::max<uint32_t>(1, std::min<uint64_t>(threads, std::max<uint64_t>(1, count / 256)));
  std::vector<Stats> partial(threads);
  std::vector<std::thread> workers;
  for (uint32_t t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      const uint64_t begin = count * t / threads, end = count * (t + 1) / threads;
      fn(begin, end, partial[t]);
    });
  }
  for (std::thread& w : workers) w.join();
  Stats total;
  for (const Stats& s : partial) total.Merge(s);
  return total;
}

std::string DescribeSample(const std::string& what, const Sample& s) {
  char text[256];
  std::snprintf(text, sizeof text, "%s(%s) [%d]: expected %s, got %s (%.3g)", what.c_str(),
                DescribeInputs(s.in, 8).c_str(), s.component, HexFloat(s.exact).c_str(), HexFloat(s.got).c_str(),
                s.ulps);
  return text;
}

void Record(Stats& stats, const Sample& s, const Bound& spec, const Bound& claim, const std::string& what) {
  ++stats.samples;
  if (std::isfinite(s.ulps)) {
    ++stats.finite;
    stats.sum_error += s.ulps;
  }
  if (s.ulps > stats.max_error || (stats.worst.empty() && s.ulps == stats.max_error)) {
    stats.max_error = s.ulps;
    stats.worst = DescribeInputs(s.in) + (s.in.size() > 1 ? "" : "") + " [" + std::to_string(s.component) + "]";
  }
  if (s.got == 0 && s.exact == 0 && std::signbit(s.got) != std::signbit(s.exact)) ++stats.signed_zero;
  if (spec.covers == nullptr || spec.covers(s)) {
    ++stats.spec_checked;
    if (!spec.holds(s) && stats.spec_violations++ == 0) stats.first_spec_violation = DescribeSample(what, s);
  }
  if ((claim.covers == nullptr || claim.covers(s)) && !claim.holds(s)) {
    if (stats.claim_violations++ == 0) stats.first_violation = DescribeSample(what, s);
  }
}

Row ToRow(const Stats& s, const std::string& operation, const std::string& type, const std::string& unit,
          const Bound& spec, const Bound& claim) {
  Row row;
  row.operation = operation;
  row.type = type;
  row.samples = s.samples;
  row.max_error = s.max_error;
  row.mean_error = s.finite ? s.sum_error / static_cast<double>(s.finite) : 0;
  row.unit = unit;
  row.worst_input = s.worst;
  row.spec_bound = spec.text;
  row.spec_checked = s.spec_checked;
  row.spec_violations = s.spec_violations;
  row.claim_bound = claim.text;
  row.claim_violations = s.claim_violations;
  row.known_issue = claim.known_issue;
  row.first_violation = s.first_violation;
  row.first_spec_violation = s.first_spec_violation;
  row.signed_zero_mismatches = s.signed_zero;
  return row;
}

uint64_t Fnv1a(std::span<const std::byte> bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (std::byte b : bytes) h = (h ^ static_cast<uint8_t>(b)) * 0x100000001b3ull;
  return h;
}

bool AllZero(std::span<const std::byte> bytes) {
  return std::all_of(bytes.begin(), bytes.end(), [](std::byte b) { return b == std::byte{0}; });
}

// Runs dispatches through the executor (Programs built once per shader, warp width and
// precision), or, for the hardware comparison, writes them to a dump or reads a device's
// results for them. A dump is manifest.txt (one line per dispatch: shader, op, count, then each
// buffer's size with "in" and its FNV-1a hash, or "out" for a buffer that starts zeroed),
// inputs.bin (the "in" buffers, in order) and shaders/*.spv; a device's results.bin holds
// every "out" buffer after its dispatch, in the same order. Zeroed buffers count as outputs so
// that neither side needs to know which bindings a shader writes.
class Executor {
 public:
  explicit Executor(const SuiteOptions& options) : options_(options) {
    if (!options_.dump_dir.empty()) {
      std::filesystem::create_directories(options_.dump_dir + "/shaders");
      manifest_.open(options_.dump_dir + "/manifest.txt");
      manifest_ << "vksim-accuracy-dump 1 samples " << options_.random_samples << " seed " << options_.seed << "\n";
      data_.open(options_.dump_dir + "/inputs.bin", std::ios::binary);
    }
    if (!options_.replay_dir.empty()) {
      std::ifstream manifest(options_.replay_dir + "/manifest.txt");
      for (std::string line; std::getline(manifest, line);) {
        if (line.rfind("dispatch ", 0) == 0) replay_lines_.push_back(line);
      }
      data_in_.open(options_.replay_dir + "/results.bin", std::ios::binary);
      if (replay_lines_.empty() || !data_in_) replay_error_ = "no dump or no results.bin in " + options_.replay_dir;
    }
  }

  void SetPrecision(simt::Precision precision) { precision_ = precision; }

  // Runs `shader` row `op` over `count` invocations. Buffers are bound in order.
  bool Run(const std::string& shader, uint32_t op, uint64_t count, std::vector<std::span<std::byte>> buffers,
           std::string& error) {
    if (!options_.dump_dir.empty()) return Dump(shader, op, count, buffers, error);
    if (!options_.replay_dir.empty()) return Replay(shader, op, count, buffers, error);
    testing::ShaderRun run;
    run.shader_dir = options_.shader_dir;
    run.warp_width = options_.warp_width;
    run.threads = options_.threads;
    run.precision = precision_;
    auto& program = programs_[{shader, precision_}];
    if (program == nullptr) {
      if (!run.Build(shader)) {
        error = "build failed: " + run.build_error;
        return false;
      }
      program = run.program;
    }
    run.program = program;
    run.buffers = std::move(buffers);
    run.Push(Params{op, static_cast<uint32_t>(count)});
    run.groups = simt::Dim3{static_cast<uint32_t>((count + kGroupSize - 1) / kGroupSize), 1, 1};
    run.Dispatch();
    if (run.result.fault) {
      error = run.result.fault.Describe();
      return false;
    }
    return true;
  }

 private:
  std::string Describe(const std::string& shader, uint32_t op, uint64_t count,
                       const std::vector<std::span<std::byte>>& buffers) {
    std::string line = "dispatch " + shader + " " + std::to_string(op) + " " + std::to_string(count) + " " +
                       std::to_string(buffers.size());
    for (std::span<std::byte> b : buffers) {
      line += " " + std::to_string(b.size()) +
              (AllZero(b) ? std::string(" out") : " in " + std::to_string(Fnv1a(b)));
    }
    return line;
  }

  bool Dump(const std::string& shader, uint32_t op, uint64_t count, const std::vector<std::span<std::byte>>& buffers,
            std::string& error) {
    const std::string spv = shader + ".spv";
    if (!std::filesystem::exists(options_.dump_dir + "/shaders/" + spv)) {
      std::filesystem::copy_file(options_.shader_dir + "/" + spv, options_.dump_dir + "/shaders/" + spv);
    }
    manifest_ << Describe(shader, op, count, buffers) << "\n";
    for (std::span<std::byte> b : buffers) {
      if (!AllZero(b)) data_.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    }
    error = "dumped";
    return false;
  }

  bool Replay(const std::string& shader, uint32_t op, uint64_t count, std::vector<std::span<std::byte>>& buffers,
              std::string& error) {
    if (!replay_error_.empty()) {
      error = replay_error_;
      return false;
    }
    const std::string expected = Describe(shader, op, count, buffers);
    if (next_ >= replay_lines_.size() || replay_lines_[next_] != expected) {
      error = "the dump does not match this run (other options?) at dispatch " + std::to_string(next_);
      replay_error_ = error;
      return false;
    }
    ++next_;
    for (std::span<std::byte> b : buffers) {
      if (!AllZero(b)) continue;
      if (!data_in_.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()))) {
        error = replay_error_ = "results.bin is short";
        return false;
      }
    }
    return true;
  }

  const SuiteOptions& options_;
  simt::Precision precision_ = simt::Precision::kPrecise;
  std::map<std::pair<std::string, simt::Precision>, std::shared_ptr<const spirv_exec::Program>> programs_;
  std::ofstream manifest_, data_;
  std::ifstream data_in_;
  std::vector<std::string> replay_lines_;
  size_t next_ = 0;
  std::string replay_error_;
};

template <typename T>
std::span<std::byte> Bytes(std::vector<T>& v) {
  return {reinterpret_cast<std::byte*>(v.data()), v.size() * sizeof(T)};
}

int OutputsPerInvocation(Family family) {
  switch (family) {
    case Family::kUnary: return 2;
    case Family::kBinary: return 1;
    case Family::kTernary: return 1;
    case Family::kGeometry: return 16;
  }
  return 1;
}

// Runs a float operation over invocations [0, count) of `inputs` (arity values each) and
// returns its results widened to double.
template <typename T>
bool ExecuteAs(Executor& executor, const FloatOperation& op, const std::vector<double>& inputs, uint64_t count,
               std::vector<double>& outputs, std::string& error) {
  const int outs = OutputsPerInvocation(op.family);
  outputs.assign(count * outs, 0);
  for (uint64_t begin = 0; begin < count; begin += kChunk) {
    const uint64_t n = std::min(kChunk, count - begin);
    std::vector<std::vector<T>> in_buffers;
    if (op.family == Family::kGeometry) {
      in_buffers.emplace_back(n * op.arity);
      for (uint64_t k = 0; k < n * op.arity; ++k) in_buffers[0][k] = static_cast<T>(inputs[begin * op.arity + k]);
    } else {
      for (int a = 0; a < op.arity; ++a) {
        in_buffers.emplace_back(n);
        for (uint64_t i = 0; i < n; ++i) in_buffers[a][i] = static_cast<T>(inputs[(begin + i) * op.arity + a]);
      }
    }
    std::vector<std::vector<T>> out_buffers;
    if (op.family == Family::kGeometry) {
      out_buffers.emplace_back(n * 16);
    } else {
      for (int o = 0; o < outs; ++o) out_buffers.emplace_back(n);
    }
    std::vector<std::span<std::byte>> bound;
    for (auto& b : in_buffers) bound.push_back(Bytes(b));
    for (auto& b : out_buffers) bound.push_back(Bytes(b));
    if (!executor.Run(ShaderName(op.family, *op.format), op.index, n, bound, error)) return false;
    for (uint64_t i = 0; i < n; ++i) {
      for (int o = 0; o < outs; ++o) {
        const T v = op.family == Family::kGeometry ? out_buffers[0][i * 16 + o] : out_buffers[o][i];
        outputs[(begin + i) * outs + o] = static_cast<double>(v);
      }
    }
  }
  return true;
}

bool Execute(Executor& executor, const FloatOperation& op, const std::vector<double>& inputs, uint64_t count,
             std::vector<double>& outputs, std::string& error) {
  switch (op.format->width) {
    case 16: return ExecuteAs<_Float16>(executor, op, inputs, count, outputs, error);
    case 32: return ExecuteAs<float>(executor, op, inputs, count, outputs, error);
    default: return ExecuteAs<double>(executor, op, inputs, count, outputs, error);
  }
}

// The claim of a pass that checks only the spec bound (fast mode, hardware).
Bound SpecOnly() { return {"- (spec bound only)", [](const Sample&) { return true; }, nullptr}; }

Stats Measure(const FloatOperation& op, const Bound& claim, const std::vector<double>& inputs,
              const std::vector<double>& outputs, uint64_t count, uint32_t threads) {
  const int outs = OutputsPerInvocation(op.family);
  return ParallelStats(count, threads, [&](uint64_t begin, uint64_t end, Stats& stats) {
    auto exact = std::make_unique<Exact>();
    for (uint64_t i = begin; i < end; ++i) {
      exact->count = 1;
      std::fill(std::begin(exact->scale), std::end(exact->scale), 0.0);
      const Inputs in(&inputs[i * op.arity], op.arity);
      op.reference(in, *exact);
      for (int k = 0; k < exact->count; ++k) {
        Sample s;
        s.in = in;
        s.component = k;
        s.got = outputs[i * outs + k];
        s.exact = mpfr_get_d(exact->value[k].get(), MPFR_RNDN);
        s.ulps = UlpError(s.got, exact->value[k].get(), *op.format, exact->scale[k]);
        s.abs_error = (std::isfinite(s.got) && std::isfinite(s.exact)) ? std::fabs(s.got - s.exact)
                      : (s.got == s.exact || (std::isnan(s.got) && std::isnan(s.exact))) ? 0 : kInfinity;
        Record(stats, s, op.spec, claim, op.name);
      }
    }
  });
}

std::vector<double> InputsFor(const FloatOperation& op, const SuiteOptions& options, uint64_t& count) {
  std::mt19937_64 rng(options.seed ^ std::hash<std::string>()(op.name + op.format->name));
  std::vector<double> inputs;
  if (op.exhaustive && options.exhaustive_fp16) {
    for (uint64_t bits = 0; bits < 65536; ++bits) inputs.push_back(ValueOfBits(kHalf, bits));
  } else {
    if (op.arity == 1) {
      inputs = op.specials;
    } else if (op.arity == 2) {
      for (double a : op.specials) {
        for (double b : op.specials) inputs.insert(inputs.end(), {a, b});
      }
    } else if (op.arity == 3) {
      std::vector<double> thinned;
      for (size_t k = 0; k < op.specials.size(); k += std::max<uint32_t>(options.ternary_special_stride, 1)) {
        thinned.push_back(op.specials[k]);
      }
      for (double a : thinned) {
        for (double b : thinned) {
          for (double c : thinned) inputs.insert(inputs.end(), {a, b, c});
        }
      }
    }
    std::vector<double> one(op.arity);
    for (uint64_t i = 0; i < options.random_samples; ++i) {
      std::fill(one.begin(), one.end(), 0.0);
      op.random(rng, one);
      inputs.insert(inputs.end(), one.begin(), one.end());
    }
  }
  count = inputs.size() / op.arity;
  return inputs;
}

Row RunFloatOperation(Executor& executor, const FloatOperation& op, const SuiteOptions& options, bool check_claim) {
  const Bound claim = check_claim ? op.claim : SpecOnly();
  uint64_t count = 0;
  const std::vector<double> inputs = InputsFor(op, options, count);
  std::vector<double> outputs;
  std::string error;
  if (!Execute(executor, op, inputs, count, outputs, error)) {
    Row row = ToRow(Stats{}, op.name, op.format->name, op.unit, op.spec, claim);
    row.error = error;
    return row;
  }
  return ToRow(Measure(op, claim, inputs, outputs, count, options.threads), op.name, op.format->name, op.unit,
               op.spec, claim);
}

// ---- Conversions ----
enum class Kind { kF16, kF32, kF64, kI32, kU32, kI64, kU64 };
bool IsFloat(Kind k) { return k == Kind::kF16 || k == Kind::kF32 || k == Kind::kF64; }
const FloatFormat& FormatOf(Kind k) { return k == Kind::kF16 ? kHalf : k == Kind::kF32 ? kSingle : kDouble; }
const char* KindName(Kind k) {
  switch (k) {
    case Kind::kF16: return "fp16";
    case Kind::kF32: return "fp32";
    case Kind::kF64: return "fp64";
    case Kind::kI32: return "i32";
    case Kind::kU32: return "u32";
    case Kind::kI64: return "i64";
    case Kind::kU64: return "u64";
  }
  return "?";
}

struct Conversion {
  const char* name;
  uint32_t index;
  Kind from, to;
};
// The rows of shaders/ops_convert.def.
constexpr Conversion kConversions[] = {
    {"F16ToF32", 0, Kind::kF16, Kind::kF32},  {"F16ToF64", 1, Kind::kF16, Kind::kF64},
    {"F32ToF16", 2, Kind::kF32, Kind::kF16},  {"F32ToF64", 3, Kind::kF32, Kind::kF64},
    {"F64ToF16", 4, Kind::kF64, Kind::kF16},  {"F64ToF32", 5, Kind::kF64, Kind::kF32},
    {"F16ToI32", 6, Kind::kF16, Kind::kI32},  {"F16ToU32", 7, Kind::kF16, Kind::kU32},
    {"F32ToI32", 8, Kind::kF32, Kind::kI32},  {"F32ToU32", 9, Kind::kF32, Kind::kU32},
    {"F32ToI64", 10, Kind::kF32, Kind::kI64}, {"F32ToU64", 11, Kind::kF32, Kind::kU64},
    {"F64ToI32", 12, Kind::kF64, Kind::kI32}, {"F64ToU32", 13, Kind::kF64, Kind::kU32},
    {"F64ToI64", 14, Kind::kF64, Kind::kI64}, {"F64ToU64", 15, Kind::kF64, Kind::kU64},
    {"I32ToF16", 16, Kind::kI32, Kind::kF16}, {"U32ToF16", 17, Kind::kU32, Kind::kF16},
    {"I32ToF32", 18, Kind::kI32, Kind::kF32}, {"U32ToF32", 19, Kind::kU32, Kind::kF32},
    {"I64ToF32", 20, Kind::kI64, Kind::kF32}, {"U64ToF32", 21, Kind::kU64, Kind::kF32},
    {"I32ToF64", 22, Kind::kI32, Kind::kF64}, {"U32ToF64", 23, Kind::kU32, Kind::kF64},
    {"I64ToF64", 24, Kind::kI64, Kind::kF64}, {"U64ToF64", 25, Kind::kU64, Kind::kF64},
    {"I64ToF16", 26, Kind::kI64, Kind::kF16}, {"U64ToF16", 27, Kind::kU64, Kind::kF16},
};

// Raw operand bits of a source kind: floats as their bits, integers sign- or zero-extended.
std::vector<uint64_t> ConversionInputs(Kind from, Kind to, const SuiteOptions& options) {
  std::mt19937_64 rng(options.seed ^ (static_cast<uint64_t>(from) * 31 + static_cast<uint64_t>(to)));
  std::vector<uint64_t> raw;
  if (from == Kind::kF16) {
    for (uint64_t b = 0; b < 65536; ++b) raw.push_back(b);
    return raw;
  }
  if (IsFloat(from)) {
    const FloatFormat& f = FormatOf(from);
    for (double v : SpecialValues(f)) raw.push_back(BitsOf(f, v));
    // Integer targets: values around the limits and inside the range, with fractions.
    for (int e = 0; e <= 64; ++e) {
      for (double v : {std::ldexp(1.0, e), -std::ldexp(1.0, e)}) {
        const double r = RoundToFormat(f, v);
        for (double n : {r, NextUp(f, r), NextDown(f, r)}) raw.push_back(BitsOf(f, n));
      }
    }
    const uint64_t mask = f.width == 64 ? ~uint64_t{0} : (uint64_t{1} << f.width) - 1;
    for (uint64_t i = 0; i < options.random_samples; ++i) {
      if (i & 1) {
        raw.push_back(rng() & mask);
      } else {
        const double m = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 66));
        raw.push_back(BitsOf(f, RoundToFormat(f, m)));
      }
    }
    return raw;
  }
  const bool is_signed = from == Kind::kI32 || from == Kind::kI64;
  const int bits = (from == Kind::kI32 || from == Kind::kU32) ? 32 : 64;
  auto normalize = [&](uint64_t v) -> uint64_t {
    if (bits == 32) {
      return is_signed ? static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(v))) : (v & 0xffffffffu);
    }
    return v;
  };
  for (int e = 0; e < bits; ++e) {
    const uint64_t p = uint64_t{1} << e;
    for (uint64_t v : {p, p - 1, p + 1, ~p + 1, ~p, p + (p >> 1), p + (p >> 24) + 1}) raw.push_back(normalize(v));
  }
  raw.push_back(0);
  for (uint64_t i = 0; i < options.random_samples; ++i) raw.push_back(normalize(rng() >> (rng() % 64)));
  return raw;
}

Row RunConversion(Executor& executor, const Conversion& c, const SuiteOptions& options, bool check_claim) {
  std::vector<uint64_t> raw = ConversionInputs(c.from, c.to, options);
  std::vector<uint64_t> results(raw.size());
  const std::string type = std::string(KindName(c.from)) + "->" + KindName(c.to);
  const bool to_float = IsFloat(c.to);
  Bound claim = to_float ? Bound{"correctly rounded", [](const Sample& s) { return s.ulps <= 0.5; }, nullptr}
                         : Bound{"exact; saturating, NaN -> 0", [](const Sample& s) { return s.ulps == 0; }, nullptr};
  Bound spec = claim;
  spec.text = to_float ? "correctly rounded" : "exact (in range)";
  if (!check_claim) claim = SpecOnly();
  std::string error;
  if (!executor.Run("convert.comp", c.index, raw.size(), {Bytes(raw), Bytes(results)}, error)) {
    Row row = ToRow(Stats{}, c.name, type, "", spec, claim);
    row.error = error;
    return row;
  }
  const bool from_signed = c.from == Kind::kI32 || c.from == Kind::kI64;
  Stats stats = ParallelStats(raw.size(), options.threads, [&](uint64_t begin, uint64_t end, Stats& st) {
    Real exact;
    for (uint64_t i = begin; i < end; ++i) {
      double in_value;
      if (IsFloat(c.from)) {
        in_value = ValueOfBits(FormatOf(c.from), raw[i]);
        mpfr_set_d(exact.get(), in_value, MPFR_RNDN);
      } else if (from_signed) {
        mpfr_set_si(exact.get(), static_cast<long>(raw[i]), MPFR_RNDN);
        in_value = static_cast<double>(static_cast<int64_t>(raw[i]));
      } else {
        mpfr_set_ui(exact.get(), static_cast<unsigned long>(raw[i]), MPFR_RNDN);
        in_value = static_cast<double>(raw[i]);
      }
      Sample s;
      s.in = Inputs(&in_value, 1);
      bool in_range = true;
      if (to_float) {
        s.got = ValueOfBits(FormatOf(c.to), results[i]);
        s.exact = mpfr_get_d(exact.get(), MPFR_RNDN);
        s.ulps = UlpError(s.got, exact.get(), FormatOf(c.to), 0);
        in_range = IsFloat(c.from) ? std::isfinite(in_value) : true;
      } else {
        // vksim's rule (simt/scalar_semantics.h): truncate, NaN -> 0, saturate at the limits.
        const bool is_signed = c.to == Kind::kI32 || c.to == Kind::kI64;
        const int bits = (c.to == Kind::kI32 || c.to == Kind::kU32) ? 32 : 64;
        const __int128 lo = is_signed ? -(static_cast<__int128>(1) << (bits - 1)) : 0;
        const __int128 hi = (static_cast<__int128>(1) << (bits - (is_signed ? 1 : 0))) - 1;
        __int128 expected = 0;
        if (!std::isnan(in_value)) {
          const double t = std::trunc(in_value);
          in_range = t >= static_cast<double>(lo) && t <= static_cast<double>(hi);
          if (t <= static_cast<double>(lo)) expected = lo;
          else if (t >= static_cast<double>(hi)) expected = hi;
          else expected = static_cast<__int128>(t);
        } else {
          in_range = false;
        }
        __int128 got;
        if (bits == 32) got = is_signed ? static_cast<__int128>(static_cast<int32_t>(results[i])) : static_cast<__int128>(static_cast<uint32_t>(results[i]));
        else got = is_signed ? static_cast<__int128>(static_cast<int64_t>(results[i])) : static_cast<__int128>(results[i]);
        s.got = static_cast<double>(got);
        s.exact = static_cast<double>(expected);
        s.ulps = static_cast<double>(got > expected ? got - expected : expected - got);
      }
      spec.covers = [in_range](const Sample&) { return in_range; };
      Record(st, s, spec, claim, c.name);
    }
  });
  return ToRow(stats, c.name, type, to_float ? "ULP" : "integer steps", spec, claim);
}

// ---- Packing (rows of shaders/ops_pack.def) ----
Row RunPack(Executor& executor, uint32_t index, const std::string& name, const SuiteOptions& options,
            bool check_claim) {
  std::mt19937_64 rng(options.seed + index);
  const uint64_t n = options.random_samples + 64;
  std::vector<float> floats(n * 4);
  std::vector<uint32_t> words(n), packed(n);
  std::vector<float> unpacked(n * 4);
  const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f, 1e-3f, 1.0f / 254, 1.0f / 255, 0.5f / 127,
                            65504.0f, 65520.0f, 1e-8f, 6.1e-5f};
  for (uint64_t i = 0; i < n * 4; ++i) {
    floats[i] = i < std::size(specials) * 4 ? specials[(i / 4 + i) % std::size(specials)]
                                            : static_cast<float>(std::uniform_real_distribution<double>(-1.25, 1.25)(rng));
  }
  for (uint64_t i = 0; i < n; ++i) words[i] = static_cast<uint32_t>(rng());
  std::string error;
  const bool is_pack = index <= 4;
  Bound claim{"correctly rounded", [](const Sample& s) { return s.ulps <= 0.5; }, nullptr};
  Bound spec{index == 4 || index == 9 ? "correctly rounded" : is_pack ? "round(clamp(c) * scale)" : "derived: 2.5 ULP (division)",
             [index](const Sample& s) { return s.ulps <= ((index >= 5 && index <= 8) ? 2.5 : 0.5); }, nullptr};
  if (!check_claim) claim = SpecOnly();
  if (!executor.Run("pack.comp", index, n, {Bytes(floats), Bytes(words), Bytes(packed), Bytes(unpacked)}, error)) {
    Row row = ToRow(Stats{}, name, "fp32", "", spec, claim);
    row.error = error;
    return row;
  }
  const int count = (index == 0 || index == 1 || index == 5 || index == 6) ? 4 : 2;
  const int bits = 32 / count;
  const bool snorm = index == 0 || index == 2 || index == 5 || index == 7;
  const bool half = index == 4 || index == 9;
  const double scale = snorm ? (1 << (bits - 1)) - 1 : (1 << bits) - 1;
  Stats stats = ParallelStats(n, options.threads, [&](uint64_t begin, uint64_t end, Stats& st) {
    Real exact;
    for (uint64_t i = begin; i < end; ++i) {
      for (int k = 0; k < count; ++k) {
        double input[1];
        Sample s;
        s.component = k;
        const uint32_t field = (is_pack ? packed[i] : words[i]) >> (k * bits) & ((bits == 32 ? 0 : (1u << bits)) - 1);
        if (is_pack) {
          input[0] = floats[i * 4 + k];
          if (half) {
            s.got = ValueOfBits(kHalf, field);
            mpfr_set_d(exact.get(), input[0], MPFR_RNDN);
            s.exact = input[0];
            s.ulps = UlpError(s.got, exact.get(), kHalf);
          } else {
            // Integer steps from the exact clamp(c) * scale; the spec rounds to nearest.
            const double c = snorm ? std::clamp(input[0], -1.0, 1.0) : std::clamp(input[0], 0.0, 1.0);
            s.exact = c * scale;
            s.got = snorm ? static_cast<double>(static_cast<int32_t>(field << (32 - bits)) >> (32 - bits)) : field;
            s.ulps = std::fabs(s.got - s.exact);
          }
        } else {
          input[0] = field;
          s.got = unpacked[i * 4 + k];
          if (half) {
            s.exact = ValueOfBits(kHalf, field);
            mpfr_set_d(exact.get(), s.exact, MPFR_RNDN);
          } else {
            const double v = snorm ? static_cast<double>(static_cast<int32_t>(field << (32 - bits)) >> (32 - bits)) : field;
            mpfr_set_d(exact.get(), v, MPFR_RNDN);
            mpfr_div_d(exact.get(), exact.get(), scale, MPFR_RNDN);
            if (mpfr_cmp_si(exact.get(), -1) < 0) mpfr_set_si(exact.get(), -1, MPFR_RNDN);
            s.exact = mpfr_get_d(exact.get(), MPFR_RNDN);
          }
          s.ulps = UlpError(s.got, exact.get(), kSingle);
        }
        s.in = Inputs(input, 1);
        Record(st, s, spec, claim, name);
      }
    }
  });
  return ToRow(stats, name, "fp32", (is_pack && !half) ? "integer steps" : "ULP", spec, claim);
}

constexpr const char* kPackNames[] = {"PackSnorm4x8",   "PackUnorm4x8",   "PackSnorm2x16",   "PackUnorm2x16",
                                      "PackHalf2x16",   "UnpackSnorm4x8", "UnpackUnorm4x8",  "UnpackSnorm2x16",
                                      "UnpackUnorm2x16", "UnpackHalf2x16"};

bool Selected(const SuiteOptions& options, const std::string& name) {
  return options.only.empty() || name.find(options.only) != std::string::npos;
}

std::string Number(double x) {
  if (std::isinf(x)) return "inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

}  // namespace

const char* ModeName(simt::Precision precision) {
  return precision == simt::Precision::kFast ? "fast" : "precise";
}

// Each operation runs in every mode before the next, so the table shows a row's modes together.
std::vector<Row> RunSuite(const SuiteOptions& options) {
  Executor executor(options);
  struct Pass {
    simt::Precision precision;
    std::string label;
    bool check_claim;
  };
  std::vector<Pass> passes;
  if (!options.replay_dir.empty() || !options.dump_dir.empty()) {
    passes.push_back({simt::Precision::kPrecise, options.replay_label, false});
  } else {
    for (simt::Precision p : options.modes) passes.push_back({p, ModeName(p), p == simt::Precision::kPrecise});
  }
  std::vector<Row> rows;
  auto add = [&](const Pass& pass, Row row) {
    row.mode = pass.label;
    rows.push_back(std::move(row));
  };
  for (const FloatOperation& op : FloatOperations()) {
    if (!Selected(options, op.name)) continue;
    for (const Pass& pass : passes) {
      executor.SetPrecision(pass.precision);
      add(pass, RunFloatOperation(executor, op, options, pass.check_claim));
    }
  }
  for (const Conversion& c : kConversions) {
    if (!Selected(options, c.name)) continue;
    for (const Pass& pass : passes) {
      executor.SetPrecision(pass.precision);
      add(pass, RunConversion(executor, c, options, pass.check_claim));
    }
  }
  for (uint32_t i = 0; i < std::size(kPackNames); ++i) {
    if (!Selected(options, kPackNames[i])) continue;
    for (const Pass& pass : passes) {
      executor.SetPrecision(pass.precision);
      add(pass, RunPack(executor, i, kPackNames[i], options, pass.check_claim));
    }
  }
  return rows;
}

std::vector<std::string> ExhaustiveFp32Operations() {
  return {"Sqrt", "InverseSqrt", "Exp", "Exp2", "Log", "Log2", "Sin", "Cos", "Tan", "Asin", "Acos", "Atan",
          "Sinh", "Cosh", "Tanh", "Asinh", "Acosh", "Atanh", "Fract", "Radians", "Degrees"};
}

// Runs in the first of options.modes; the claim is checked in precise mode only.
Row RunExhaustiveFp32(const SuiteOptions& options, const std::string& operation, uint64_t stride) {
  Executor executor(options);
  const simt::Precision mode = options.modes.empty() ? simt::Precision::kPrecise : options.modes.front();
  executor.SetPrecision(mode);
  for (const FloatOperation& op : FloatOperations()) {
    if (op.name != operation || op.format != &kSingle || op.family != Family::kUnary) continue;
    const Bound claim = mode == simt::Precision::kPrecise ? op.claim : SpecOnly();
    Stats total;
    stride = std::max<uint64_t>(stride, 1);
    const uint64_t chunk = uint64_t{1} << 22;
    for (uint64_t start = 0; start < (uint64_t{1} << 32); start += chunk * stride) {
      std::vector<double> inputs;
      for (uint64_t k = 0; k < chunk && start + k * stride < (uint64_t{1} << 32); ++k) {
        inputs.push_back(ValueOfBits(kSingle, start + k * stride));
      }
      std::vector<double> outputs;
      std::string error;
      if (!Execute(executor, op, inputs, inputs.size(), outputs, error)) {
        Row row = ToRow(total, op.name, "fp32", op.unit, op.spec, claim);
        row.error = error;
        return row;
      }
      total.Merge(Measure(op, claim, inputs, outputs, inputs.size(), options.threads));
    }
    Row row = ToRow(total, op.name, "fp32", op.unit, op.spec, claim);
    row.mode = ModeName(mode);
    return row;
  }
  Row row;
  row.operation = operation;
  row.error = "no fp32 unary operation of that name";
  return row;
}

// Bounds such as "3 + 2|x| ULP" contain the table's separator.
std::string Cell(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

std::string MarkdownTable(const std::vector<Row>& rows) {
  std::string text =
      "| operation | type | mode | samples | max error | mean error | unit | spec bound | within spec | vksim bound | within vksim bound |\n"
      "|---|---|---|---:|---:|---:|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      text += "| " + r.operation + " | " + r.type + " | " + r.mode + " | - | - | - | - | " + Cell(r.spec_bound) +
              " | **error** | " + Cell(r.claim_bound) + " | **error: " + Cell(r.error.substr(0, 80)) + "** |\n";
      continue;
    }
    const std::string spec = r.spec_violations == 0 ? "yes" : "**no** (" + std::to_string(r.spec_violations) + ")";
    std::string claim = r.claim_violations == 0 ? "yes" : "**no** (" + std::to_string(r.claim_violations) + ")";
    if (r.claim_violations != 0 && !r.known_issue.empty()) claim += ", " + r.known_issue;
    text += "| " + r.operation + " | " + r.type + " | " + r.mode + " | " + std::to_string(r.samples) + " | " +
            Number(r.max_error) + " | " + Number(r.mean_error) + " | " + Cell(r.unit) + " | " + Cell(r.spec_bound) + " | " +
            spec + " | " + Cell(r.claim_bound) + " | " + claim + " |\n";
  }
  return text;
}

}  // namespace vksim::accuracy
