// A valid module from a compiler newer than the packaged SPIRV-Tools must not be refused for
// its debug-only words, while an invalid one dressed the same way still is (issue 10, item 3:
// a Slang module failed with "word 6: Invalid source language operand: 11"). An ordinary
// program, through the system loader, takes newer_compiler.comp compiled by glslang with -g
// (OpSource) and with -gV (NonSemantic.Shader.DebugInfo.100 instructions), and patches words
// as newer compilers write them:
//   - OpSource language 11 (SourceLanguageSlang, unknown to Debian 12's SPIRV-Tools);
//   - a DebugInfo instruction number the packaged grammar does not have;
// each, and both unmodified modules, must create a shader module and a pipeline that computes
// out[i] = 3 * in[i] + i (the -gV one also checks that the interpreter skips non-semantic
// instructions wherever they stand: spirv-opt leaves a DebugNoScope after a terminator); and
//   - the Slang OpSource plus an operand id beyond the bound in a semantic instruction,
//   - the Slang OpSource plus a truncated semantic instruction,
// must still fail vkCreateShaderModule with a failing VkResult (the driver's message then names
// the id or the truncation, not the source language). The validation layer is not enabled: it
// runs the same old validator on the modules.
//
//   newer_compiler_module <newer_compiler-g.spv> <newer_compiler-gV.spv>
#include <cstring>
#include <string>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kHeaderWords = 5;
constexpr uint32_t kOpSource = 3;
constexpr uint32_t kOpExtInstImport = 11;
constexpr uint32_t kOpExtInst = 12;
constexpr uint32_t kOpIMul = 132;
constexpr uint32_t kSourceLanguageSlang = 11;
constexpr uint32_t kCount = 1000;

struct Instruction {
  size_t at;
  uint32_t opcode, count;
};

std::vector<Instruction> Instructions(const std::vector<uint32_t>& words) {
  std::vector<Instruction> list;
  for (size_t at = kHeaderWords; at < words.size();) {
    const uint32_t count = words[at] >> 16;
    if (count == 0) break;
    list.push_back({at, words[at] & 0xffffu, count});
    at += count;
  }
  return list;
}

std::vector<uint32_t> WithSlangSource(std::vector<uint32_t> words) {
  for (const Instruction& inst : Instructions(words)) {
    if (inst.opcode == kOpSource) words[inst.at + 1] = kSourceLanguageSlang;
  }
  return words;
}

// The first OpExtInst of the NonSemantic.Shader.DebugInfo.100 set gets instruction number 900.
std::vector<uint32_t> WithUnknownDebugInstruction(std::vector<uint32_t> words, bool* found) {
  uint32_t set = 0;
  *found = false;
  for (const Instruction& inst : Instructions(words)) {
    if (inst.opcode == kOpExtInstImport) {
      const char* name = reinterpret_cast<const char*>(&words[inst.at + 2]);
      if (std::strncmp(name, "NonSemantic.Shader.DebugInfo.100", 32) == 0) set = words[inst.at + 1];
    }
    if (inst.opcode == kOpExtInst && set != 0 && words[inst.at + 3] == set) {
      words[inst.at + 4] = 900;
      *found = true;
      break;
    }
  }
  return words;
}

VkResult CreateModule(VkDevice device, const std::vector<uint32_t>& words) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = words.size() * sizeof(uint32_t);
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  const VkResult result = vkCreateShaderModule(device, &info, nullptr, &module);
  if (result == VK_SUCCESS) vkDestroyShaderModule(device, module, nullptr);
  return result;
}

// Builds a pipeline from `words` and checks what it computes; false on a wrong result.
bool Computes(samples::Context& context, const std::vector<uint32_t>& words) {
  const std::vector<VkDescriptorType> bindings(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const samples::ComputePipeline pipeline = context.CreateComputePipeline(words, bindings, 0);
  const samples::HostBuffer in =
      context.CreateHostBuffer(kCount * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer out =
      context.CreateHostBuffer(kCount * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindBuffers(pipeline, bindings, {&in, &out});
  auto* values = static_cast<uint32_t*>(in.mapped);
  samples::FillHashed(values, kCount, 7, 0xffffu);
  context.FlushToDevice(in);
  context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, nullptr, (kCount + 63) / 64);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(out);
  samples::MismatchReport report("results");
  const auto* results = static_cast<const uint32_t*>(out.mapped);
  for (uint32_t i = 0; i < kCount; ++i) report.Expect(i, results[i], 3 * values[i] + i);
  return report.Summarize(kCount);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <newer_compiler-g.spv> <newer_compiler-gV.spv>\n", argv[0]);
    return 2;
  }
  char* no_args[] = {argv[0], nullptr};
  return samples::RunSample(
      1, no_args, "newer_compiler_module", [&](samples::Context& context, const samples::Options&) {
        const std::vector<uint32_t> original = samples::ReadSpirv(argv[1]);
        const std::vector<uint32_t> debug_info = samples::ReadSpirv(argv[2]);
        samples::Outcome outcome;
        outcome.setup_ms = context.SinceStartMs();
        const samples::Stopwatch clock;
        uint32_t failures = 0;
        auto check = [&](bool ok, const std::string& what) {
          std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
          failures += ok ? 0u : 1u;
        };

        const std::vector<uint32_t> slang = WithSlangSource(original);
        check(slang != original, "the module has an OpSource to patch");
        bool found = false;
        const std::vector<uint32_t> unknown_debug = WithUnknownDebugInstruction(debug_info, &found);
        check(found, "the module has NonSemantic.Shader.DebugInfo.100 instructions to patch");
        for (const auto& [name, words] :
             {std::pair{"unmodified -g module", original},
              std::pair{"unmodified -gV module", debug_info},
              std::pair{"OpSource language 11", slang},
              std::pair{"unknown DebugInfo instruction", unknown_debug}}) {
          const VkResult r = CreateModule(context.device(), words);
          check(r == VK_SUCCESS, std::string(name) + ": vkCreateShaderModule -> " +
                                     samples::ResultName(r));
          if (r == VK_SUCCESS) check(Computes(context, words), std::string(name) + ": computes");
        }

        // Invalid modules with the same dress: the multiplication reads an id past the bound;
        // a semantic instruction cut short.
        std::vector<uint32_t> bad_id = slang;
        std::vector<uint32_t> truncated;
        for (const Instruction& inst : Instructions(slang)) {
          if (inst.opcode == kOpIMul) {
            bad_id[inst.at + 3] = slang[3] + 7;
            truncated.assign(slang.begin(), slang.begin() + static_cast<long>(inst.at) + 2);
          }
        }
        check(bad_id != slang, "the module has an OpIMul to break");
        for (const auto& [name, words] : {std::pair{"Slang OpSource + id beyond the bound", bad_id},
                                          std::pair{"Slang OpSource + truncated OpIMul", truncated}}) {
          const VkResult r = CreateModule(context.device(), words);
          check(r < 0, std::string(name) + ": vkCreateShaderModule -> " + samples::ResultName(r));
        }
        outcome.dispatch_ms = clock.ElapsedMs();
        outcome.correct = failures == 0;
        return outcome;
      });
}
