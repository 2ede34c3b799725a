// Runs every tests/cases/<family>/<name>.case through the real Vulkan loader and whichever
// driver VK_DRIVER_FILES selects (vksim by default, lavapipe to validate the suite itself).
// Each case becomes one gtest per workgroup shape, registered at start-up under the suite
// name <family>, so ctest can run one family per entry with --gtest_filter=<family>.*.
// Per test: compile the shader (glslangValidator or spirv-as, then spirv-val; results cached
// by content hash), build buffers and a compute pipeline, dispatch once, and compare every
// expectation block that applies to this subgroup size and shape. The expected values come
// from the case file (hand-written or produced by gen/*.py), never from a driver.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "case_file.h"

namespace vksim::cases {
namespace {

namespace fs = std::filesystem;

std::string EnvOr(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

#define VK_CHECK(expr)                                                           \
  do {                                                                           \
    const VkResult vk_check_result = (expr);                                     \
    ASSERT_EQ(vk_check_result, VK_SUCCESS) << #expr " returned " << vk_check_result; \
  } while (0)

// ---------------------------------------------------------------------------------------------
// The device, created once per process with every optional feature the cases may require.

enum class Driver { kVksim, kLavapipe, kOther };

struct Device {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  Driver driver = Driver::kOther;
  std::string name;
  uint32_t subgroup_size = 0;
  VkSubgroupFeatureFlags subgroup_ops = 0;
  VkPhysicalDeviceMemoryProperties memory{};
  std::map<std::string, bool> features;  // requirement keyword -> supported and enabled
  PFN_vkGetBufferDeviceAddress get_buffer_address = nullptr;
  std::string setup_error;
};

Device* g_device = nullptr;

bool HasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::string CreateDevice(Device& d) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vksim_case_runner";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  if (VkResult r = vkCreateInstance(&instance_info, nullptr, &d.instance); r != VK_SUCCESS) {
    return "vkCreateInstance failed (" + std::to_string(r) + "); is VK_DRIVER_FILES set?";
  }
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(d.instance, &count, nullptr);
  if (count == 0) return "no physical device (VK_DRIVER_FILES=" + EnvOr("VK_DRIVER_FILES", "") + ")";
  std::vector<VkPhysicalDevice> physicals(count);
  vkEnumeratePhysicalDevices(d.instance, &count, physicals.data());
  d.physical = physicals[0];

  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(d.physical, &props);
  d.name = props.properties.deviceName;
  d.driver = d.name.find("vksim") != std::string::npos      ? Driver::kVksim
             : d.name.find("llvmpipe") != std::string::npos ? Driver::kLavapipe
                                                            : Driver::kOther;
  d.subgroup_size = subgroup.subgroupSize;
  d.subgroup_ops = subgroup.supportedOperations;
  vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memory);
  const uint32_t api = props.properties.apiVersion;

