// The physical device queries (Vulkan spec, "Devices and Queues", "Limits", "Features",
// "Formats"). Rule: advertise exactly what works. Graphics limits are what graphics/ and the
// ICD's draws implement (one viewport, one sample, triangles); image limits and format queries
// are format_properties.cpp's; compute limits follow the executor (simt::MachineConfig) and the
// interpreter.
//
// Identity: vksim has neither a PCI vendor id nor a Khronos-registered vendor or driver id.
// vendorID 0 and deviceID 0 say "none"; driverID is a value outside the registry (see
// kVksimDriverId), and driverName/driverInfo name vksim, which is what tools display.
#include "vulkan/physical_device.h"

#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "graphics/lines.h"
#include "graphics/points.h"
#include "simt/machine_config.h"
#include "spirv_exec/resources.h"
#include "vulkan/descriptor.h"
#include "vulkan/entry_points.h"
#include "vulkan/enumerate.h"
#include "vulkan/format_properties.h"
#include "vulkan/instance.h"
#include "vulkan/render_pass.h"

namespace vksim::icd {

namespace {

// No VkDriverId is registered for vksim. Claiming another driver's id (llvmpipe, SwiftShader)
// would mislead applications that apply per-driver workarounds, and 0 is not a VkDriverId at
// all, so vksim reports 0x10000, far outside the registry (which counts up from 1). The
// validation layer does not check returned enums (vulkaninfo under it is silent); vulkaninfo
// prints "UNKNOWN_VkDriverId_value65536" next to driverName "vksim". If vksim ever registers
// an id, it goes here.
constexpr VkDriverId kVksimDriverId = static_cast<VkDriverId>(0x10000);

constexpr VkDeviceSize kMaxHeapSize = VkDeviceSize{64} << 30;

// Every extension whose functionality vksim has, core-promoted ones included: applications ask
// for them by name whatever the API version (tests/vulkan/loader_test.cpp enables each one).
// Not offered, and why: descriptor_indexing (its required features include runtime descriptor
// arrays and image descriptors), shader_subgroup_extended_types (untested in the interpreter),
// maintenance2, multiview,
// sampler_ycbcr_conversion, create_renderpass2, depth_stencil_resolve, imageless_framebuffer,
// separate_depth_stencil_layouts, image_format_list, dynamic_rendering, image_robustness,
// shader_demote_to_helper_invocation, shader_draw_parameters, draw_indirect_count,
// texel_buffer_alignment (images and graphics), external_memory/fence/semaphore (no handle
// types to export), device_group (needs VK_KHR_device_group_creation, see instance.cpp).
constexpr VkExtensionProperties kDeviceExtensions[] = {
    {VK_KHR_16BIT_STORAGE_EXTENSION_NAME, VK_KHR_16BIT_STORAGE_SPEC_VERSION},
    {VK_KHR_8BIT_STORAGE_EXTENSION_NAME, VK_KHR_8BIT_STORAGE_SPEC_VERSION},
    {VK_KHR_BIND_MEMORY_2_EXTENSION_NAME, VK_KHR_BIND_MEMORY_2_SPEC_VERSION},
    {VK_KHR_BUFFER_DEVICE_ADDRESS_EXTENSION_NAME, VK_KHR_BUFFER_DEVICE_ADDRESS_SPEC_VERSION},
    {VK_KHR_COPY_COMMANDS_2_EXTENSION_NAME, VK_KHR_COPY_COMMANDS_2_SPEC_VERSION},
    {VK_KHR_DEDICATED_ALLOCATION_EXTENSION_NAME, VK_KHR_DEDICATED_ALLOCATION_SPEC_VERSION},
    {VK_KHR_DESCRIPTOR_UPDATE_TEMPLATE_EXTENSION_NAME, VK_KHR_DESCRIPTOR_UPDATE_TEMPLATE_SPEC_VERSION},
    {VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME, VK_KHR_DRIVER_PROPERTIES_SPEC_VERSION},
    {VK_KHR_FORMAT_FEATURE_FLAGS_2_EXTENSION_NAME, VK_KHR_FORMAT_FEATURE_FLAGS_2_SPEC_VERSION},
    {VK_KHR_GET_MEMORY_REQUIREMENTS_2_EXTENSION_NAME, VK_KHR_GET_MEMORY_REQUIREMENTS_2_SPEC_VERSION},
    {VK_KHR_MAINTENANCE_1_EXTENSION_NAME, VK_KHR_MAINTENANCE_1_SPEC_VERSION},
    {VK_KHR_MAINTENANCE_3_EXTENSION_NAME, VK_KHR_MAINTENANCE_3_SPEC_VERSION},
    {VK_KHR_MAINTENANCE_4_EXTENSION_NAME, VK_KHR_MAINTENANCE_4_SPEC_VERSION},
    {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME, VK_KHR_PUSH_DESCRIPTOR_SPEC_VERSION},
    {VK_KHR_RELAXED_BLOCK_LAYOUT_EXTENSION_NAME, VK_KHR_RELAXED_BLOCK_LAYOUT_SPEC_VERSION},
    {VK_KHR_SHADER_ATOMIC_INT64_EXTENSION_NAME, VK_KHR_SHADER_ATOMIC_INT64_SPEC_VERSION},
    {VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME, VK_KHR_SHADER_FLOAT16_INT8_SPEC_VERSION},
    {VK_KHR_SHADER_FLOAT_CONTROLS_EXTENSION_NAME, VK_KHR_SHADER_FLOAT_CONTROLS_SPEC_VERSION},
    {VK_KHR_SHADER_INTEGER_DOT_PRODUCT_EXTENSION_NAME, VK_KHR_SHADER_INTEGER_DOT_PRODUCT_SPEC_VERSION},
    {VK_KHR_SHADER_NON_SEMANTIC_INFO_EXTENSION_NAME, VK_KHR_SHADER_NON_SEMANTIC_INFO_SPEC_VERSION},
    {VK_KHR_SHADER_SUBGROUP_EXTENDED_TYPES_EXTENSION_NAME, VK_KHR_SHADER_SUBGROUP_EXTENDED_TYPES_SPEC_VERSION},
    {VK_KHR_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_EXTENSION_NAME,
     VK_KHR_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_SPEC_VERSION},
    {VK_KHR_SHADER_TERMINATE_INVOCATION_EXTENSION_NAME,
     VK_KHR_SHADER_TERMINATE_INVOCATION_SPEC_VERSION},
    {VK_KHR_SPIRV_1_4_EXTENSION_NAME, VK_KHR_SPIRV_1_4_SPEC_VERSION},
    {VK_KHR_STORAGE_BUFFER_STORAGE_CLASS_EXTENSION_NAME,
     VK_KHR_STORAGE_BUFFER_STORAGE_CLASS_SPEC_VERSION},
    {VK_KHR_SYNCHRONIZATION_2_EXTENSION_NAME, VK_KHR_SYNCHRONIZATION_2_SPEC_VERSION},
    {VK_KHR_TIMELINE_SEMAPHORE_EXTENSION_NAME, VK_KHR_TIMELINE_SEMAPHORE_SPEC_VERSION},
    {VK_KHR_UNIFORM_BUFFER_STANDARD_LAYOUT_EXTENSION_NAME,
     VK_KHR_UNIFORM_BUFFER_STANDARD_LAYOUT_SPEC_VERSION},
    {VK_KHR_VARIABLE_POINTERS_EXTENSION_NAME, VK_KHR_VARIABLE_POINTERS_SPEC_VERSION},
    {VK_KHR_VULKAN_MEMORY_MODEL_EXTENSION_NAME, VK_KHR_VULKAN_MEMORY_MODEL_SPEC_VERSION},
    {VK_KHR_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_EXTENSION_NAME, VK_KHR_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_SPEC_VERSION},
    {VK_KHR_ZERO_INITIALIZE_WORKGROUP_MEMORY_EXTENSION_NAME, VK_KHR_ZERO_INITIALIZE_WORKGROUP_MEMORY_SPEC_VERSION},
    {VK_EXT_HOST_QUERY_RESET_EXTENSION_NAME, VK_EXT_HOST_QUERY_RESET_SPEC_VERSION},
    {VK_EXT_IMAGE_ROBUSTNESS_EXTENSION_NAME, VK_EXT_IMAGE_ROBUSTNESS_SPEC_VERSION},
    {VK_EXT_INLINE_UNIFORM_BLOCK_EXTENSION_NAME, VK_EXT_INLINE_UNIFORM_BLOCK_SPEC_VERSION},
    {VK_EXT_PIPELINE_CREATION_CACHE_CONTROL_EXTENSION_NAME,
     VK_EXT_PIPELINE_CREATION_CACHE_CONTROL_SPEC_VERSION},
    {VK_EXT_PIPELINE_CREATION_FEEDBACK_EXTENSION_NAME, VK_EXT_PIPELINE_CREATION_FEEDBACK_SPEC_VERSION},
    {VK_EXT_PRIVATE_DATA_EXTENSION_NAME, VK_EXT_PRIVATE_DATA_SPEC_VERSION},
    {VK_EXT_SCALAR_BLOCK_LAYOUT_EXTENSION_NAME, VK_EXT_SCALAR_BLOCK_LAYOUT_SPEC_VERSION},
    {VK_EXT_SHADER_ATOMIC_FLOAT_EXTENSION_NAME, VK_EXT_SHADER_ATOMIC_FLOAT_SPEC_VERSION},
    {VK_EXT_SHADER_ATOMIC_FLOAT_2_EXTENSION_NAME, VK_EXT_SHADER_ATOMIC_FLOAT_2_SPEC_VERSION},
    {VK_EXT_SUBGROUP_SIZE_CONTROL_EXTENSION_NAME, VK_EXT_SUBGROUP_SIZE_CONTROL_SPEC_VERSION},
    {VK_EXT_TOOLING_INFO_EXTENSION_NAME, VK_EXT_TOOLING_INFO_SPEC_VERSION},
};

VkDeviceSize HeapSize() {
  // Device memory is host RAM: offer half of it, so that the simulator's own needs still fit.
  long pages = sysconf(_SC_PHYS_PAGES);
  long page_size = sysconf(_SC_PAGE_SIZE);
  VkDeviceSize ram = pages > 0 && page_size > 0 ? VkDeviceSize(pages) * VkDeviceSize(page_size)
                                                : VkDeviceSize{4} << 30;
  return std::min(ram / 2, kMaxHeapSize);
}

// A stable UUID from a text: FNV-1a, spread over 16 bytes.
void MakeUuid(const char* text, uint8_t out[VK_UUID_SIZE]) {
  uint64_t h1 = 0xcbf29ce484222325ull, h2 = 0x84222325cbf29ce4ull;
  for (const char* p = text; *p; ++p) {
    h1 = (h1 ^ uint8_t(*p)) * 0x100000001b3ull;
    h2 = (h2 ^ uint8_t(*p)) * 0x100000001b3ull + 1;
  }
  std::memcpy(out, &h1, 8);
  std::memcpy(out + 8, &h2, 8);
}

void FillLimits(VkPhysicalDeviceLimits& l, VkDeviceSize heap_size) {
  // Graphics (graphics/ and vulkan/draw_commands.cpp): one viewport and scissor, 1, 2 or 4
  // samples, 8 sub-pixel bits, the framebuffer as large as the largest image.
  l.maxViewports = 1;
  l.maxViewportDimensions[0] = l.maxViewportDimensions[1] = 16384;
  l.viewportBoundsRange[0] = -32768.0f;  // at least 2 x maxViewportDimensions
  l.viewportBoundsRange[1] = 32767.0f;
  l.viewportSubPixelBits = 8;
  l.subPixelPrecisionBits = 8;
  l.maxFramebufferWidth = l.maxFramebufferHeight = 16384;
  l.maxFramebufferLayers = 2048;
  l.framebufferColorSampleCounts = kAttachmentSampleCounts;
  l.framebufferDepthSampleCounts = kAttachmentSampleCounts;
  l.framebufferStencilSampleCounts = kAttachmentSampleCounts;
  l.framebufferNoAttachmentsSampleCounts = kAttachmentSampleCounts;
  l.maxColorAttachments = 8;
  l.maxFragmentDualSrcAttachments = 1;
  l.maxSampleMaskWords = 1;
  l.maxVertexInputAttributes = 32;
  l.maxVertexInputBindings = 32;
  l.maxVertexInputAttributeOffset = 2047;
  l.maxVertexInputBindingStride = 2048;
  l.maxVertexOutputComponents = 128;
  l.maxFragmentInputComponents = 128;
  l.maxFragmentOutputAttachments = 8;
  l.maxDrawIndexedIndexValue = UINT32_MAX;  // fullDrawIndexUint32
  l.maxDrawIndirectCount = UINT32_MAX;      // multiDrawIndirect
  l.maxClipDistances = 8;
  l.maxCullDistances = 8;
  l.maxCombinedClipAndCullDistances = 8;
  // Points are squares of any size in kPointSizeRange, lines rectangles of any width in
  // kLineWidthRange (graphics/points.h, graphics/lines.h): sizes are kept as floats, so the
  // granularity is the sub-pixel grid's.
  l.pointSizeRange[0] = graphics::kPointSizeRange[0];
  l.pointSizeRange[1] = graphics::kPointSizeRange[1];
  l.lineWidthRange[0] = graphics::kLineWidthRange[0];
  l.lineWidthRange[1] = graphics::kLineWidthRange[1];
  l.pointSizeGranularity = 1.0f / 256;
  l.lineWidthGranularity = 1.0f / 256;
  l.strictLines = VK_TRUE;  // rectangular lines, as the spec's strict line rasterization
  l.standardSampleLocations = VK_TRUE;
  l.maxUniformBufferRange = 1u << 31;
  l.maxStorageBufferRange = 1u << 31;
  l.maxPushConstantsSize = spirv_exec::kMaxPushConstantsSize;
  l.maxMemoryAllocationCount = kMaxMemoryAllocationCount;
  l.bufferImageGranularity = 1;
  l.maxBoundDescriptorSets = spirv_exec::kMaxBoundDescriptorSets;
  // One descriptor array may have this many elements (spirv_exec/resources.h).
  l.maxPerStageDescriptorUniformBuffers = spirv_exec::kMaxDescriptorArrayElements;
  l.maxPerStageDescriptorStorageBuffers = spirv_exec::kMaxDescriptorArrayElements;
  l.maxPerStageResources = 1u << 17;
  l.maxDescriptorSetUniformBuffers = 1u << 16;
  l.maxDescriptorSetUniformBuffersDynamic = 64;
  l.maxDescriptorSetStorageBuffers = 1u << 16;
  l.maxDescriptorSetStorageBuffersDynamic = 64;
  l.maxComputeSharedMemorySize = 48 * 1024;
  l.maxComputeWorkGroupCount[0] = 65535;
  l.maxComputeWorkGroupCount[1] = 65535;
  l.maxComputeWorkGroupCount[2] = 65535;
  l.maxComputeWorkGroupInvocations = 1024;
  l.maxComputeWorkGroupSize[0] = 1024;
  l.maxComputeWorkGroupSize[1] = 1024;
  l.maxComputeWorkGroupSize[2] = 64;
  l.minMemoryMapAlignment = 64;
  l.minTexelBufferOffsetAlignment = 16;
  l.minUniformBufferOffsetAlignment = 16;
  l.minStorageBufferOffsetAlignment = 16;
  l.timestampComputeAndGraphics = VK_TRUE;
  l.timestampPeriod = 1.0f;  // timestamps are steady_clock nanoseconds
  l.discreteQueuePriorities = 2;
  l.optimalBufferCopyOffsetAlignment = 1;
  l.optimalBufferCopyRowPitchAlignment = 1;
  l.nonCoherentAtomSize = 64;
  l.maxFragmentCombinedOutputResources = 8;
  l.sparseAddressSpaceSize = 0;
  FillImageLimits(l);  // format_properties.cpp
  (void)heap_size;
}

}  // namespace

std::span<const VkExtensionProperties> PhysicalDevice::DeviceExtensions() {
  return kDeviceExtensions;
}

PhysicalDevice::PhysicalDevice(Instance* instance) : instance_(instance) {
  const simt::MachineConfig& machine = simt::DefaultMachineConfig();
  const VkDeviceSize heap = HeapSize();

  properties_.apiVersion = kVksimApiVersion;
  properties_.driverVersion = VK_MAKE_VERSION(0, 1, 0);
  properties_.vendorID = 0;
  properties_.deviceID = 0;
  properties_.deviceType = VK_PHYSICAL_DEVICE_TYPE_CPU;
  std::snprintf(properties_.deviceName, sizeof(properties_.deviceName),
                "vksim SIMT simulator (SPIR-V interpreter, %u-lane warps)", machine.warp_width);
  MakeUuid("vksim pipeline cache 0.1.0", properties_.pipelineCacheUUID);
  FillLimits(properties_.limits, heap);
  properties_.sparseProperties = {};

  features_.robustBufferAccess = VK_TRUE;  // out-of-bounds loads give 0, stores are dropped
  // Graphics (vulkan/graphics_pipeline.cpp, draw_commands.cpp): 32-bit indices, several draws
  // per indirect command with any first instance, a blend state per attachment, depth clamping,
  // clip and cull distances (graphics/clipping.h).
  features_.fullDrawIndexUint32 = VK_TRUE;
  features_.multiDrawIndirect = VK_TRUE;
  features_.drawIndirectFirstInstance = VK_TRUE;
  features_.independentBlend = VK_TRUE;
  features_.depthClamp = VK_TRUE;
  // Depth bounds on the stored value, depth bias with its clamp (graphics/fragment_tests.h,
  // graphics/depth_bias.h; tests/vulkan/graphics_state_test.cpp).
  features_.depthBounds = VK_TRUE;
  features_.depthBiasClamp = VK_TRUE;
  // Polygon modes line and point, wide lines, large points (graphics/triangle_setup.h,
  // lines.h, points.h), logic ops (graphics/logic_op.h).
  features_.fillModeNonSolid = VK_TRUE;
  features_.wideLines = VK_TRUE;
  features_.largePoints = VK_TRUE;
  features_.logicOp = VK_TRUE;
  // Dual-source blending (graphics/blend.h's SRC1 factors): the fragment output of Location 0
  // Index 1 is the second source of attachment 0 (maxFragmentDualSrcAttachments 1).
  features_.dualSrcBlend = VK_TRUE;
  // Multisampling (graphics/multisample.h): shading once per sample, alpha to one.
  features_.sampleRateShading = VK_TRUE;
  features_.alphaToOne = VK_TRUE;
  features_.shaderClipDistance = VK_TRUE;
  features_.shaderCullDistance = VK_TRUE;
  features_.pipelineStatisticsQuery = VK_TRUE;
  // Fragment shaders store and run atomics under the may-store mask (helpers never write); such
  // side effects keep the draw from testing before shading unless the shader declares
  // EarlyFragmentTests (spirv_exec/fragment_traits.h, tests/vulkan/graphics_state_test.cpp).
  features_.fragmentStoresAndAtomics = VK_TRUE;
  features_.shaderUniformBufferArrayDynamicIndexing = VK_TRUE;
  features_.shaderStorageBufferArrayDynamicIndexing = VK_TRUE;
  features_.shaderFloat64 = VK_TRUE;
  features_.shaderInt64 = VK_TRUE;
  features_.shaderInt16 = VK_TRUE;
  // Image instructions (spirv_exec/select_image.cpp) read and write through the view's format,
  // whatever format the shader declares; descriptor arrays of images are roots indexed per lane.
  features_.shaderStorageImageExtendedFormats = VK_TRUE;
  features_.shaderStorageImageReadWithoutFormat = VK_TRUE;
  features_.shaderStorageImageWriteWithoutFormat = VK_TRUE;
  features_.shaderSampledImageArrayDynamicIndexing = VK_TRUE;
  features_.shaderStorageImageArrayDynamicIndexing = VK_TRUE;
  features_.shaderImageGatherExtended = VK_TRUE;  // Offset (not only ConstOffset) in gathers
  features_.shaderResourceMinLod = VK_TRUE;       // the MinLod image operand
  // Cube and cube-array views: face selection and seamless filtering (graphics/cube_map.h).
  features_.imageCubeArray = VK_TRUE;
  // Every ASTC LDR format and every BC1-BC7 format is sampled, filtered linearly and blitted from
  // (graphics/astc_decoder.h, graphics/bc_decoder.h, graphics/bptc_decoder.h), the features'
  // definition (tests/vulkan/image_bc_test.cpp checks the bits of each format).
  features_.textureCompressionASTC_LDR = VK_TRUE;
  features_.textureCompressionBC = VK_TRUE;

  vulkan11_features_.storageBuffer16BitAccess = VK_TRUE;
  vulkan11_features_.uniformAndStorageBuffer16BitAccess = VK_TRUE;
  vulkan11_features_.storagePushConstant16 = VK_TRUE;
  // Pointers are (root, offset) per lane, so any pointer value works wherever it came from
  // (tests/cases/variable_pointers/).
  vulkan11_features_.variablePointersStorageBuffer = VK_TRUE;
  vulkan11_features_.variablePointers = VK_TRUE;

  vulkan12_features_.storageBuffer8BitAccess = VK_TRUE;
  vulkan12_features_.uniformAndStorageBuffer8BitAccess = VK_TRUE;
  vulkan12_features_.storagePushConstant8 = VK_TRUE;
  vulkan12_features_.shaderFloat16 = VK_TRUE;
  vulkan12_features_.shaderInt8 = VK_TRUE;
  vulkan12_features_.scalarBlockLayout = VK_TRUE;
  vulkan12_features_.uniformBufferStandardLayout = VK_TRUE;
  vulkan12_features_.hostQueryReset = VK_TRUE;
  // OpGroupNonUniformBroadcast reads its id from a register: any dynamically uniform id works
  // (tests/vulkan/client_features_test.cpp).
  vulkan12_features_.subgroupBroadcastDynamicId = VK_TRUE;
  // Subgroup operations on 8/16/64-bit integers and 16-bit floats (tests/cases/subgroup/
  // extended_types.case): the handlers are instantiated for every width.
  vulkan12_features_.shaderSubgroupExtendedTypes = VK_TRUE;
  vulkan12_features_.timelineSemaphore = VK_TRUE;
  // 64-bit integer atomics on storage buffers and workgroup memory (spirv_exec/select_atomic.cpp;
  // tests/cases/atomics *_int64 cases).
  vulkan12_features_.shaderBufferInt64Atomics = VK_TRUE;
  vulkan12_features_.shaderSharedInt64Atomics = VK_TRUE;
  vulkan12_features_.vulkanMemoryModel = VK_TRUE;
  vulkan12_features_.vulkanMemoryModelDeviceScope = VK_TRUE;
  // Buffer device address: the address is the host address; dispatches resolve it through the
  // device's AllocationMap (device.h). Capture/replay would need fixed addresses: not offered.
  vulkan12_features_.bufferDeviceAddress = VK_TRUE;
  // Descriptor indexing, only the parts that work (tests/vulkan/compute_features_test.cpp,
  // bindless_test.cpp, bindless_images_test.cpp): set contents are read when a dispatch
  // executes, so updates after binding are seen; unwritten descriptors read as null descriptors;
  // variable-count bindings get their count; runtime-sized buffer arrays indexed per lane
  // (non-uniform) by each pointer's element bits (spirv_exec/program_internal.h), image and
  // texel-buffer arrays by the lane's element of the binding's root. Not offered:
  // updateUnusedWhilePending (a dispatch reads every descriptor its program declares when it
  // starts, so a host update of one it does not use would race with that read), input
  // attachment arrays (no SubpassData images), and so the aggregate descriptorIndexing.
  vulkan12_features_.descriptorBindingUniformBufferUpdateAfterBind = VK_TRUE;
  vulkan12_features_.descriptorBindingStorageBufferUpdateAfterBind = VK_TRUE;
  vulkan12_features_.descriptorBindingPartiallyBound = VK_TRUE;
  vulkan12_features_.descriptorBindingVariableDescriptorCount = VK_TRUE;
  vulkan12_features_.runtimeDescriptorArray = VK_TRUE;
  vulkan12_features_.shaderStorageBufferArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderUniformBufferArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderSampledImageArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderStorageImageArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderUniformTexelBufferArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderStorageTexelBufferArrayNonUniformIndexing = VK_TRUE;
  vulkan12_features_.shaderUniformTexelBufferArrayDynamicIndexing = VK_TRUE;
  vulkan12_features_.shaderStorageTexelBufferArrayDynamicIndexing = VK_TRUE;
  vulkan12_features_.descriptorBindingSampledImageUpdateAfterBind = VK_TRUE;
  vulkan12_features_.descriptorBindingStorageImageUpdateAfterBind = VK_TRUE;
  vulkan12_features_.descriptorBindingUniformTexelBufferUpdateAfterBind = VK_TRUE;
  vulkan12_features_.descriptorBindingStorageTexelBufferUpdateAfterBind = VK_TRUE;

  vulkan13_features_.privateData = VK_TRUE;
  // Dynamic rendering (vkCmdBeginRendering) and imageless framebuffers (views named at
  // vkCmdBeginRenderPass); image layouts change nothing in vksim's storage, so depth and stencil
  // may have separate ones. Demote-to-helper clears a fragment lane's may-store mask
  // (spirv_exec/stage_runner.h); its fragments reach no attachment.
  vulkan13_features_.dynamicRendering = VK_TRUE;
  vulkan12_features_.imagelessFramebuffer = VK_TRUE;
  vulkan12_features_.drawIndirectCount = VK_TRUE;  // vkCmdDraw(Indexed)IndirectCount
  vulkan12_features_.separateDepthStencilLayouts = VK_TRUE;
  vulkan13_features_.shaderDemoteToHelperInvocation = VK_TRUE;
  // Texel accesses outside an image read zero and drop writes (simt/texture_unit.h,
  // tests/graphics/texture_unit_test.cpp, tests/e2e/image_shaders.cpp).
  vulkan13_features_.robustImageAccess = VK_TRUE;
  // Inline uniform blocks: bytes kept in the descriptor set (descriptor.h), read by the shader
  // as a Uniform block when a dispatch executes, so updates after binding are seen.
  vulkan13_features_.inlineUniformBlock = VK_TRUE;
  vulkan13_features_.descriptorBindingInlineUniformBlockUpdateAfterBind = VK_TRUE;
  vulkan13_features_.shaderTerminateInvocation = VK_TRUE;  // OpTerminateInvocation exits the lane
  vulkan13_features_.pipelineCreationCacheControl = VK_TRUE;  // pipeline.cpp honours the flags
  vulkan13_features_.subgroupSizeControl = VK_TRUE;
  vulkan13_features_.computeFullSubgroups = VK_TRUE;
  vulkan13_features_.synchronization2 = VK_TRUE;
  vulkan13_features_.maintenance4 = VK_TRUE;
  // Workgroup variables take their initializer at the start of every workgroup
  // (tests/cases/workgroup/zero_initialized_shared.case).
  vulkan13_features_.shaderZeroInitializeWorkgroupMemory = VK_TRUE;
  // OpSDot ... OpSUDotAccSat at every width and packed (tests/cases/integer_dot/).
  vulkan13_features_.shaderIntegerDotProduct = VK_TRUE;

  // Float atomics (VK_EXT_shader_atomic_float / _float2) on storage buffers and workgroup
  // memory, 32- and 64-bit: load, store, exchange, add, min, max (spirv_exec/select_atomic.cpp;
  // tests/cases/atomics float*_ cases). Not: 16-bit floats, images (no images yet).
  atomic_float_features_.shaderBufferFloat32Atomics = VK_TRUE;
  atomic_float_features_.shaderBufferFloat32AtomicAdd = VK_TRUE;
  atomic_float_features_.shaderBufferFloat64Atomics = VK_TRUE;
  atomic_float_features_.shaderBufferFloat64AtomicAdd = VK_TRUE;
  atomic_float_features_.shaderSharedFloat32Atomics = VK_TRUE;
  atomic_float_features_.shaderSharedFloat32AtomicAdd = VK_TRUE;
  atomic_float_features_.shaderSharedFloat64Atomics = VK_TRUE;
  atomic_float_features_.shaderSharedFloat64AtomicAdd = VK_TRUE;
  atomic_float2_features_.shaderBufferFloat32AtomicMinMax = VK_TRUE;
  atomic_float2_features_.shaderBufferFloat64AtomicMinMax = VK_TRUE;
  atomic_float2_features_.shaderSharedFloat32AtomicMinMax = VK_TRUE;
  atomic_float2_features_.shaderSharedFloat64AtomicMinMax = VK_TRUE;

  auto& p11 = vulkan11_properties_;
  MakeUuid("vksim device", p11.deviceUUID);
  MakeUuid("vksim driver 0.1.0", p11.driverUUID);
  p11.deviceLUIDValid = VK_FALSE;
  p11.subgroupSize = machine.warp_width;
  p11.subgroupSupportedStages = VK_SHADER_STAGE_COMPUTE_BIT;
  p11.subgroupSupportedOperations =
      VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_VOTE_BIT |
      VK_SUBGROUP_FEATURE_ARITHMETIC_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT |
      VK_SUBGROUP_FEATURE_SHUFFLE_BIT | VK_SUBGROUP_FEATURE_SHUFFLE_RELATIVE_BIT |
      VK_SUBGROUP_FEATURE_CLUSTERED_BIT | VK_SUBGROUP_FEATURE_QUAD_BIT;
  p11.subgroupQuadOperationsInAllStages = VK_FALSE;
  p11.pointClippingBehavior = VK_POINT_CLIPPING_BEHAVIOR_ALL_CLIP_PLANES;
  p11.maxPerSetDescriptors = 1u << 17;
  p11.maxMemoryAllocationSize = heap;

  auto& p12 = vulkan12_properties_;
  p12.driverID = kVksimDriverId;
  std::snprintf(p12.driverName, sizeof(p12.driverName), "vksim");
  std::snprintf(p12.driverInfo, sizeof(p12.driverInfo),
                "vksim 0.1.0: SIMT simulator, SPIR-V interpreter on the host CPU");
  p12.conformanceVersion = {0, 0, 0, 0};
  // Float controls: the interpreter always preserves denormals, signed zeros, infinities and
  // NaNs and rounds to nearest even, for every width, so those modes are guaranteed; flushing
  // denormals and round-toward-zero are not implemented (pipelines asking for them fail).
  p12.denormBehaviorIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_ALL;
  p12.roundingModeIndependence = VK_SHADER_FLOAT_CONTROLS_INDEPENDENCE_ALL;
  p12.shaderSignedZeroInfNanPreserveFloat16 = VK_TRUE;
  p12.shaderSignedZeroInfNanPreserveFloat32 = VK_TRUE;
  p12.shaderSignedZeroInfNanPreserveFloat64 = VK_TRUE;
  p12.shaderDenormPreserveFloat16 = VK_TRUE;
  p12.shaderDenormPreserveFloat32 = VK_TRUE;
  p12.shaderDenormPreserveFloat64 = VK_TRUE;
  p12.shaderRoundingModeRTEFloat16 = VK_TRUE;
  p12.shaderRoundingModeRTEFloat32 = VK_TRUE;
  p12.shaderRoundingModeRTEFloat64 = VK_TRUE;
  p12.maxTimelineSemaphoreValueDifference = UINT64_MAX;
  // Integer color attachments render 1, 2 or 4 samples too (their resolves take sample 0).
  p12.framebufferIntegerColorSampleCounts = kAttachmentSampleCounts;
  // Depth/stencil resolve attachments (render_pass.h): every mode of graphics::ResolveRegion.
  p12.supportedDepthResolveModes = kDepthResolveModes;
  p12.supportedStencilResolveModes = kStencilResolveModes;
  p12.independentResolveNone = VK_TRUE;
  p12.independentResolve = VK_TRUE;
  // These limits count descriptors of sets with or without UPDATE_AFTER_BIND (the validation
  // layer applies them to every pipeline layout), so they equal the plain ones.
  const VkPhysicalDeviceLimits& l = properties_.limits;
  p12.maxUpdateAfterBindDescriptorsInAllPools = 1u << 20;
  p12.maxPerStageDescriptorUpdateAfterBindUniformBuffers = l.maxPerStageDescriptorUniformBuffers;
  p12.maxPerStageDescriptorUpdateAfterBindStorageBuffers = l.maxPerStageDescriptorStorageBuffers;
  p12.maxPerStageUpdateAfterBindResources = l.maxPerStageResources;
  p12.maxDescriptorSetUpdateAfterBindUniformBuffers = l.maxDescriptorSetUniformBuffers;
  p12.maxDescriptorSetUpdateAfterBindUniformBuffersDynamic = l.maxDescriptorSetUniformBuffersDynamic;
  p12.maxDescriptorSetUpdateAfterBindStorageBuffers = l.maxDescriptorSetStorageBuffers;
  p12.maxDescriptorSetUpdateAfterBindStorageBuffersDynamic = l.maxDescriptorSetStorageBuffersDynamic;
  // The same limits for image descriptors (the UPDATE_AFTER_BIND features for them stay off;
  // the validation layer checks every pipeline layout against these limits as well).
  p12.maxPerStageDescriptorUpdateAfterBindSamplers = l.maxPerStageDescriptorSamplers;
  p12.maxPerStageDescriptorUpdateAfterBindSampledImages = l.maxPerStageDescriptorSampledImages;
  p12.maxPerStageDescriptorUpdateAfterBindStorageImages = l.maxPerStageDescriptorStorageImages;
  p12.maxDescriptorSetUpdateAfterBindSamplers = l.maxDescriptorSetSamplers;
  p12.maxDescriptorSetUpdateAfterBindSampledImages = l.maxDescriptorSetSampledImages;
  p12.maxDescriptorSetUpdateAfterBindStorageImages = l.maxDescriptorSetStorageImages;
  p12.maxPerStageDescriptorUpdateAfterBindInputAttachments = l.maxPerStageDescriptorInputAttachments;
  p12.maxDescriptorSetUpdateAfterBindInputAttachments = l.maxDescriptorSetInputAttachments;
  // Bounds checks use the view a dispatch reads when it starts, whenever the set was updated.
  p12.robustBufferAccessUpdateAfterBind = VK_TRUE;

  auto& p13 = vulkan13_properties_;
  p13.minSubgroupSize = 4;
  p13.maxSubgroupSize = 64;
  p13.maxComputeWorkgroupSubgroups = 1024 / 4;
  p13.requiredSubgroupSizeStages = VK_SHADER_STAGE_COMPUTE_BIT;
  p13.storageTexelBufferOffsetAlignmentBytes = 16;
  p13.uniformTexelBufferOffsetAlignmentBytes = 16;
  p13.maxBufferSize = heap;
  p13.maxInlineUniformBlockSize = kMaxInlineUniformBlockSize;
  p13.maxPerStageDescriptorInlineUniformBlocks = kMaxInlineUniformBlocks;
  p13.maxPerStageDescriptorUpdateAfterBindInlineUniformBlocks = kMaxInlineUniformBlocks;
  p13.maxDescriptorSetInlineUniformBlocks = kMaxInlineUniformBlocks;
  p13.maxDescriptorSetUpdateAfterBindInlineUniformBlocks = kMaxInlineUniformBlocks;
  p13.maxInlineUniformTotalSize = kMaxInlineUniformBlockSize * kMaxInlineUniformBlocks;

  memory_.memoryHeapCount = 1;
  memory_.memoryHeaps[0] = {heap, VK_MEMORY_HEAP_DEVICE_LOCAL_BIT};
  memory_.memoryTypeCount = kMemoryTypeCount;
  memory_.memoryTypes[kMemoryTypeDeviceLocal] = {
      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
          VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
      0};
  memory_.memoryTypes[kMemoryTypeHostCached] = {
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
          VK_MEMORY_PROPERTY_HOST_CACHED_BIT,
      0};
}

// Copies field `f` of one of our core feature/property structs into an extension struct.
#define VKSIM_COPY(dst, src, f) dst->f = src.f
// The end of a feature structure's last member: sizeof() would include tail padding, whose
// bytes are undefined in the application's copy.
#define VKSIM_MEMBERS_END(d, last) \
  (offsetof(std::remove_pointer_t<decltype(d)>, last) + sizeof(VkBool32))

size_t PhysicalDevice::FillFeatureStruct(VkBaseOutStructure* s) const {
  const auto& f11 = vulkan11_features_;
  const auto& f12 = vulkan12_features_;
  const auto& f13 = vulkan13_features_;
  switch (s->sType) {
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceVulkan11Features*>(s);
      void* next = d->pNext;
      *d = f11;
      d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES;
      d->pNext = next;
      return VKSIM_MEMBERS_END(d, shaderDrawParameters);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceVulkan12Features*>(s);
      void* next = d->pNext;
      *d = f12;
      d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES;
      d->pNext = next;
      return VKSIM_MEMBERS_END(d, subgroupBroadcastDynamicId);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceVulkan13Features*>(s);
      void* next = d->pNext;
      *d = f13;
      d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
      d->pNext = next;
      return VKSIM_MEMBERS_END(d, maintenance4);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDevice16BitStorageFeatures*>(s);
      VKSIM_COPY(d, f11, storageBuffer16BitAccess);
      VKSIM_COPY(d, f11, uniformAndStorageBuffer16BitAccess);
      VKSIM_COPY(d, f11, storagePushConstant16);
      VKSIM_COPY(d, f11, storageInputOutput16);
      return VKSIM_MEMBERS_END(d, storageInputOutput16);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceMultiviewFeatures*>(s);
      VKSIM_COPY(d, f11, multiview);
      VKSIM_COPY(d, f11, multiviewGeometryShader);
      VKSIM_COPY(d, f11, multiviewTessellationShader);
      return VKSIM_MEMBERS_END(d, multiviewTessellationShader);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VARIABLE_POINTERS_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceVariablePointersFeatures*>(s);
      VKSIM_COPY(d, f11, variablePointersStorageBuffer);
      VKSIM_COPY(d, f11, variablePointers);
      return VKSIM_MEMBERS_END(d, variablePointers);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROTECTED_MEMORY_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceProtectedMemoryFeatures*>(s);
      VKSIM_COPY(d, f11, protectedMemory);
      return VKSIM_MEMBERS_END(d, protectedMemory);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SAMPLER_YCBCR_CONVERSION_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceSamplerYcbcrConversionFeatures*>(s);
      VKSIM_COPY(d, f11, samplerYcbcrConversion);
      return VKSIM_MEMBERS_END(d, samplerYcbcrConversion);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_DRAW_PARAMETERS_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderDrawParametersFeatures*>(s);
      VKSIM_COPY(d, f11, shaderDrawParameters);
      return VKSIM_MEMBERS_END(d, shaderDrawParameters);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_8BIT_STORAGE_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDevice8BitStorageFeatures*>(s);
      VKSIM_COPY(d, f12, storageBuffer8BitAccess);
      VKSIM_COPY(d, f12, uniformAndStorageBuffer8BitAccess);
      VKSIM_COPY(d, f12, storagePushConstant8);
      return VKSIM_MEMBERS_END(d, storagePushConstant8);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_INT64_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderAtomicInt64Features*>(s);
      VKSIM_COPY(d, f12, shaderBufferInt64Atomics);
      VKSIM_COPY(d, f12, shaderSharedInt64Atomics);
      return VKSIM_MEMBERS_END(d, shaderSharedInt64Atomics);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderFloat16Int8Features*>(s);
      VKSIM_COPY(d, f12, shaderFloat16);
      VKSIM_COPY(d, f12, shaderInt8);
      return VKSIM_MEMBERS_END(d, shaderInt8);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DESCRIPTOR_INDEXING_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceDescriptorIndexingFeatures*>(s);
      VKSIM_COPY(d, f12, shaderInputAttachmentArrayDynamicIndexing);
      VKSIM_COPY(d, f12, shaderUniformTexelBufferArrayDynamicIndexing);
      VKSIM_COPY(d, f12, shaderStorageTexelBufferArrayDynamicIndexing);
      VKSIM_COPY(d, f12, shaderUniformBufferArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderSampledImageArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderStorageBufferArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderStorageImageArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderInputAttachmentArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderUniformTexelBufferArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, shaderStorageTexelBufferArrayNonUniformIndexing);
      VKSIM_COPY(d, f12, descriptorBindingUniformBufferUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingSampledImageUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingStorageImageUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingStorageBufferUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingUniformTexelBufferUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingStorageTexelBufferUpdateAfterBind);
      VKSIM_COPY(d, f12, descriptorBindingUpdateUnusedWhilePending);
      VKSIM_COPY(d, f12, descriptorBindingPartiallyBound);
      VKSIM_COPY(d, f12, descriptorBindingVariableDescriptorCount);
      VKSIM_COPY(d, f12, runtimeDescriptorArray);
      return VKSIM_MEMBERS_END(d, runtimeDescriptorArray);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SCALAR_BLOCK_LAYOUT_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceScalarBlockLayoutFeatures*>(s);
      VKSIM_COPY(d, f12, scalarBlockLayout);
      return VKSIM_MEMBERS_END(d, scalarBlockLayout);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_IMAGELESS_FRAMEBUFFER_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceImagelessFramebufferFeatures*>(s);
      VKSIM_COPY(d, f12, imagelessFramebuffer);
      return VKSIM_MEMBERS_END(d, imagelessFramebuffer);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_UNIFORM_BUFFER_STANDARD_LAYOUT_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceUniformBufferStandardLayoutFeatures*>(s);
      VKSIM_COPY(d, f12, uniformBufferStandardLayout);
      return VKSIM_MEMBERS_END(d, uniformBufferStandardLayout);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_SUBGROUP_EXTENDED_TYPES_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderSubgroupExtendedTypesFeatures*>(s);
      VKSIM_COPY(d, f12, shaderSubgroupExtendedTypes);
      return VKSIM_MEMBERS_END(d, shaderSubgroupExtendedTypes);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SEPARATE_DEPTH_STENCIL_LAYOUTS_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceSeparateDepthStencilLayoutsFeatures*>(s);
      VKSIM_COPY(d, f12, separateDepthStencilLayouts);
      return VKSIM_MEMBERS_END(d, separateDepthStencilLayouts);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_HOST_QUERY_RESET_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceHostQueryResetFeatures*>(s);
      VKSIM_COPY(d, f12, hostQueryReset);
      return VKSIM_MEMBERS_END(d, hostQueryReset);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TIMELINE_SEMAPHORE_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceTimelineSemaphoreFeatures*>(s);
      VKSIM_COPY(d, f12, timelineSemaphore);
      return VKSIM_MEMBERS_END(d, timelineSemaphore);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceBufferDeviceAddressFeatures*>(s);
      VKSIM_COPY(d, f12, bufferDeviceAddress);
      VKSIM_COPY(d, f12, bufferDeviceAddressCaptureReplay);
      VKSIM_COPY(d, f12, bufferDeviceAddressMultiDevice);
      return VKSIM_MEMBERS_END(d, bufferDeviceAddressMultiDevice);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_MEMORY_MODEL_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceVulkanMemoryModelFeatures*>(s);
      VKSIM_COPY(d, f12, vulkanMemoryModel);
      VKSIM_COPY(d, f12, vulkanMemoryModelDeviceScope);
      VKSIM_COPY(d, f12, vulkanMemoryModelAvailabilityVisibilityChains);
      return VKSIM_MEMBERS_END(d, vulkanMemoryModelAvailabilityVisibilityChains);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_IMAGE_ROBUSTNESS_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceImageRobustnessFeatures*>(s);
      VKSIM_COPY(d, f13, robustImageAccess);
      return VKSIM_MEMBERS_END(d, robustImageAccess);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_INLINE_UNIFORM_BLOCK_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceInlineUniformBlockFeatures*>(s);
      VKSIM_COPY(d, f13, inlineUniformBlock);
      VKSIM_COPY(d, f13, descriptorBindingInlineUniformBlockUpdateAfterBind);
      return VKSIM_MEMBERS_END(d, descriptorBindingInlineUniformBlockUpdateAfterBind);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_CREATION_CACHE_CONTROL_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDevicePipelineCreationCacheControlFeatures*>(s);
      VKSIM_COPY(d, f13, pipelineCreationCacheControl);
      return VKSIM_MEMBERS_END(d, pipelineCreationCacheControl);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PRIVATE_DATA_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDevicePrivateDataFeatures*>(s);
      VKSIM_COPY(d, f13, privateData);
      return VKSIM_MEMBERS_END(d, privateData);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_DEMOTE_TO_HELPER_INVOCATION_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderDemoteToHelperInvocationFeatures*>(s);
      VKSIM_COPY(d, f13, shaderDemoteToHelperInvocation);
      return VKSIM_MEMBERS_END(d, shaderDemoteToHelperInvocation);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_TERMINATE_INVOCATION_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderTerminateInvocationFeatures*>(s);
      VKSIM_COPY(d, f13, shaderTerminateInvocation);
      return VKSIM_MEMBERS_END(d, shaderTerminateInvocation);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_SIZE_CONTROL_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceSubgroupSizeControlFeatures*>(s);
      VKSIM_COPY(d, f13, subgroupSizeControl);
      VKSIM_COPY(d, f13, computeFullSubgroups);
      return VKSIM_MEMBERS_END(d, computeFullSubgroups);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceSynchronization2Features*>(s);
      VKSIM_COPY(d, f13, synchronization2);
      return VKSIM_MEMBERS_END(d, synchronization2);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TEXTURE_COMPRESSION_ASTC_HDR_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceTextureCompressionASTCHDRFeatures*>(s);
      VKSIM_COPY(d, f13, textureCompressionASTC_HDR);
      return VKSIM_MEMBERS_END(d, textureCompressionASTC_HDR);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ZERO_INITIALIZE_WORKGROUP_MEMORY_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceZeroInitializeWorkgroupMemoryFeatures*>(s);
      VKSIM_COPY(d, f13, shaderZeroInitializeWorkgroupMemory);
      return VKSIM_MEMBERS_END(d, shaderZeroInitializeWorkgroupMemory);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceDynamicRenderingFeatures*>(s);
      VKSIM_COPY(d, f13, dynamicRendering);
      return VKSIM_MEMBERS_END(d, dynamicRendering);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_INTEGER_DOT_PRODUCT_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderIntegerDotProductFeatures*>(s);
      VKSIM_COPY(d, f13, shaderIntegerDotProduct);
      return VKSIM_MEMBERS_END(d, shaderIntegerDotProduct);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES: {
      auto* d = reinterpret_cast<VkPhysicalDeviceMaintenance4Features*>(s);
      VKSIM_COPY(d, f13, maintenance4);
      return VKSIM_MEMBERS_END(d, maintenance4);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_FEATURES_KHR: {
      // Block workgroup variables keep their Offset/ArrayStride layout (scalar, 8- and 16-bit
      // members included) and alias one region (tests/cases/workgroup/explicit_layout_*).
      auto* d = reinterpret_cast<VkPhysicalDeviceWorkgroupMemoryExplicitLayoutFeaturesKHR*>(s);
      d->workgroupMemoryExplicitLayout = VK_TRUE;
      d->workgroupMemoryExplicitLayoutScalarBlockLayout = VK_TRUE;
      d->workgroupMemoryExplicitLayout8BitAccess = VK_TRUE;
      d->workgroupMemoryExplicitLayout16BitAccess = VK_TRUE;
      return VKSIM_MEMBERS_END(d, workgroupMemoryExplicitLayout16BitAccess);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_FEATURES_EXT: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderAtomicFloatFeaturesEXT*>(s);
      void* next = d->pNext;
      *d = atomic_float_features_;
      d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_FEATURES_EXT;
      d->pNext = next;
      return VKSIM_MEMBERS_END(d, sparseImageFloat32AtomicAdd);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_2_FEATURES_EXT: {
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderAtomicFloat2FeaturesEXT*>(s);
      void* next = d->pNext;
      *d = atomic_float2_features_;
      d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_2_FEATURES_EXT;
      d->pNext = next;
      return VKSIM_MEMBERS_END(d, sparseImageFloat32AtomicMinMax);
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_FEATURES_KHR: {
      // Subgroup operations always see exactly the active lanes, so shaders that rely on
      // uniform control flow being kept (SPV_KHR_subgroup_uniform_control_flow) run as written.
      auto* d = reinterpret_cast<VkPhysicalDeviceShaderSubgroupUniformControlFlowFeaturesKHR*>(s);
      d->shaderSubgroupUniformControlFlow = VK_TRUE;
      return VKSIM_MEMBERS_END(d, shaderSubgroupUniformControlFlow);
    }
    default:
      return 0;  // a Vulkan enum, not ours: structures vksim does not know are left alone
  }
}

void PhysicalDevice::FillFeatures2(VkPhysicalDeviceFeatures2* features) const {
  features->features = features_;
  for (auto* s = static_cast<VkBaseOutStructure*>(features->pNext); s != nullptr; s = s->pNext) {
    FillFeatureStruct(s);
  }
}

bool PhysicalDevice::SupportsRequestedFeatures(const VkDeviceCreateInfo& info,
                                               std::string* missing) const {
  // Every feature structure is a header followed only by VkBool32 members, so a request is
  // supported when no member is set that our own filled copy leaves clear.
  auto check = [&](const VkBool32* wanted, const VkBool32* have, size_t count, const char* what) {
    for (size_t i = 0; i < count; ++i) {
      if (wanted[i] && !have[i]) {
        *missing = std::string(what) + " member " + std::to_string(i);
        return false;
      }
    }
    return true;
  };
  constexpr size_t kBoolCount = sizeof(VkPhysicalDeviceFeatures) / sizeof(VkBool32);
  const VkPhysicalDeviceFeatures* core = info.pEnabledFeatures;
  for (auto* s = static_cast<const VkBaseInStructure*>(info.pNext); s != nullptr; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2) {
      core = &reinterpret_cast<const VkPhysicalDeviceFeatures2*>(s)->features;
      continue;
    }
    alignas(8) unsigned char ours[1024] = {};
    auto* own = reinterpret_cast<VkBaseOutStructure*>(ours);
    own->sType = s->sType;
    size_t size = FillFeatureStruct(own);
    if (size == 0) continue;
    constexpr size_t kHeader = sizeof(VkBaseOutStructure);
    if (!check(reinterpret_cast<const VkBool32*>(reinterpret_cast<const unsigned char*>(s) + kHeader),
               reinterpret_cast<const VkBool32*>(ours + kHeader), (size - kHeader) / sizeof(VkBool32),
               ("feature structure sType " + std::to_string(s->sType)).c_str())) {
      return false;
    }
  }
  if (core != nullptr &&
      !check(reinterpret_cast<const VkBool32*>(core), reinterpret_cast<const VkBool32*>(&features_),
             kBoolCount, "VkPhysicalDeviceFeatures")) {
    return false;
  }
  return true;
}

void PhysicalDevice::FillProperties2(VkPhysicalDeviceProperties2* properties) const {
  properties->properties = properties_;
  const auto& p11 = vulkan11_properties_;
  const auto& p12 = vulkan12_properties_;
  const auto& p13 = vulkan13_properties_;
  for (auto* s = static_cast<VkBaseOutStructure*>(properties->pNext); s != nullptr; s = s->pNext) {
    switch (s->sType) {
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceVulkan11Properties*>(s);
        void* next = d->pNext;
        *d = p11;
        d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES;
        d->pNext = next;
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceVulkan12Properties*>(s);
        void* next = d->pNext;
        *d = p12;
        d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES;
        d->pNext = next;
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceVulkan13Properties*>(s);
        void* next = d->pNext;
        *d = p13;
        d->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES;
        d->pNext = next;
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ID_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceIDProperties*>(s);
        std::memcpy(d->deviceUUID, p11.deviceUUID, VK_UUID_SIZE);
        std::memcpy(d->driverUUID, p11.driverUUID, VK_UUID_SIZE);
        std::memcpy(d->deviceLUID, p11.deviceLUID, VK_LUID_SIZE);
        VKSIM_COPY(d, p11, deviceNodeMask);
        VKSIM_COPY(d, p11, deviceLUIDValid);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceSubgroupProperties*>(s);
        VKSIM_COPY(d, p11, subgroupSize);
        d->supportedStages = p11.subgroupSupportedStages;
        d->supportedOperations = p11.subgroupSupportedOperations;
        d->quadOperationsInAllStages = p11.subgroupQuadOperationsInAllStages;
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_POINT_CLIPPING_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDevicePointClippingProperties*>(s);
        VKSIM_COPY(d, p11, pointClippingBehavior);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceMultiviewProperties*>(s);
        VKSIM_COPY(d, p11, maxMultiviewViewCount);
        VKSIM_COPY(d, p11, maxMultiviewInstanceIndex);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROTECTED_MEMORY_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceProtectedMemoryProperties*>(s);
        VKSIM_COPY(d, p11, protectedNoFault);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceMaintenance3Properties*>(s);
        VKSIM_COPY(d, p11, maxPerSetDescriptors);
        VKSIM_COPY(d, p11, maxMemoryAllocationSize);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceDriverProperties*>(s);
        VKSIM_COPY(d, p12, driverID);
        std::memcpy(d->driverName, p12.driverName, VK_MAX_DRIVER_NAME_SIZE);
        std::memcpy(d->driverInfo, p12.driverInfo, VK_MAX_DRIVER_INFO_SIZE);
        VKSIM_COPY(d, p12, conformanceVersion);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceFloatControlsProperties*>(s);
        VKSIM_COPY(d, p12, denormBehaviorIndependence);
        VKSIM_COPY(d, p12, roundingModeIndependence);
        VKSIM_COPY(d, p12, shaderSignedZeroInfNanPreserveFloat16);
        VKSIM_COPY(d, p12, shaderSignedZeroInfNanPreserveFloat32);
        VKSIM_COPY(d, p12, shaderSignedZeroInfNanPreserveFloat64);
        VKSIM_COPY(d, p12, shaderDenormPreserveFloat16);
        VKSIM_COPY(d, p12, shaderDenormPreserveFloat32);
        VKSIM_COPY(d, p12, shaderDenormPreserveFloat64);
        VKSIM_COPY(d, p12, shaderRoundingModeRTEFloat16);
        VKSIM_COPY(d, p12, shaderRoundingModeRTEFloat32);
        VKSIM_COPY(d, p12, shaderRoundingModeRTEFloat64);
        break;  // flush-to-zero and round-toward-zero stay false
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DESCRIPTOR_INDEXING_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceDescriptorIndexingProperties*>(s);
        VKSIM_COPY(d, p12, maxUpdateAfterBindDescriptorsInAllPools);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindUniformBuffers);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindStorageBuffers);
        VKSIM_COPY(d, p12, maxPerStageUpdateAfterBindResources);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindUniformBuffers);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindUniformBuffersDynamic);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindStorageBuffers);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindStorageBuffersDynamic);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindSamplers);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindSampledImages);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindStorageImages);
        VKSIM_COPY(d, p12, maxPerStageDescriptorUpdateAfterBindInputAttachments);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindSamplers);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindSampledImages);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindStorageImages);
        VKSIM_COPY(d, p12, maxDescriptorSetUpdateAfterBindInputAttachments);
        VKSIM_COPY(d, p12, robustBufferAccessUpdateAfterBind);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_STENCIL_RESOLVE_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceDepthStencilResolveProperties*>(s);
        VKSIM_COPY(d, p12, supportedDepthResolveModes);
        VKSIM_COPY(d, p12, supportedStencilResolveModes);
        VKSIM_COPY(d, p12, independentResolveNone);
        VKSIM_COPY(d, p12, independentResolve);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SAMPLER_FILTER_MINMAX_PROPERTIES:
        break;  // no min/max filtering: nothing to report
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TIMELINE_SEMAPHORE_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceTimelineSemaphoreProperties*>(s);
        VKSIM_COPY(d, p12, maxTimelineSemaphoreValueDifference);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_SIZE_CONTROL_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceSubgroupSizeControlProperties*>(s);
        VKSIM_COPY(d, p13, minSubgroupSize);
        VKSIM_COPY(d, p13, maxSubgroupSize);
        VKSIM_COPY(d, p13, maxComputeWorkgroupSubgroups);
        VKSIM_COPY(d, p13, requiredSubgroupSizeStages);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_INLINE_UNIFORM_BLOCK_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceInlineUniformBlockProperties*>(s);
        VKSIM_COPY(d, p13, maxInlineUniformBlockSize);
        VKSIM_COPY(d, p13, maxPerStageDescriptorInlineUniformBlocks);
        VKSIM_COPY(d, p13, maxPerStageDescriptorUpdateAfterBindInlineUniformBlocks);
        VKSIM_COPY(d, p13, maxDescriptorSetInlineUniformBlocks);
        VKSIM_COPY(d, p13, maxDescriptorSetUpdateAfterBindInlineUniformBlocks);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_INTEGER_DOT_PRODUCT_PROPERTIES: {
        // Every form runs, none faster than the multiply-adds a shader would write itself, so
        // no "Accelerated" member is true (p13 holds them all VK_FALSE).
        auto* d = reinterpret_cast<VkPhysicalDeviceShaderIntegerDotProductProperties*>(s);
        constexpr size_t kFirst = offsetof(VkPhysicalDeviceShaderIntegerDotProductProperties,
                                           integerDotProduct8BitUnsignedAccelerated);
        constexpr size_t kEnd = VKSIM_MEMBERS_END(d, integerDotProductAccumulatingSaturating64BitMixedSignednessAccelerated);
        std::memcpy(reinterpret_cast<unsigned char*>(d) + kFirst, &p13.integerDotProduct8BitUnsignedAccelerated, kEnd - kFirst);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TEXEL_BUFFER_ALIGNMENT_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceTexelBufferAlignmentProperties*>(s);
        VKSIM_COPY(d, p13, storageTexelBufferOffsetAlignmentBytes);
        VKSIM_COPY(d, p13, uniformTexelBufferOffsetAlignmentBytes);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES: {
        auto* d = reinterpret_cast<VkPhysicalDeviceMaintenance4Properties*>(s);
        VKSIM_COPY(d, p13, maxBufferSize);
        break;
      }
      case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PUSH_DESCRIPTOR_PROPERTIES_KHR: {
        auto* d = reinterpret_cast<VkPhysicalDevicePushDescriptorPropertiesKHR*>(s);
        d->maxPushDescriptors = 32;
        break;
      }
      default:
        break;  // a Vulkan enum: unknown structures are left as the application zeroed them
    }
  }
}
#undef VKSIM_COPY
#undef VKSIM_MEMBERS_END

