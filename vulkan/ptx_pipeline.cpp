// PTX shader modules in the ICD (ptx_pipeline.h): pipeline creation maps the Vulkan interface
// onto the kernel's parameters once; a dispatch fills the parameters from the bound set 0 and
// the push constants and runs the kernel on the PTX executor.
#include "vulkan/ptx_pipeline.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>

#include "spirv_to_ptx/translate.h"
#include "vulkan/capture.h"
#include "vulkan/commands.h"
#include "vulkan/debug.h"
#include "vulkan/descriptor.h"
#include "vulkan/device.h"
#include "vulkan/physical_device.h"
#include "vulkan/pipeline.h"
#include "vulkan/shader_module.h"

namespace vksim::icd {

namespace {

// Whether the module declares `capability`. Capabilities come first (the logical layout:
// OpCapability, OpExtension, OpExtInstImport, then OpMemoryModel), so the scan stops there.
bool DeclaresCapability(const std::vector<uint32_t>& words, uint32_t capability) {
  constexpr uint32_t kOpCapability = 17, kOpExtension = 10, kOpExtInstImport = 11, kHeaderWords = 5;
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = words[i] >> 16, opcode = words[i] & 0xffffu;
    if (count == 0) return false;
    if (opcode == kOpCapability && count >= 2 && i + 1 < words.size() && words[i + 1] == capability) return true;
    if (opcode != kOpCapability && opcode != kOpExtension && opcode != kOpExtInstImport) return false;
    i += count;
  }
  return false;
}

bool IsImageOrSamplerDescriptor(VkDescriptorType type) {
  return type == VK_DESCRIPTOR_TYPE_SAMPLER || type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER ||
         type == VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE || type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE ||
         type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER || type == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
}

}  // namespace

bool IsPtxText(const void* code, size_t bytes) {
  constexpr uint32_t kSpirvMagic = 0x07230203u;
  if (code == nullptr || bytes < 8) return false;
  uint32_t first = 0;
  std::memcpy(&first, code, 4);
  if (first == kSpirvMagic) return false;
  const auto* text = static_cast<const unsigned char*>(code);
  size_t length = bytes;
  while (length > 0 && text[length - 1] == 0) --length;  // padding to a multiple of 4
  for (size_t i = 0; i < length; ++i) {
    const unsigned char c = text[i];
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t') return false;
    if (c >= 0x7f) return false;
  }
  return std::string_view(reinterpret_cast<const char*>(text), length).find(".entry") !=
         std::string_view::npos;
}