  vkEnumerateDeviceExtensionProperties(d.physical, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> available(count);
  vkEnumerateDeviceExtensionProperties(d.physical, nullptr, &count, available.data());

  // Each optional feature struct is chained when the device's version has it in core or the
  // device exposes its extension (which is then enabled). Everything reported is enabled.
  std::vector<const char*> extensions;
  void* chain = nullptr;
  auto offer = [&](auto& feature_struct, uint32_t core_version, const char* extension) {
    const bool in_core = api >= core_version;
    const bool has_ext = extension && HasExtension(available, extension);
    if (!in_core && !has_ext) return false;
    if (!in_core) extensions.push_back(extension);
    feature_struct.pNext = chain;
    chain = &feature_struct;
    return true;
  };
  VkPhysicalDevice16BitStorageFeatures storage16{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES};
  VkPhysicalDevice8BitStorageFeatures storage8{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_8BIT_STORAGE_FEATURES};
  VkPhysicalDeviceShaderFloat16Int8Features float16_int8{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES};
  VkPhysicalDeviceScalarBlockLayoutFeatures scalar{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SCALAR_BLOCK_LAYOUT_FEATURES};
  VkPhysicalDeviceShaderAtomicInt64Features atomic64{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_INT64_FEATURES};
  VkPhysicalDeviceShaderSubgroupExtendedTypesFeatures subgroup_types{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_SUBGROUP_EXTENDED_TYPES_FEATURES};
  VkPhysicalDeviceBufferDeviceAddressFeatures bda{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES};
  const bool has_storage16 = offer(storage16, VK_API_VERSION_1_1, VK_KHR_16BIT_STORAGE_EXTENSION_NAME);
  const bool has_storage8 = offer(storage8, VK_API_VERSION_1_2, VK_KHR_8BIT_STORAGE_EXTENSION_NAME);
  const bool has_f16i8 = offer(float16_int8, VK_API_VERSION_1_2, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  const bool has_scalar = offer(scalar, VK_API_VERSION_1_2, VK_EXT_SCALAR_BLOCK_LAYOUT_EXTENSION_NAME);
  const bool has_atomic64 = offer(atomic64, VK_API_VERSION_1_2, VK_KHR_SHADER_ATOMIC_INT64_EXTENSION_NAME);
  const bool has_sg_types = offer(subgroup_types, VK_API_VERSION_1_2, VK_KHR_SHADER_SUBGROUP_EXTENDED_TYPES_EXTENSION_NAME);
  const bool has_bda = offer(bda, VK_API_VERSION_1_2, VK_KHR_BUFFER_DEVICE_ADDRESS_EXTENSION_NAME);
  // Float atomics exist only as extensions (never core).
  VkPhysicalDeviceShaderAtomicFloatFeaturesEXT atomic_float{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_FEATURES_EXT};
  VkPhysicalDeviceShaderAtomicFloat2FeaturesEXT atomic_float2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_2_FEATURES_EXT};
  const bool has_atomic_float = offer(atomic_float, UINT32_MAX, VK_EXT_SHADER_ATOMIC_FLOAT_EXTENSION_NAME);
  const bool has_atomic_float2 = offer(atomic_float2, UINT32_MAX, VK_EXT_SHADER_ATOMIC_FLOAT_2_EXTENSION_NAME);
  VkPhysicalDeviceVariablePointersFeatures variable_pointers{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VARIABLE_POINTERS_FEATURES};
  VkPhysicalDeviceZeroInitializeWorkgroupMemoryFeatures zero_init{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ZERO_INITIALIZE_WORKGROUP_MEMORY_FEATURES};
  VkPhysicalDeviceShaderIntegerDotProductFeatures dot_product{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_INTEGER_DOT_PRODUCT_FEATURES};
  VkPhysicalDeviceWorkgroupMemoryExplicitLayoutFeaturesKHR explicit_layout{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_FEATURES_KHR};
  const bool has_variable_pointers = offer(variable_pointers, VK_API_VERSION_1_1, VK_KHR_VARIABLE_POINTERS_EXTENSION_NAME);
  const bool has_zero_init = offer(zero_init, VK_API_VERSION_1_3, VK_KHR_ZERO_INITIALIZE_WORKGROUP_MEMORY_EXTENSION_NAME);
  const bool has_dot_product = offer(dot_product, VK_API_VERSION_1_3, VK_KHR_SHADER_INTEGER_DOT_PRODUCT_EXTENSION_NAME);
  const bool has_explicit_layout = offer(explicit_layout, UINT32_MAX, VK_KHR_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_EXTENSION_NAME);
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, chain};
  vkGetPhysicalDeviceFeatures2(d.physical, &features);
  // Capture-replay needs extra setup we never do.
  bda.bufferDeviceAddressCaptureReplay = VK_FALSE;
  bda.bufferDeviceAddressMultiDevice = VK_FALSE;