void PhysicalDevice::FillQueueFamilies(uint32_t* count, VkQueueFamilyProperties2* families) const {
  VkQueueFamilyProperties props[kQueueFamilyCount] = {};
  props[0].queueFlags = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT | VK_QUEUE_TRANSFER_BIT;
  props[1].queueFlags = VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < kQueueFamilyCount; ++i) {
    props[i].queueCount = kQueuesPerFamily[i];
    props[i].timestampValidBits = 64;
    props[i].minImageTransferGranularity = {1, 1, 1};
  }
  if (families == nullptr) {
    *count = kQueueFamilyCount;
    return;
  }
  *count = std::min(*count, kQueueFamilyCount);
  for (uint32_t i = 0; i < *count; ++i) families[i].queueFamilyProperties = props[i];
}

// --- Commands -----------------------------------------------------------------------------

void vkGetPhysicalDeviceFeatures(VkPhysicalDevice physicalDevice,
                                 VkPhysicalDeviceFeatures* pFeatures) {
  *pFeatures = FromHandle<PhysicalDevice>(physicalDevice)->features();
}

void vkGetPhysicalDeviceFeatures2(VkPhysicalDevice physicalDevice,
                                  VkPhysicalDeviceFeatures2* pFeatures) {
  FromHandle<PhysicalDevice>(physicalDevice)->FillFeatures2(pFeatures);
}