VkResult CreatePtxComputePipeline(Device* device, const ShaderModule& module,
                                  const VkComputePipelineCreateInfo& info,
                                  const VkAllocationCallbacks* allocator, VkPipeline* out) {
  *out = VK_NULL_HANDLE;
  const VkPipelineShaderStageCreateInfo& stage = info.stage;
  const std::string entry = stage.pName;
  const std::string name = module.name() + ":" + entry;
  const auto fail = [&](MessageKind kind, const std::string& why) {
    Report(device, kind, "vkCreateComputePipelines: cannot build PTX kernel " + name + ": " + why,
           ObjectOf(VK_OBJECT_TYPE_SHADER_MODULE, stage.module));
    return VK_ERROR_UNKNOWN;
  };
  const auto* bytes = reinterpret_cast<const char*>(module.words().data());
  size_t length = module.words().size() * 4;
  while (length > 0 && bytes[length - 1] == 0) --length;
  const std::string_view text(bytes, length);

  ptx_exec::PtxProgramOptions options;
  options.warp_width = simt::DefaultMachineConfig().warp_width;
  options.name = module.name();
  // The CTA shape: specialization constants 0..2, else .reqntid (BuildPtxProgram reads it when
  // block_size is left at 0), else 1x1x1.
  uint32_t shape[3] = {0, 0, 0};
  bool specialized = false;
  if (const VkSpecializationInfo* spec = stage.pSpecializationInfo) {
    for (uint32_t i = 0; i < spec->mapEntryCount; ++i) {
      const VkSpecializationMapEntry& e = spec->pMapEntries[i];
      if (e.constantID > 2) {
        return fail(MessageKind::kPipelineBuild,
                    "specialization constant " + std::to_string(e.constantID) +
                        ": a PTX kernel takes only 0, 1, 2 (its CTA shape)");
      }
      if (e.size != 4) return fail(MessageKind::kPipelineBuild, "CTA-shape constants are 32-bit");
      std::memcpy(&shape[e.constantID], static_cast<const std::byte*>(spec->pData) + e.offset, 4);
      specialized = true;
    }
  }
  if (specialized) {
    options.block_size = simt::Dim3{shape[0] == 0 ? 1 : shape[0], shape[1] == 0 ? 1 : shape[1],
                                    shape[2] == 0 ? 1 : shape[2]};
  } else {
    options.block_size = simt::Dim3{0, 0, 0};  // from .reqntid, else 1x1x1
  }
  ptx_exec::PtxBuildResult built = ptx_exec::BuildPtxProgram(text, entry, options);
  if (built.program == nullptr) return fail(MessageKind::kPipelineBuild, built.error);
  const ptx_exec::PtxProgramInfo& program = ptx_exec::GetPtxProgramInfo(*built.program);
  const VkPhysicalDeviceLimits& limits = device->physical_device()->properties().limits;
  const simt::Dim3& size = program.block_size;
  if (size.x > limits.maxComputeWorkGroupSize[0] || size.y > limits.maxComputeWorkGroupSize[1] ||
      size.z > limits.maxComputeWorkGroupSize[2] ||
      size.Volume() > limits.maxComputeWorkGroupInvocations ||
      program.shared_bytes > limits.maxComputeSharedMemorySize) {
    return fail(MessageKind::kLayoutMismatch, "its CTA shape or shared memory exceeds the device limits");
  }

  auto ptx = std::make_shared<PtxPipelineProgram>();
  ptx->program = built.program;
  ptx->ptx_text = std::string(text);
  const auto* layout = FromHandle<PipelineLayout>(info.layout);
  const DescriptorSetLayoutInfo* set0 =
      layout != nullptr && !layout->sets().empty() ? layout->sets()[0].get() : nullptr;
  uint32_t push_offset = 0;
  for (size_t i = 0; i < program.parameters.size(); ++i) {
    const ptx_exec::PtxParameterInfo& parameter = program.parameters[i];
    PtxPipelineProgram::Parameter mapped;
    mapped.bytes = parameter.bytes;
    mapped.kind = PtxPipelineProgram::Parameter::Kind::kPushConstants;
    const DescriptorBinding* binding =
        set0 != nullptr ? set0->Find(static_cast<uint32_t>(i)) : nullptr;
    if (parameter.is_pointer_sized && binding != nullptr &&
        IsBufferDescriptor(binding->type)) {
      mapped.kind = PtxPipelineProgram::Parameter::Kind::kBuffer;
      mapped.binding = static_cast<uint32_t>(i);
    } else if (parameter.is_pointer_sized && binding != nullptr && IsImageOrSamplerDescriptor(binding->type)) {
      // A texture, surface or sampler object parameter (tex, suld, sust ...).
      mapped.kind = binding->type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER ? PtxPipelineProgram::Parameter::Kind::kTexture
                    : binding->type == VK_DESCRIPTOR_TYPE_SAMPLER              ? PtxPipelineProgram::Parameter::Kind::kSampler
                                                                               : PtxPipelineProgram::Parameter::Kind::kImage;
      mapped.binding = static_cast<uint32_t>(i);
      ptx->writes_images = ptx->writes_images || binding->type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE ||
                           binding->type == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    } else {
      const uint32_t alignment = parameter.bytes >= 8 ? 8 : parameter.bytes >= 4 ? 4 : parameter.bytes;
      push_offset = alignment <= 1 ? push_offset : (push_offset + alignment - 1) / alignment * alignment;
      mapped.push_offset = push_offset;
      push_offset += parameter.bytes;
      if (layout == nullptr || push_offset > layout->push_constant_bytes()) {
        return fail(MessageKind::kLayoutMismatch,
                    "parameter " + parameter.name + " is read from push-constant bytes " +
                        std::to_string(mapped.push_offset) + ".." + std::to_string(push_offset) +
                        " (set 0 has no buffer binding " + std::to_string(i) +
                        "), but the layout's compute push-constant ranges cover " +
                        std::to_string(layout != nullptr ? layout->push_constant_bytes() : 0));
      }
    }
    ptx->parameters.push_back(mapped);
  }
  return CreateObject<Pipeline>(allocator, out, std::move(ptx), name);
}

ExecutorMode ExecutorModeFromEnvironment() {
  static const ExecutorMode mode = [] {
    const char* value = std::getenv("VKSIM_EXECUTOR");
    if (value == nullptr || *value == '\0' || std::string_view(value) == "spirv") return ExecutorMode::kSpirv;
    if (std::string_view(value) == "ptx") return ExecutorMode::kPtx;
    if (std::string_view(value) == "both") return ExecutorMode::kBoth;
    std::fprintf(stderr, "vksim: ignoring VKSIM_EXECUTOR=%s (use spirv, ptx or both)\n", value);
    return ExecutorMode::kSpirv;
  }();
  return mode;
}