  auto& f = d.features;
  const auto& core = features.features;
  f["int64"] = core.shaderInt64;
  f["int16"] = core.shaderInt16;
  f["float64"] = core.shaderFloat64;
  f["storage16"] = has_storage16 && storage16.storageBuffer16BitAccess;
  f["uniform16"] = has_storage16 && storage16.uniformAndStorageBuffer16BitAccess;
  f["push16"] = has_storage16 && storage16.storagePushConstant16;
  f["storage8"] = has_storage8 && storage8.storageBuffer8BitAccess;
  f["uniform8"] = has_storage8 && storage8.uniformAndStorageBuffer8BitAccess;
  f["push8"] = has_storage8 && storage8.storagePushConstant8;
  f["float16"] = has_f16i8 && float16_int8.shaderFloat16;
  f["int8"] = has_f16i8 && float16_int8.shaderInt8;
  f["scalar_layout"] = has_scalar && scalar.scalarBlockLayout;
  f["atomic_int64"] = has_atomic64 && atomic64.shaderBufferInt64Atomics;
  f["shared_atomic_int64"] = has_atomic64 && atomic64.shaderSharedInt64Atomics;
  f["subgroup_extended_types"] = has_sg_types && subgroup_types.shaderSubgroupExtendedTypes;
  f["buffer_device_address"] = has_bda && bda.bufferDeviceAddress;
  f["atomic_float_add"] = has_atomic_float && atomic_float.shaderBufferFloat32AtomicAdd;
  f["shared_atomic_float_add"] = has_atomic_float && atomic_float.shaderSharedFloat32AtomicAdd;
  f["atomic_float_minmax"] = has_atomic_float2 && atomic_float2.shaderBufferFloat32AtomicMinMax;
  f["variable_pointers_storage_buffer"] = has_variable_pointers && variable_pointers.variablePointersStorageBuffer;
  f["variable_pointers"] = has_variable_pointers && variable_pointers.variablePointers;
  f["zero_initialize_workgroup_memory"] = has_zero_init && zero_init.shaderZeroInitializeWorkgroupMemory;
  f["integer_dot_product"] = has_dot_product && dot_product.shaderIntegerDotProduct;
  f["workgroup_explicit_layout"] = has_explicit_layout && explicit_layout.workgroupMemoryExplicitLayout;
  f["workgroup_explicit_layout_scalar"] =
      has_explicit_layout && explicit_layout.workgroupMemoryExplicitLayoutScalarBlockLayout;
  f["workgroup_explicit_layout_8bit"] = has_explicit_layout && explicit_layout.workgroupMemoryExplicitLayout8BitAccess;
  f["workgroup_explicit_layout_16bit"] = has_explicit_layout && explicit_layout.workgroupMemoryExplicitLayout16BitAccess;
  f["shared_atomic_float_minmax"] = has_atomic_float2 && atomic_float2.shaderSharedFloat32AtomicMinMax;
  f["atomic_float64_minmax"] = has_atomic_float2 && atomic_float2.shaderBufferFloat64AtomicMinMax;
  f["shared_atomic_float64_minmax"] = has_atomic_float2 && atomic_float2.shaderSharedFloat64AtomicMinMax;
  f["atomic_float64_add"] = has_atomic_float && atomic_float.shaderBufferFloat64AtomicAdd;
  f["shared_atomic_float64_add"] = has_atomic_float && atomic_float.shaderSharedFloat64AtomicAdd;
  f["atomic_float_exchange"] = has_atomic_float && atomic_float.shaderBufferFloat32Atomics;
  f["shared_atomic_float_exchange"] = has_atomic_float && atomic_float.shaderSharedFloat32Atomics;
  f["atomic_float64_exchange"] = has_atomic_float && atomic_float.shaderBufferFloat64Atomics;
  f["shared_atomic_float64_exchange"] = has_atomic_float && atomic_float.shaderSharedFloat64Atomics;
  const bool compute_subgroups = (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0;
  auto op = [&](VkSubgroupFeatureFlagBits bit) { return compute_subgroups && (d.subgroup_ops & bit) != 0; };
  f["subgroup_basic"] = op(VK_SUBGROUP_FEATURE_BASIC_BIT);
  f["subgroup_vote"] = op(VK_SUBGROUP_FEATURE_VOTE_BIT);
  f["subgroup_arithmetic"] = op(VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
  f["subgroup_ballot"] = op(VK_SUBGROUP_FEATURE_BALLOT_BIT);
  f["subgroup_shuffle"] = op(VK_SUBGROUP_FEATURE_SHUFFLE_BIT);
  f["subgroup_shuffle_relative"] = op(VK_SUBGROUP_FEATURE_SHUFFLE_RELATIVE_BIT);
  f["subgroup_clustered"] = op(VK_SUBGROUP_FEATURE_CLUSTERED_BIT);
  f["subgroup_quad"] = op(VK_SUBGROUP_FEATURE_QUAD_BIT);

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d.physical, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(d.physical, &family_count, families.data());
  d.queue_family = family_count;
  for (uint32_t i = 0; i < family_count; ++i) {
    if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
      d.queue_family = i;
      break;
    }
  }
  if (d.queue_family == family_count) return "no compute queue";
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = d.queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  device_info.ppEnabledExtensionNames = extensions.data();
  if (VkResult r = vkCreateDevice(d.physical, &device_info, nullptr, &d.device); r != VK_SUCCESS) {
    return "vkCreateDevice failed (" + std::to_string(r) + ")";
  }
  vkGetDeviceQueue(d.device, d.queue_family, 0, &d.queue);
  if (f["buffer_device_address"]) {
    // Through vkGetDeviceProcAddr: a 1.1 device exposes only the KHR spelling.
    auto get = vkGetDeviceProcAddr(d.device, api >= VK_API_VERSION_1_2 ? "vkGetBufferDeviceAddress"
                                                                       : "vkGetBufferDeviceAddressKHR");
    d.get_buffer_address = reinterpret_cast<PFN_vkGetBufferDeviceAddress>(get);
  }
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = d.queue_family;
  if (vkCreateCommandPool(d.device, &pool_info, nullptr, &d.pool) != VK_SUCCESS) {
    return "vkCreateCommandPool failed";
  }
  return "";
}

class DeviceEnvironment : public testing::Environment {
 public:
  void SetUp() override {
    g_device = new Device;
    g_device->setup_error = CreateDevice(*g_device);
    if (g_device->setup_error.empty()) {
      std::printf("[case_runner] device '%s', subgroup size %u\n", g_device->name.c_str(),
                  g_device->subgroup_size);
    }
  }
  void TearDown() override {
    if (g_device->pool) vkDestroyCommandPool(g_device->device, g_device->pool, nullptr);
    if (g_device->device) vkDestroyDevice(g_device->device, nullptr);
    if (g_device->instance) vkDestroyInstance(g_device->instance, nullptr);
    delete g_device;
    g_device = nullptr;
  }
};

// ---------------------------------------------------------------------------------------------
// Shader compilation through the command-line tools, cached by content hash so the three
// subgroup-size runs of a family compile each shader once.

uint64_t Fnv1a(const std::string& text) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Returns "" on success, else the tool's diagnostics.
std::string CompileCase(const Case& c, std::vector<uint32_t>& words) {
  const bool glsl = c.language == ShaderLanguage::kGlsl;
  auto required = [&](const char* feature) {
    return std::find(c.requires_features.begin(), c.requires_features.end(), feature) != c.requires_features.end();
  };
  const bool scalar = required("scalar_layout");
  const bool workgroup_scalar = required("workgroup_explicit_layout_scalar");
  const std::string key = std::string(glsl ? "glsl" : "spvasm") + c.target_env + c.entry_point +
                          c.source;
  const fs::path cache_dir = EnvOr("VKSIM_CASES_CACHE", VKSIM_CASES_CACHE_DIR);
  fs::create_directories(cache_dir);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a(key)));
  const fs::path spv = cache_dir / (std::string(hex) + ".spv");
  if (!fs::exists(spv)) {
    const fs::path stem = cache_dir / (std::string(hex) + "." + std::to_string(::getpid()));
    const fs::path src = stem.string() + (glsl ? ".comp" : ".spvasm");
    const fs::path tmp = stem.string() + ".spv";
    const fs::path log = stem.string() + ".log";
    std::ofstream(src) << c.source;
    std::string compile =
        glsl ? Quote(VKSIM_GLSLANG) + " --quiet --target-env " + c.target_env + " -S comp -o " +
                   Quote(tmp) + " " + Quote(src)
             : Quote(VKSIM_SPIRV_AS) + " --target-env " + c.target_env + " -o " + Quote(tmp) +
                   " " + Quote(src);
    // Every module the suite runs passes spirv-val (STYLE.md, Tests).
    std::string validate = Quote(VKSIM_SPIRV_VAL) + " --target-env " + c.target_env +
                           (scalar ? " --scalar-block-layout " : " ") +
                           (workgroup_scalar ? "--workgroup-scalar-block-layout " : "") + Quote(tmp);
    const std::string command = "{ " + compile + " && " + validate + "; } > " + Quote(log) + " 2>&1";
    const int status = std::system(command.c_str());
    const std::string output = ReadFile(log);
    fs::remove(src);
    fs::remove(log);
    if (status != 0) {
      fs::remove(tmp);
      return "shader build failed:\n" + output;
    }
    fs::rename(tmp, spv);  // atomic: concurrent ctest entries never see half a file
  }
  const std::string binary = ReadFile(spv);
  words.resize(binary.size() / 4);
  std::memcpy(words.data(), binary.data(), words.size() * 4);
  return "";
}

