// Checks that the driver rejects invalid SPIR-V in vkCreateShaderModule: each corrupt module must
// fail with a negative VkResult and make the driver print a diagnostic whose line begins with
// the expected prefix ("vksim:" by default) on stderr. Corruptions, derived from a valid module
// given on the command line: a bad magic number, an unknown version, a module truncated in the
// middle of an instruction, and an instruction that uses an id beyond the module's bound. The
// unmodified module must be accepted, so the test cannot pass by rejecting everything.
//
// stderr is captured by pointing file descriptor 2 at a temporary file around each call: the
// driver lives in this process, so whatever it prints lands there.
//
//   invalid_module <valid.spv> [expected-prefix]
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kHeaderWords = 5;
constexpr uint32_t kOpIAdd = 128;
constexpr uint32_t kOpLoad = 61;

struct Case {
  std::string name;
  std::vector<uint32_t> words;
  bool valid;
};

struct Attempt {
  VkResult result;
  std::string diagnostics;  // what the driver wrote to stderr during the call
};

// Points file descriptor 2 at a temporary file for its lifetime and restores it on the way out,
// even if the call in between throws.
class StderrCapture {
 public:
  StderrCapture() {
    Flush();
    file_ = std::tmpfile();
    saved_ = dup(STDERR_FILENO);
    if (file_ == nullptr || saved_ < 0) throw samples::SampleError("cannot capture stderr");
    dup2(fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() {
    Flush();
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    std::fclose(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  std::string Text() {
    Flush();
    std::string text;
    std::rewind(file_);
    char chunk[4096];
    size_t got = 0;
    while ((got = std::fread(chunk, 1, sizeof(chunk), file_)) > 0) text.append(chunk, got);
    return text;
  }

 private:
  static void Flush() {
    std::fflush(stderr);
    std::cerr.flush();
    std::clog.flush();
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

Attempt CreateModule(VkDevice device, const std::vector<uint32_t>& words) {
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = words.size() * sizeof(uint32_t);
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  Attempt attempt{};
  {
    StderrCapture capture;
    attempt.result = vkCreateShaderModule(device, &info, nullptr, &module);
    attempt.diagnostics = capture.Text();
  }
  if (attempt.result == VK_SUCCESS) vkDestroyShaderModule(device, module, nullptr);
  return attempt;
}

// Offsets of the instructions after the header (each starts with wordcount << 16 | opcode).
std::vector<size_t> InstructionOffsets(const std::vector<uint32_t>& words) {
  std::vector<size_t> offsets;
  for (size_t at = kHeaderWords; at < words.size();) {
    const uint32_t count = words[at] >> 16;
    if (count == 0) break;
    offsets.push_back(at);
    at += count;
  }
  return offsets;
}

std::vector<Case> MakeCases(const std::vector<uint32_t>& valid) {
  std::vector<Case> cases;
  cases.push_back({"unmodified module", valid, true});

  std::vector<uint32_t> bad_magic = valid;
  bad_magic[0] = 0xdeadbeefu;  // (the byte-swapped magic is legal: it marks the other endianness)
  cases.push_back({"bad magic number", bad_magic, false});

  std::vector<uint32_t> bad_version = valid;
  bad_version[1] = 0x00630000u;  // SPIR-V 99.0
  cases.push_back({"unknown SPIR-V version", bad_version, false});

  // Cut one word into an instruction of several words about halfway through the module, so the
  // last instruction claims more words than remain.
  const std::vector<size_t> offsets = InstructionOffsets(valid);
  for (size_t k = offsets.size() / 2; k < offsets.size(); ++k) {
    if ((valid[offsets[k]] >> 16) >= 3) {
      cases.push_back({"truncated inside an instruction",
                       std::vector<uint32_t>(valid.begin(), valid.begin() + offsets[k] + 1),
                       false});
      break;
    }
  }

  // Make an OpIAdd (vecadd's addition) or else an OpLoad read an id past the bound.
  const uint32_t bound = valid[3];
  for (const uint32_t opcode : {kOpIAdd, kOpLoad}) {
    bool done = false;
    for (const size_t at : offsets) {
      if ((valid[at] & 0xffffu) == opcode && (valid[at] >> 16) >= 4) {
        std::vector<uint32_t> bad_id = valid;
        bad_id[at + 3] = bound + 7;  // first operand after result type and result id
        cases.push_back({"operand id beyond the bound", bad_id, false});
        done = true;
        break;
      }
    }
    if (done) break;
  }
  return cases;
}

bool HasLineStartingWith(const std::string& text, const std::string& prefix) {
  size_t line_start = 0;
  while (line_start < text.size()) {
    if (text.compare(line_start, prefix.size(), prefix) == 0) return true;
    const size_t newline = text.find('\n', line_start);
    if (newline == std::string::npos) break;
    line_start = newline + 1;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <valid.spv> [expected-prefix]\n", argv[0]);
    return 2;
  }
  const std::string prefix = argc > 2 ? argv[2] : "vksim:";
  char* no_args[] = {argv[0], nullptr};
  return samples::RunSample(
      1, no_args, "invalid_module", [&](samples::Context& context, const samples::Options&) {
        const std::vector<Case> cases = MakeCases(samples::ReadSpirv(argv[1]));
        samples::Outcome outcome;
        outcome.setup_ms = context.SinceStartMs();
        const samples::Stopwatch clock;
        uint32_t failures = 0;
        if (cases.size() < 5) {
          std::printf("FAIL: could only build %zu of 5 cases from %s\n", cases.size(), argv[1]);
          ++failures;
        }
        for (const Case& test : cases) {
          const Attempt attempt = CreateModule(context.device(), test.words);
          bool ok = false;
          if (test.valid) {
            ok = attempt.result == VK_SUCCESS;
          } else {
            ok = attempt.result < 0 && HasLineStartingWith(attempt.diagnostics, prefix);
          }
          std::printf("%s: %s -> %s\n", ok ? "ok  " : "FAIL", test.name.c_str(),
                      samples::ResultName(attempt.result));
          if (!attempt.diagnostics.empty()) {
            std::printf("      stderr: %s", attempt.diagnostics.c_str());
            if (attempt.diagnostics.back() != '\n') std::printf("\n");
          } else if (!test.valid) {
            std::printf("      stderr: (nothing; expected a line starting with \"%s\")\n",
                        prefix.c_str());
          }
          failures += ok ? 0u : 1u;
        }
        outcome.dispatch_ms = clock.ElapsedMs();
        outcome.correct = failures == 0;
        return outcome;
      });
}