std::shared_ptr<const PtxPipelineProgram> CreateTranslatedPtxProgram(
    Device* device, const ShaderModule& module, const VkComputePipelineCreateInfo& info,
    uint32_t warp_width, ExecutorMode mode) {
  const VkPipelineShaderStageCreateInfo& stage = info.stage;
  const std::string name = module.name() + ":" + stage.pName;
  const auto fail = [&](const std::string& why) -> std::shared_ptr<const PtxPipelineProgram> {
    Report(device, MessageKind::kPipelineBuild,
           "vkCreateComputePipelines: VKSIM_EXECUTOR=" + std::string(mode == ExecutorMode::kBoth ? "both" : "ptx") +
               ": cannot run " + name + " on the PTX path: " + why,
           ObjectOf(VK_OBJECT_TYPE_SHADER_MODULE, stage.module));
    return nullptr;
  };
  std::vector<spirv_to_ptx::SpecializationValue> constants;
  if (const VkSpecializationInfo* spec = stage.pSpecializationInfo) {
    const auto* data = static_cast<const std::byte*>(spec->pData);
    for (uint32_t i = 0; i < spec->mapEntryCount; ++i) {
      const VkSpecializationMapEntry& e = spec->pMapEntries[i];
      constants.push_back({e.constantID, std::vector<std::byte>(data + e.offset, data + e.offset + e.size)});
    }
  }
  spirv_to_ptx::TranslateOptions translate_options;
  translate_options.warp_width = warp_width;
  const spirv_to_ptx::Translation translated =
      spirv_to_ptx::TranslateCompute(module.words(), stage.pName, constants, translate_options);
  if (translated.ptx.empty()) return fail("the translator refuses it: " + translated.error);
  // VKSIM_PTX_DUMP_DIR: every translated kernel is also written there (for ptxas, a real GPU).
  if (const char* dump = std::getenv("VKSIM_PTX_DUMP_DIR"); dump != nullptr && *dump != '\0') {
    char file[64];
    std::snprintf(file, sizeof(file), "/%016llx_", static_cast<unsigned long long>(module.hash()));
    std::ofstream(std::string(dump) + file + translated.kernel_name + ".ptx") << translated.ptx;
  }
  ptx_exec::PtxProgramOptions options;
  options.warp_width = warp_width;
  options.name = module.name();
  options.block_size = simt::Dim3{translated.block_size[0], translated.block_size[1], translated.block_size[2]};
  ptx_exec::PtxBuildResult built = ptx_exec::BuildPtxProgram(translated.ptx, translated.kernel_name, options);
  if (built.program == nullptr) return fail("the PTX executor refuses its translation: " + built.error);
  auto ptx = std::make_shared<PtxPipelineProgram>();
  ptx->program = built.program;
  ptx->mode = mode;
  ptx->ptx_text = translated.ptx;
  constexpr uint32_t kCapabilityPhysicalStorageBufferAddresses = 5347;
  ptx->reaches_device_addresses = DeclaresCapability(module.words(), kCapabilityPhysicalStorageBufferAddresses);
  for (const spirv_to_ptx::KernelParameter& p : translated.parameters) {
    PtxPipelineProgram::Parameter mapped;
    mapped.set = p.set;
    mapped.binding = p.binding;
    mapped.element = p.element;
    mapped.bytes = p.bytes;
    switch (p.kind) {
      case spirv_to_ptx::KernelParameter::Kind::kBuffer: mapped.kind = PtxPipelineProgram::Parameter::Kind::kBuffer; break;
      case spirv_to_ptx::KernelParameter::Kind::kBufferBytes: mapped.kind = PtxPipelineProgram::Parameter::Kind::kBufferBytes; break;
      case spirv_to_ptx::KernelParameter::Kind::kPushConstants: mapped.kind = PtxPipelineProgram::Parameter::Kind::kPushConstants; break;
      case spirv_to_ptx::KernelParameter::Kind::kSampledImage: mapped.kind = PtxPipelineProgram::Parameter::Kind::kTexture; break;
      case spirv_to_ptx::KernelParameter::Kind::kImage: mapped.kind = PtxPipelineProgram::Parameter::Kind::kImage; break;
      case spirv_to_ptx::KernelParameter::Kind::kSampler: mapped.kind = PtxPipelineProgram::Parameter::Kind::kSampler; break;
      case spirv_to_ptx::KernelParameter::Kind::kStorageImage:
        mapped.kind = PtxPipelineProgram::Parameter::Kind::kImage;
        ptx->writes_images = true;
        break;
    }
    ptx->parameters.push_back(mapped);
  }
  return ptx;
}