// ---------------------------------------------------------------------------------------------
// Comparison.

double DecodeFloat(ScalarType type, const uint8_t* p) {
  switch (type) {
    case ScalarType::kFloat16: {
      uint16_t bits;
      std::memcpy(&bits, p, 2);
      return HalfToDouble(bits);
    }
    case ScalarType::kFloat32: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    default: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
  }
}

int64_t DecodeInt(ScalarType type, const uint8_t* p) {
  uint64_t bits = 0;
  std::memcpy(&bits, p, SizeOf(type));
  const size_t width = SizeOf(type) * 8;
  const bool is_signed = type == ScalarType::kInt8 || type == ScalarType::kInt16 ||
                         type == ScalarType::kInt32 || type == ScalarType::kInt64;
  if (is_signed && width < 64 && (bits >> (width - 1)) & 1) bits |= ~uint64_t{0} << width;
  return static_cast<int64_t>(bits);
}

// Spacing of the floats of `type` around `value` (the ULP of the expectation).
double UlpOf(ScalarType type, double value) {
  const int mantissa_bits = type == ScalarType::kFloat16 ? 10 : type == ScalarType::kFloat32 ? 23 : 52;
  const int min_exponent = type == ScalarType::kFloat16 ? -14 : type == ScalarType::kFloat32 ? -126 : -1022;
  int exponent = 0;
  std::frexp(value, &exponent);  // value = m * 2^exponent, 0.5 <= |m| < 1
  return std::ldexp(1.0, std::max(exponent - 1, min_exponent) - mantissa_bits);
}