void vkGetPhysicalDeviceProperties(VkPhysicalDevice physicalDevice,
                                   VkPhysicalDeviceProperties* pProperties) {
  *pProperties = FromHandle<PhysicalDevice>(physicalDevice)->properties();
}

void vkGetPhysicalDeviceProperties2(VkPhysicalDevice physicalDevice,
                                    VkPhysicalDeviceProperties2* pProperties) {
  FromHandle<PhysicalDevice>(physicalDevice)->FillProperties2(pProperties);
}

void vkGetPhysicalDeviceQueueFamilyProperties(VkPhysicalDevice physicalDevice,
                                              uint32_t* pQueueFamilyPropertyCount,
                                              VkQueueFamilyProperties* pQueueFamilyProperties) {
  VkQueueFamilyProperties2 families[kQueueFamilyCount] = {};
  uint32_t count = kQueueFamilyCount;
  FromHandle<PhysicalDevice>(physicalDevice)->FillQueueFamilies(&count, families);
  if (pQueueFamilyProperties == nullptr) {
    *pQueueFamilyPropertyCount = count;
    return;
  }
  *pQueueFamilyPropertyCount = std::min(*pQueueFamilyPropertyCount, count);
  for (uint32_t i = 0; i < *pQueueFamilyPropertyCount; ++i) {
    pQueueFamilyProperties[i] = families[i].queueFamilyProperties;
  }
}