std::vector<ptx_exec::PtxArgument> PtxArguments(const PtxPipelineProgram& ptx, const ComputeBinding& binding) {
  std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets> resolved;
  std::array<const spirv_exec::DescriptorSetContents*, spirv_exec::kMaxBoundDescriptorSets> sets{};
  for (uint32_t i = 0; i < spirv_exec::kMaxBoundDescriptorSets; ++i) {
    const DescriptorStore* store = binding.sets[i].store();
    if (store == nullptr) continue;
    if (binding.sets[i].dynamic_offsets.empty()) {
      sets[i] = &store->contents();
    } else {
      store->Resolve(binding.sets[i].dynamic_offsets, &resolved[i]);
      sets[i] = &resolved[i];
    }
  }
  std::vector<ptx_exec::PtxArgument> arguments;
  for (const PtxPipelineProgram::Parameter& parameter : ptx.parameters) {
    const spirv_exec::DescriptorSetContents* set = parameter.set < sets.size() ? sets[parameter.set] : nullptr;
    const spirv_exec::Descriptor* d = set != nullptr ? set->Find(parameter.binding, parameter.element) : nullptr;
    switch (parameter.kind) {
      case PtxPipelineProgram::Parameter::Kind::kBuffer:
        // An unbound or null descriptor is an empty buffer: every access is out of range.
        arguments.push_back(d != nullptr ? ptx_exec::PtxArgument::Buffer(d->buffer.data, d->buffer.size)
                                         : ptx_exec::PtxArgument::Buffer(nullptr, 0));
        break;
      case PtxPipelineProgram::Parameter::Kind::kBufferBytes:
        arguments.push_back(ptx_exec::PtxArgument::U64(d != nullptr ? d->buffer.size : 0));
        break;
      // A null or unbound descriptor is a handle of nothing: reads give zeros, writes are dropped.
      case PtxPipelineProgram::Parameter::Kind::kTexture:
        arguments.push_back(ptx_exec::PtxArgument::Texture(d != nullptr ? d->image : nullptr, d != nullptr ? d->sampler : nullptr));
        break;
      case PtxPipelineProgram::Parameter::Kind::kImage:
        arguments.push_back(ptx_exec::PtxArgument::Texture(d != nullptr ? d->image : nullptr, nullptr));
        break;
      case PtxPipelineProgram::Parameter::Kind::kSampler:
        arguments.push_back(ptx_exec::PtxArgument::Texture(nullptr, d != nullptr ? d->sampler : nullptr));
        break;
      case PtxPipelineProgram::Parameter::Kind::kPushConstants: {
        ptx_exec::PtxArgument value;
        value.value.assign(parameter.bytes, std::byte{0});
        if (parameter.push_offset < binding.push_constants.size()) {
          const size_t n = std::min<size_t>(parameter.bytes, binding.push_constants.size() - parameter.push_offset);
          std::memcpy(value.value.data(), binding.push_constants.data() + parameter.push_offset, n);
        }
        arguments.push_back(std::move(value));
        break;
      }
    }
  }
  return arguments;
}

void RunPtxDispatch(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                    simt::Dim3 count) {
  const PtxPipelineProgram& ptx = *binding.ptx;
  ptx_exec::PtxLaunch launch;
  launch.program = ptx.program.get();
  launch.grid = count;
  launch.base_block = base;
  launch.arguments = PtxArguments(ptx, binding);
  launch.addresses = &context.device->allocations();
  // VKSIM_CAPTURE (capture.h): chosen dispatches run observed; results are the same.
  const std::unique_ptr<DispatchCapture> capture =
      StartPtxCapture(*ptx.program, ptx.ptx_text, binding.pipeline_name, count);
  if (capture) launch.observer = capture->observer();
  const ptx_exec::PtxLaunchResult result = ptx_exec::RunPtxKernel(launch);
  if (capture) capture->Finish(!result.error.empty() ? result.error : result.fault ? result.fault.Describe() : "");
  if (!result.error.empty()) {
    context.device->Lose("vkCmdDispatch of " + binding.pipeline_name + ": " + result.error);
  } else if (result.fault) {
    context.device->Lose("vkCmdDispatch of " + binding.pipeline_name + ": " + result.fault.Describe());
  }
}

}  // namespace vksim::icd