bool FloatMatches(ScalarType type, double expected, double actual, const Tolerance& tol) {
  if (std::isnan(expected)) return std::isnan(actual);
  if (std::isnan(actual)) return false;
  if (expected == actual) return true;  // -0 and +0 compare equal on purpose
  if (std::isinf(expected) || std::isinf(actual)) return false;
  const double diff = std::fabs(expected - actual);
  if (tol.abs > 0 && diff <= tol.abs) return true;
  return tol.ulp > 0 && diff <= tol.ulp * UlpOf(type, expected);
}

std::string FormatValue(ScalarType type, const uint8_t* p) {
  char text[64];
  if (IsFloat(type)) {
    uint64_t bits = 0;
    std::memcpy(&bits, p, SizeOf(type));
    std::snprintf(text, sizeof text, "%.9g (0x%llx)", DecodeFloat(type, p), static_cast<unsigned long long>(bits));
  } else if (type == ScalarType::kUint64 || type == ScalarType::kUint32 || type == ScalarType::kUint16 ||
             type == ScalarType::kUint8) {
    std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(DecodeInt(type, p)) &
                                                 (SizeOf(type) == 8 ? ~0ull : (1ull << (SizeOf(type) * 8)) - 1));
  } else {
    std::snprintf(text, sizeof text, "%lld", static_cast<long long>(DecodeInt(type, p)));
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
// One test: a case at one workgroup shape.

struct Resources {
  VkDevice device = VK_NULL_HANDLE;
  std::vector<VkBuffer> buffers;
  std::vector<VkDeviceMemory> memories;
  VkShaderModule module = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  ~Resources() {
    if (!device) return;
    if (fence) vkDestroyFence(device, fence, nullptr);
    if (command_buffer) vkFreeCommandBuffers(device, g_device->pool, 1, &command_buffer);
    if (descriptor_pool) vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
    if (pipeline_layout) vkDestroyPipelineLayout(device, pipeline_layout, nullptr);
    if (set_layout) vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    if (module) vkDestroyShaderModule(device, module, nullptr);
    for (VkBuffer b : buffers) vkDestroyBuffer(device, b, nullptr);
    for (VkDeviceMemory m : memories) vkFreeMemory(device, m, nullptr);
  }
};

// The dual-path suite (VKSIM_EXECUTOR=ptx, tests/cases/ptx_path_known.txt): cases the PTX path
// cannot run yet, "<family>.<case> refused: <reason>" (pipeline creation must fail: when it
// succeeds, the entry is stale and the test fails) or "<family>.<case> differs: <reason>"
// (skipped with the reason). Empty unless VKSIM_CASES_PTX_KNOWN names the list.
struct PtxKnown {
  bool refused = false;
  std::string reason;
};
const std::map<std::string, PtxKnown>& PtxKnownCases() {
  static const std::map<std::string, PtxKnown> known = [] {
    std::map<std::string, PtxKnown> out;
    const char* path = std::getenv("VKSIM_CASES_PTX_KNOWN");
    if (path == nullptr || *path == '\0') return out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const size_t space = line.find(' ');
      const size_t colon = line.find(':', space);
      if (space == std::string::npos || colon == std::string::npos) continue;
      PtxKnown k;
      k.refused = line.compare(space + 1, colon - space - 1, "refused") == 0;
      k.reason = line.substr(std::min(line.size(), colon + 2));
      out[line.substr(0, space)] = k;
    }
    return out;
  }();
  return known;
}

class CaseTest : public testing::Test {
 public:
  CaseTest(std::shared_ptr<const Case> test_case, std::optional<Dim3> shape)
      : case_(std::move(test_case)), shape_(shape) {}
  void TestBody() override;

 private:
  void Run(const std::vector<uint32_t>& words, Resources& r, std::vector<void*>& mapped);
  std::shared_ptr<const Case> case_;
  std::optional<Dim3> shape_;
};

const char* DriverName(Driver driver) {
  switch (driver) {
    case Driver::kVksim: return "vksim";
    case Driver::kLavapipe: return "lavapipe";
    case Driver::kOther: return "other";
  }
  return "?";
}

// VKSIM_CASES_DUMP=<folder>: every buffer each test's dispatch left, byte for byte, in
// <folder>/<family>.<case>.bin, so that two runs (say with VKSIM_REGISTER_REUSE on and off) can
// be compared for bit-identical results (compare_runs.cmake). Cases whose buffers hold device
// addresses are left out: those are host addresses, different in every run.
void DumpBuffers(const Case& c, const std::vector<void*>& mapped) {
  const char* folder = std::getenv("VKSIM_CASES_DUMP");
  if (folder == nullptr || *folder == '\0' || !c.address_patches.empty()) return;
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '_') ch = '_';
  }
  std::ofstream out(fs::path(folder) / (name + ".bin"), std::ios::binary);
  for (size_t i = 0; i < c.buffers.size() && i < mapped.size(); ++i) {
    out.write(static_cast<const char*>(mapped[i]), static_cast<std::streamsize>(c.buffers[i].size));
  }
}