void vkGetPhysicalDeviceQueueFamilyProperties2(VkPhysicalDevice physicalDevice,
                                               uint32_t* pQueueFamilyPropertyCount,
                                               VkQueueFamilyProperties2* pQueueFamilyProperties) {
  FromHandle<PhysicalDevice>(physicalDevice)
      ->FillQueueFamilies(pQueueFamilyPropertyCount, pQueueFamilyProperties);
}

void vkGetPhysicalDeviceMemoryProperties(VkPhysicalDevice physicalDevice,
                                         VkPhysicalDeviceMemoryProperties* pMemoryProperties) {
  *pMemoryProperties = FromHandle<PhysicalDevice>(physicalDevice)->memory_properties();
}

void vkGetPhysicalDeviceMemoryProperties2(VkPhysicalDevice physicalDevice,
                                          VkPhysicalDeviceMemoryProperties2* pMemoryProperties) {
  pMemoryProperties->memoryProperties =
      FromHandle<PhysicalDevice>(physicalDevice)->memory_properties();
}

void vkGetPhysicalDeviceExternalBufferProperties(VkPhysicalDevice,
                                                 const VkPhysicalDeviceExternalBufferInfo*,
                                                 VkExternalBufferProperties* pProperties) {
  pProperties->externalMemoryProperties = {};  // no external memory handle types
}