void CaseTest::TestBody() {
  ASSERT_NE(g_device, nullptr);
  ASSERT_EQ(g_device->setup_error, "");
  const Case& c = *case_;
  // Build (and spirv-val) first, so even a case this driver skips proves its shader is valid.
  std::vector<uint32_t> words;
  const std::string compile_error = CompileCase(c, words);
  ASSERT_EQ(compile_error, "") << c.path;
  if (c.vksim_only_reason && g_device->driver != Driver::kVksim) {
    GTEST_SKIP() << "vksim-only: " << *c.vksim_only_reason;
  }
  for (const SkipRule& skip : c.skips) {
    if (skip.driver == DriverName(g_device->driver)) GTEST_SKIP() << "skipped on " << skip.driver << ": " << skip.reason;
  }
  for (const std::string& feature : c.requires_features) {
    auto it = g_device->features.find(feature);
    if (it == g_device->features.end()) FAIL() << "unknown requirement '" << feature << "' in " << c.path;
    if (!it->second) GTEST_SKIP() << "device lacks '" << feature << "'";
  }
  if (!c.address_patches.empty() && !g_device->get_buffer_address) {
    GTEST_SKIP() << "device lacks 'buffer_device_address'";
  }
  Resources r;
  r.device = g_device->device;
  std::vector<void*> mapped;
  Run(words, r, mapped);
}

void CaseTest::Run(const std::vector<uint32_t>& words, Resources& r, std::vector<void*>& mapped) {
  const Case& c = *case_;
  VkDevice dev = g_device->device;

  // Buffers: host-visible, coherent, filled with the case's initial image.
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const BufferSpec& spec : c.buffers) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = std::max<size_t>(spec.size, 16);
    info.usage = spec.kind == BufferKind::kUniform ? VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT
                                                   : VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const bool addressed = !c.address_patches.empty();
    if (addressed) info.usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    VkBuffer buffer;
    VK_CHECK(vkCreateBuffer(dev, &info, nullptr, &buffer));
    r.buffers.push_back(buffer);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, buffer, &req);
    uint32_t type_index = UINT32_MAX;
    const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    for (uint32_t i = 0; i < g_device->memory.memoryTypeCount; ++i) {
      if ((req.memoryTypeBits & (1u << i)) && (g_device->memory.memoryTypes[i].propertyFlags & wanted) == wanted) {
        type_index = i;
        break;
      }
    }
    ASSERT_NE(type_index, UINT32_MAX) << "no host-visible coherent memory";
    VkMemoryAllocateFlagsInfo alloc_flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    alloc_flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, addressed ? &alloc_flags : nullptr};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type_index;
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &memory));
    r.memories.push_back(memory);
    VK_CHECK(vkBindBufferMemory(dev, buffer, memory, 0));
    void* ptr = nullptr;
    VK_CHECK(vkMapMemory(dev, memory, 0, VK_WHOLE_SIZE, 0, &ptr));
    std::memset(ptr, 0, info.size);
    std::memcpy(ptr, spec.initial.data(), spec.initial.size());
    mapped.push_back(ptr);
    bindings.push_back({spec.binding,
                        spec.kind == BufferKind::kUniform ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                                          : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                        1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  }

  // Device addresses exist only once the buffers are bound; patch them into the data now.
  std::vector<uint8_t> push_data = c.push_constants;
  for (const AddressPatch& patch : c.address_patches) {
    size_t target = 0;
    while (c.buffers[target].binding != patch.target_binding) ++target;
    VkBufferDeviceAddressInfo address_info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    address_info.buffer = r.buffers[target];
    const uint64_t address = g_device->get_buffer_address(dev, &address_info) + patch.target_offset;
    uint8_t* destination = push_data.data();
    if (patch.in_buffer) {
      size_t holder = 0;
      while (c.buffers[holder].binding != *patch.in_buffer) ++holder;
      destination = static_cast<uint8_t*>(mapped[holder]);
    }
    std::memcpy(destination + patch.offset, &address, 8);
  }

  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = words.size() * 4;
  module_info.pCode = words.data();
  VK_CHECK(vkCreateShaderModule(dev, &module_info, nullptr, &r.module));

  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &set_info, nullptr, &r.set_layout));
  VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0,
                                 static_cast<uint32_t>((c.push_constants.size() + 3) / 4 * 4)};
  push_data.resize(push_range.size);
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &r.set_layout;
  layout_info.pushConstantRangeCount = push_range.size ? 1 : 0;
  layout_info.pPushConstantRanges = &push_range;
  VK_CHECK(vkCreatePipelineLayout(dev, &layout_info, nullptr, &r.pipeline_layout));

  // Specialization: the case's own constants, then the workgroup shape as ids 0, 1, 2.
  std::vector<uint8_t> spec_data;
  std::vector<VkSpecializationMapEntry> spec_entries;
  auto add_spec = [&](uint32_t id, const std::vector<uint8_t>& bytes) {
    spec_entries.push_back({id, static_cast<uint32_t>(spec_data.size()), bytes.size()});
    spec_data.insert(spec_data.end(), bytes.begin(), bytes.end());
  };
  for (const SpecConstant& spec : c.spec_constants) add_spec(spec.id, spec.bytes);
  Dim3 dispatch = c.dispatch;
  if (shape_) {
    const uint32_t dims[3] = {shape_->x, shape_->y, shape_->z};
    for (uint32_t id = 0; id < 3; ++id) {
      std::vector<uint8_t> bytes(4);
      std::memcpy(bytes.data(), &dims[id], 4);
      add_spec(id, bytes);
    }
    if (c.invocations) {  // otherwise the case's own (3-D) dispatch applies to every shape
      ASSERT_EQ(*c.invocations % shape_->Product(), 0u) << "invocations must divide by the shape";
      dispatch = {*c.invocations / shape_->Product(), 1, 1};
    }
  }
  VkSpecializationInfo spec_info{static_cast<uint32_t>(spec_entries.size()), spec_entries.data(),
                                 spec_data.size(), spec_data.data()};
  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = r.module;
  pipeline_info.stage.pName = c.entry_point.c_str();
  pipeline_info.stage.pSpecializationInfo = spec_entries.empty() ? nullptr : &spec_info;
  pipeline_info.layout = r.pipeline_layout;
  const VkResult created = vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &r.pipeline);
  if (auto known = PtxKnownCases().find(c.family + "." + c.name); known != PtxKnownCases().end()) {
    if (known->second.refused) {
      ASSERT_NE(created, VK_SUCCESS) << "listed as refused by the PTX path (" << known->second.reason
                                     << ") but its pipeline was created: remove it from the list";
      GTEST_SKIP() << "the PTX path refuses it: " << known->second.reason;
    }
    GTEST_SKIP() << "the PTX path differs: " << known->second.reason;
  }
  VK_CHECK(created);

  std::vector<VkDescriptorPoolSize> pool_sizes = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16},
                                                  {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 16}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = static_cast<uint32_t>(pool_sizes.size());
  pool_info.pPoolSizes = pool_sizes.data();
  VK_CHECK(vkCreateDescriptorPool(dev, &pool_info, nullptr, &r.descriptor_pool));
  VkDescriptorSet set;
  VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_alloc.descriptorPool = r.descriptor_pool;
  set_alloc.descriptorSetCount = 1;
  set_alloc.pSetLayouts = &r.set_layout;
  VK_CHECK(vkAllocateDescriptorSets(dev, &set_alloc, &set));
  std::vector<VkDescriptorBufferInfo> buffer_infos(c.buffers.size());
  std::vector<VkWriteDescriptorSet> writes;
  for (size_t i = 0; i < c.buffers.size(); ++i) {
    buffer_infos[i] = {r.buffers[i], 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = c.buffers[i].binding;
    write.descriptorCount = 1;
    write.descriptorType = bindings[i].descriptorType;
    write.pBufferInfo = &buffer_infos[i];
    writes.push_back(write);
  }
  vkUpdateDescriptorSets(dev, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);

  VkCommandBufferAllocateInfo cb_alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cb_alloc.commandPool = g_device->pool;
  cb_alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cb_alloc.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(dev, &cb_alloc, &r.command_buffer));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(r.command_buffer, &begin));
  vkCmdBindPipeline(r.command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, r.pipeline);
  vkCmdBindDescriptorSets(r.command_buffer, VK_PIPELINE_BIND_POINT_COMPUTE, r.pipeline_layout, 0, 1, &set, 0, nullptr);
  if (push_range.size) {
    vkCmdPushConstants(r.command_buffer, r.pipeline_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_range.size, push_data.data());
  }
  vkCmdDispatch(r.command_buffer, dispatch.x, dispatch.y, dispatch.z);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(r.command_buffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &barrier, 0, nullptr, 0, nullptr);
  VK_CHECK(vkEndCommandBuffer(r.command_buffer));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(dev, &fence_info, nullptr, &r.fence));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &r.command_buffer;
  VK_CHECK(vkQueueSubmit(g_device->queue, 1, &submit, r.fence));
  VK_CHECK(vkWaitForFences(dev, 1, &r.fence, VK_TRUE, UINT64_MAX));
  DumpBuffers(c, mapped);

  // Compare every applicable expectation block.
  const uint32_t sg = g_device->subgroup_size;
  bool sized_blocks = false, sized_match = false;
  for (const ExpectBlock& block : c.expects) {
    if (block.subgroup_size) {
      sized_blocks = true;
      sized_match |= *block.subgroup_size == sg;
    }
  }
  if (sized_blocks) {
    ASSERT_TRUE(sized_match) << c.path << " has no expectation for subgroup size " << sg;
  }
  for (const ExpectBlock& block : c.expects) {
    if (block.subgroup_size && *block.subgroup_size != sg) continue;
    if (block.shape && (!shape_ || block.shape->x != shape_->x || block.shape->y != shape_->y ||
                        block.shape->z != shape_->z)) {
      continue;
    }
    size_t index = 0;
    while (c.buffers[index].binding != block.binding) ++index;
    const auto* data = static_cast<const uint8_t*>(mapped[index]);
    const size_t buffer_size = c.buffers[index].size;
    int reported = 0;
    size_t mismatches = 0;
    for (const ExpectChunk& chunk : block.chunks) {
      const size_t width = SizeOf(chunk.type);
      ASSERT_LE(chunk.offset + chunk.count * width, buffer_size)
          << "expectation runs past the end of binding " << block.binding;
      for (size_t i = 0; i < chunk.count; ++i) {
        const uint8_t* actual = data + chunk.offset + i * width;
        const uint8_t* expected = chunk.bytes.data() + i * width;
        const bool ok = IsFloat(chunk.type)
                            ? FloatMatches(chunk.type, DecodeFloat(chunk.type, expected),
                                           DecodeFloat(chunk.type, actual), chunk.tolerance)
                            : std::memcmp(actual, expected, width) == 0;
        if (ok) continue;
        ++mismatches;
        if (reported++ < 12) {
          ADD_FAILURE() << "binding " << block.binding << " byte " << chunk.offset + i * width << " ("
                        << NameOf(chunk.type) << " #" << i << " of the chunk at byte " << chunk.offset
                        << "): expected " << FormatValue(chunk.type, expected) << ", got "
                        << FormatValue(chunk.type, actual);
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << "mismatching values in binding " << block.binding << " of " << c.path;
  }
}

std::string SanitizedName(std::string name) {
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

// Registers one test per (case, shape); a file that does not parse becomes a failing test.
// `only_family` (from a `--gtest_filter=<family>.*` filter) skips parsing the other folders,
// which keeps each per-family ctest entry from expanding every case's generators.
int RegisterCases(const fs::path& root, const std::string& only_family) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".case") continue;
    if (!only_family.empty() && entry.path().parent_path().filename() != only_family) continue;
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string family = SanitizedName(file.parent_path().filename().string());
    const std::string name = SanitizedName(file.stem().string());
    std::string error;
    std::optional<Case> parsed = ParseCase(file.string(), ReadFile(file), error);
    if (!parsed) {
      testing::RegisterTest(family.c_str(), name.c_str(), nullptr, nullptr, file.c_str(), 0,
                            [error]() -> testing::Test* {
                              struct ParseFailure : testing::Test {
                                std::string message;
                                void TestBody() override { FAIL() << message; }
                              };
                              auto* t = new ParseFailure;
                              t->message = error;
                              return t;
                            });
      continue;
    }
    parsed->family = family;
    parsed->name = name;
    auto shared = std::make_shared<const Case>(std::move(*parsed));
    std::vector<std::optional<Dim3>> shapes;
    for (const Dim3& s : shared->shapes) shapes.emplace_back(s);
    if (shapes.empty()) shapes.emplace_back(std::nullopt);
    for (const auto& shape : shapes) {
      std::string test_name = name;
      if (shape) {
        test_name += "/" + std::to_string(shape->x) + "x" + std::to_string(shape->y) + "x" + std::to_string(shape->z);
      }
      testing::RegisterTest(family.c_str(), test_name.c_str(), nullptr, nullptr, file.c_str(), 0,
                            [shared, shape]() -> testing::Test* { return new CaseTest(shared, shape); });
    }
  }
  return static_cast<int>(files.size());
}

}  // namespace
}  // namespace vksim::cases

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const std::string root = vksim::cases::EnvOr("VKSIM_CASES_DIR", VKSIM_CASES_SOURCE_DIR);
  std::string only_family;
  const std::string filter = testing::GTEST_FLAG(filter);
  if (filter.size() > 2 && filter.compare(filter.size() - 2, 2, ".*") == 0 &&
      filter.find_first_of(":*?-", 0) == filter.size() - 1) {
    only_family = filter.substr(0, filter.size() - 2);
  }
  if (vksim::cases::RegisterCases(root, only_family) == 0) {
    std::fprintf(stderr, "no .case files under %s\n", root.c_str());
    return 1;
  }
  testing::AddGlobalTestEnvironment(new vksim::cases::DeviceEnvironment);
  return RUN_ALL_TESTS();
}