void vkGetPhysicalDeviceExternalFenceProperties(VkPhysicalDevice,
                                                const VkPhysicalDeviceExternalFenceInfo*,
                                                VkExternalFenceProperties* pProperties) {
  pProperties->exportFromImportedHandleTypes = 0;
  pProperties->compatibleHandleTypes = 0;
  pProperties->externalFenceFeatures = 0;
}

void vkGetPhysicalDeviceExternalSemaphoreProperties(VkPhysicalDevice,
                                                    const VkPhysicalDeviceExternalSemaphoreInfo*,
                                                    VkExternalSemaphoreProperties* pProperties) {
  pProperties->exportFromImportedHandleTypes = 0;
  pProperties->compatibleHandleTypes = 0;
  pProperties->externalSemaphoreFeatures = 0;
}

VkResult vkGetPhysicalDeviceToolProperties(VkPhysicalDevice, uint32_t* pToolCount,
                                           VkPhysicalDeviceToolProperties*) {
  *pToolCount = 0;  // the driver itself is not a tool; layers add their own entries
  return VK_SUCCESS;
}

VkResult vkEnumerateDeviceExtensionProperties(VkPhysicalDevice, const char* pLayerName,
                                              uint32_t* pPropertyCount,
                                              VkExtensionProperties* pProperties) {
  if (pLayerName != nullptr) return VK_ERROR_LAYER_NOT_PRESENT;
  return Enumerate(PhysicalDevice::DeviceExtensions(), pPropertyCount, pProperties);
}

VkResult vkEnumerateDeviceLayerProperties(VkPhysicalDevice, uint32_t* pPropertyCount,
                                          VkLayerProperties*) {
  *pPropertyCount = 0;
  return VK_SUCCESS;
}

}  // namespace vksim::icd
