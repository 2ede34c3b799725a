// The workloads' setup, command recording and CPU references (see workloads.h). Shaders live in
// bench/shaders/ and arrive compiled as <name>.comp.spv in the harness's shader directory.
#include "side_by_side/workloads.h"

#include "accuracy/workloads.h"
#include "side_by_side/graphics_workloads.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace bench {
namespace {

constexpr uint32_t kGroupSize = 256;  // local_size_x of every 1D shader
constexpr uint32_t kScanBlock = 512;  // elements per workgroup in scan_block.comp

uint64_t GroupsFor(uint64_t elements, uint64_t per_group) {
  return (elements + per_group - 1) / per_group;
}

// Inputs, as functions of the index so that references need no copies.
int32_t VectorA(uint32_t i) { return static_cast<int32_t>(i % 1000003u) - 500000; }
int32_t VectorB(uint32_t i) { return static_cast<int32_t>((i * 2654435761u) >> 20); }
float SaxpyX(uint32_t i) { return static_cast<float>(i % 1024u) * 0.25f; }
float SaxpyY(uint32_t i) { return static_cast<float>(i % 77u) - 38.0f; }
constexpr float kSaxpyAlpha = 1.5f;
// Small integers, so every partial sum of the matrix product is exact in float.
float MatrixA(uint32_t row, uint32_t column) {
  return static_cast<float>(static_cast<int32_t>((row * 3 + column * 5) % 5) - 2);
}
float MatrixB(uint32_t row, uint32_t column) {
  return static_cast<float>(static_cast<int32_t>((row * 7 + column * 2) % 5) - 2);
}
uint32_t ReduceValue(uint32_t i) { return (i * 2654435761u) >> 24; }
uint32_t ScanValue(uint32_t i) { return (i * 40503u) % 17u; }

std::string Mismatch(const char* what, uint64_t index, double got, double want) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s[%llu] = %.9g, expected %.9g", what,
                static_cast<unsigned long long>(index), got, want);
  return text;
}

// Compares every element, so that the message says how much is wrong, not only where first.
template <typename Got, typename Want>
std::string CompareAll(const char* what, uint64_t count, Got got, Want want) {
  uint64_t wrong = 0;
  std::string first;
  for (uint64_t i = 0; i < count; ++i) {
    const auto value = got(i);
    const auto expected = want(i);
    if (value != expected && wrong++ == 0) {
      first = Mismatch(what, i, static_cast<double>(value), static_cast<double>(expected));
    }
  }
  if (wrong == 0) return "";
  return std::to_string(wrong) + " of " + std::to_string(count) + " differ, first " + first;
}

PreparedWorkload PrepareVectorAdd(Harness& harness, const Sizes& sizes) {
  const uint32_t n = sizes.elements;
  HostBuffer a = harness.CreateBuffer(uint64_t{n} * 4);
  HostBuffer b = harness.CreateBuffer(uint64_t{n} * 4);
  for (uint32_t i = 0; i < n; ++i) {
    a.As<int32_t>()[i] = VectorA(i);
    b.As<int32_t>()[i] = VectorB(i);
  }
  ComputeKernel kernel = harness.CreateKernel(harness.LoadShader("vector_add"), 2, 4);
  VkDescriptorSet set = harness.CreateSet(kernel, {a, b});
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    Harness::Dispatch(commands, kernel, set, &n, GroupsFor(n, kGroupSize));
  });
  // Checked after the first submission only: later ones keep adding b.
  prepared.check = [a, n] {
    return CompareAll(
        "a", n, [&](uint64_t i) { return a.As<int32_t>()[i]; },
        [](uint64_t i) {
          const auto index = static_cast<uint32_t>(i);
          return static_cast<int32_t>(static_cast<uint32_t>(VectorA(index)) +
                                      static_cast<uint32_t>(VectorB(index)));
        });
  };
  prepared.invocations = n;
  return prepared;
}

PreparedWorkload PrepareSaxpy(Harness& harness, const Sizes& sizes) {
  const uint32_t n = sizes.elements;
  HostBuffer x = harness.CreateBuffer(uint64_t{n} * 4);
  HostBuffer y = harness.CreateBuffer(uint64_t{n} * 4);
  for (uint32_t i = 0; i < n; ++i) {
    x.As<float>()[i] = SaxpyX(i);
    y.As<float>()[i] = SaxpyY(i);
  }
  struct {
    float alpha;
    uint32_t count;
  } params{kSaxpyAlpha, n};
  ComputeKernel kernel = harness.CreateKernel(harness.LoadShader("saxpy"), 2, sizeof(params));
  VkDescriptorSet set = harness.CreateSet(kernel, {x, y});
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    Harness::Dispatch(commands, kernel, set, &params, GroupsFor(n, kGroupSize));
  });
  prepared.check = [y, n] {
    return CompareAll(
        "y", n, [&](uint64_t i) { return y.As<float>()[i]; },
        [](uint64_t i) {
          const float product = kSaxpyAlpha * SaxpyX(static_cast<uint32_t>(i));
          return product + SaxpyY(static_cast<uint32_t>(i));
        });
  };
  prepared.invocations = n;
  return prepared;
}

struct MatmulBuffers {
  HostBuffer a, b, c;
};

MatmulBuffers CreateMatmulBuffers(Harness& harness, uint32_t n) {
  MatmulBuffers buffers{harness.CreateBuffer(uint64_t{n} * n * 4),
                        harness.CreateBuffer(uint64_t{n} * n * 4),
                        harness.CreateBuffer(uint64_t{n} * n * 4)};
  for (uint32_t row = 0; row < n; ++row) {
    for (uint32_t column = 0; column < n; ++column) {
      buffers.a.As<float>()[row * n + column] = MatrixA(row, column);
      buffers.b.As<float>()[row * n + column] = MatrixB(row, column);
    }
  }
  std::memset(buffers.c.mapped, 0, buffers.c.size);
  return buffers;
}

std::string CheckMatmul(const MatmulBuffers& buffers, uint32_t n) {
  const float* a = buffers.a.As<float>();
  const float* b = buffers.b.As<float>();
  const float* c = buffers.c.As<float>();
  std::vector<float> want(uint64_t{n} * n, 0.0f);
  for (uint32_t row = 0; row < n; ++row) {
    for (uint32_t k = 0; k < n; ++k) {
      const float scale = a[row * n + k];
      for (uint32_t column = 0; column < n; ++column) {
        want[row * n + column] += scale * b[k * n + column];
      }
    }
  }
  return CompareAll(
      "c", want.size(), [&](uint64_t i) { return c[i]; }, [&](uint64_t i) { return want[i]; });
}

void RecordMatmul(VkCommandBuffer commands, const ComputeKernel& kernel, VkDescriptorSet set,
                  const uint32_t& n) {
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout, 0, 1, &set, 0,
                          nullptr);
  vkCmdPushConstants(commands, kernel.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &n);
  vkCmdDispatch(commands, n / 16, n / 16, 1);
}

PreparedWorkload PrepareMatmul(Harness& harness, const Sizes& sizes) {
  const uint32_t n = sizes.matrix;
  if (n % 16 != 0) throw BenchError("matmul_tiled needs n to be a multiple of 16");
  MatmulBuffers buffers = CreateMatmulBuffers(harness, n);
  ComputeKernel kernel = harness.CreateKernel(harness.LoadShader("matmul_tiled"), 3, 4);
  VkDescriptorSet set = harness.CreateSet(kernel, {buffers.a, buffers.b, buffers.c});
  PreparedWorkload prepared;
  prepared.commands =
      harness.Record([&](VkCommandBuffer commands) { RecordMatmul(commands, kernel, set, n); });
  prepared.check = [buffers, n] { return CheckMatmul(buffers, n); };
  prepared.invocations = uint64_t{n} * n;
  return prepared;
}

struct MandelbrotParams {
  uint32_t width;
  uint32_t height;
  uint32_t max_iterations;
  float x_origin;
  float y_origin;
  float step;
};

uint32_t MandelbrotPixel(const MandelbrotParams& params, uint32_t x, uint32_t y) {
  // The same separately rounded operations, in the same order, as mandelbrot.comp.
  const float cx = params.x_origin + params.step * static_cast<float>(x);
  const float cy = params.y_origin + params.step * static_cast<float>(y);
  float zx = 0.0f;
  float zy = 0.0f;
  uint32_t count = 0;
  while (count < params.max_iterations) {
    const float zx2 = zx * zx;
    const float zy2 = zy * zy;
    if (zx2 + zy2 > 4.0f) break;
    const float zxy = zx * zy;
    zy = zxy + zxy + cy;
    zx = zx2 - zy2 + cx;
    ++count;
  }
  return count;
}

PreparedWorkload PrepareMandelbrot(Harness& harness, const Sizes& sizes) {
  const MandelbrotParams params{sizes.image, sizes.image, sizes.max_iterations,
                                -2.0f,       -1.5f,       3.0f / static_cast<float>(sizes.image)};
  HostBuffer iterations = harness.CreateBuffer(uint64_t{params.width} * params.height * 4);
  std::memset(iterations.mapped, 0xff, iterations.size);
  ComputeKernel kernel =
      harness.CreateKernel(harness.LoadShader("mandelbrot"), 1, sizeof(MandelbrotParams));
  VkDescriptorSet set = harness.CreateSet(kernel, {iterations});
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline);
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout, 0, 1, &set, 0,
                            nullptr);
    vkCmdPushConstants(commands, kernel.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params),
                       &params);
    vkCmdDispatch(commands, (params.width + 15) / 16, (params.height + 15) / 16, 1);
  });
  // The loop runs a data-dependent number of times, so the lane-op estimate is summed from the
  // reference's own iteration counts: 49 instructions per iteration, 87 around the loop.
  uint64_t total_iterations = 0;
  for (uint32_t y = 0; y < params.height; ++y) {
    for (uint32_t x = 0; x < params.width; ++x) total_iterations += MandelbrotPixel(params, x, y);
  }
  prepared.check = [iterations, params] {
    return CompareAll(
        "iterations", uint64_t{params.width} * params.height,
        [&](uint64_t i) { return iterations.As<uint32_t>()[i]; },
        [&](uint64_t i) {
          return MandelbrotPixel(params, static_cast<uint32_t>(i % params.width),
                                 static_cast<uint32_t>(i / params.width));
        });
  };
  prepared.invocations = uint64_t{params.width} * params.height;
  prepared.lane_ops = 49.0 * static_cast<double>(total_iterations) +
                      87.0 * static_cast<double>(prepared.invocations);
  return prepared;
}

PreparedWorkload PrepareReduction(Harness& harness, const Sizes& sizes, const char* shader) {
  const uint32_t n = sizes.elements;
  HostBuffer values = harness.CreateBuffer(uint64_t{n} * 4);
  HostBuffer total = harness.CreateBuffer(4);
  uint32_t want = 0;
  for (uint32_t i = 0; i < n; ++i) {
    values.As<uint32_t>()[i] = ReduceValue(i);
    want += ReduceValue(i);
  }
  ComputeKernel kernel = harness.CreateKernel(harness.LoadShader(shader), 2, 4);
  VkDescriptorSet set = harness.CreateSet(kernel, {values, total});
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    Harness::Dispatch(commands, kernel, set, &n, GroupsFor(n, kGroupSize));
  });
  prepared.before_run = [total] { *total.As<uint32_t>() = 0; };
  prepared.check = [total, want]() -> std::string {
    const uint32_t got = *total.As<uint32_t>();
    return got == want ? "" : Mismatch("total", 0, got, want);
  };
  prepared.invocations = n;
  return prepared;
}

PreparedWorkload PrepareSubgroupReduction(Harness& harness, const Sizes& sizes) {
  const VkPhysicalDeviceSubgroupProperties& subgroup = harness.SubgroupProperties();
  constexpr VkSubgroupFeatureFlags kNeeded =
      VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
  if ((subgroup.supportedOperations & kNeeded) != kNeeded ||
      (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) == 0) {
    throw BenchError("unsupported: subgroup arithmetic in compute shaders");
  }
  return PrepareReduction(harness, sizes, "reduce_subgroup");
}

PreparedWorkload PreparePrefixSum(Harness& harness, const Sizes& sizes) {
  const uint32_t n = sizes.elements;
  struct Level {
    uint32_t count;
    HostBuffer input, scanned, block_sums;
    VkDescriptorSet scan_set = VK_NULL_HANDLE;
    VkDescriptorSet add_set = VK_NULL_HANDLE;  // adds the next level's scan to `scanned`
  };
  ComputeKernel scan = harness.CreateKernel(harness.LoadShader("scan_block"), 3, 4);
  ComputeKernel add = harness.CreateKernel(harness.LoadShader("scan_add_offsets"), 2, 4);
  std::vector<Level> levels;
  HostBuffer input = harness.CreateBuffer(uint64_t{n} * 4);
  for (uint32_t i = 0; i < n; ++i) input.As<uint32_t>()[i] = ScanValue(i);
  for (uint32_t count = n;;) {
    const auto blocks = static_cast<uint32_t>(GroupsFor(count, kScanBlock));
    Level level{count, input, harness.CreateBuffer(uint64_t{count} * 4),
                harness.CreateBuffer(uint64_t{blocks} * 4)};
    level.scan_set = harness.CreateSet(scan, {level.input, level.scanned, level.block_sums});
    levels.push_back(level);
    if (blocks == 1) break;
    input = level.block_sums;
    count = blocks;
  }
  for (size_t i = 0; i + 1 < levels.size(); ++i) {
    levels[i].add_set = harness.CreateSet(add, {levels[i].scanned, levels[i + 1].scanned});
  }
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    for (const Level& level : levels) {
      Harness::Dispatch(commands, scan, level.scan_set, &level.count,
                        GroupsFor(level.count, kScanBlock));
      Harness::ComputeToComputeBarrier(commands);
    }
    for (size_t i = levels.size() - 1; i-- > 0;) {
      Harness::Dispatch(commands, add, levels[i].add_set, &levels[i].count,
                        GroupsFor(levels[i].count, kScanBlock));
      Harness::ComputeToComputeBarrier(commands);
    }
  });
  HostBuffer result = levels.front().scanned;
  prepared.check = [result, n] {
    uint32_t running = 0;  // the exclusive prefix, advanced in index order by want()
    return CompareAll(
        "scan", n, [&](uint64_t i) { return result.As<uint32_t>()[i]; },
        [&](uint64_t i) {
          const uint32_t prefix = running;
          running += ScanValue(static_cast<uint32_t>(i));
          return prefix;
        });
  };
  uint64_t scan_invocations = 0;
  for (const Level& level : levels) scan_invocations += GroupsFor(level.count, kScanBlock) * 256;
  prepared.invocations = scan_invocations;
  return prepared;
}

// What workgroup (x, y, z) of an x_count x y_count x 1 grid adds to its word (large_grid.comp).
uint32_t LargeGridValue(uint32_t x, uint32_t y, uint32_t x_count, uint32_t y_count) {
  return x * 0x9E3779B1u + y * 0x85EBCA77u + (x_count ^ (y_count << 8) ^ (1u << 16)) + 1u;
}

PreparedWorkload PrepareLargeGrid(Harness& harness, const Sizes& sizes) {
  const uint32_t n = sizes.tiny_groups;
  HostBuffer words = harness.CreateBuffer(uint64_t{n} * 4);
  std::memset(words.mapped, 0, words.size);
  ComputeKernel kernel = harness.CreateKernel(harness.LoadShader("large_grid"), 1, 4);
  VkDescriptorSet set = harness.CreateSet(kernel, {words});
  PreparedWorkload prepared;
  prepared.commands = harness.Record([&](VkCommandBuffer commands) {
    Harness::Dispatch(commands, kernel, set, &n, n);
  });
  prepared.before_run = [words] { std::memset(words.mapped, 0, words.size); };
  const GroupCount grid = SplitGroups(n);
  prepared.check = [words, n, grid] {
    return CompareAll(
        "words", n, [&](uint64_t i) { return words.As<uint32_t>()[i]; },
        [&](uint64_t i) {
          return LargeGridValue(static_cast<uint32_t>(i % grid.x), static_cast<uint32_t>(i / grid.x), grid.x,
                                grid.y);
        });
  };
  prepared.invocations = n;
  return prepared;
}

}  // namespace

Sizes FullSizes() { return {16u << 20, 512, 1024, 256, 64, 4096u * 1024u}; }
Sizes QuickSizes() { return {1u << 20, 128, 256, 256, 64, 4096u * 64u}; }

const std::vector<WorkloadInfo>& Workloads() {
  static const std::vector<WorkloadInfo> kWorkloads = {
      {"vector_add", "a[i] += b[i] over ints (memory bound)"},
      {"saxpy", "y = alpha * x + y over floats (memory bound)"},
      {"matmul_tiled", "n x n float matrix multiply, 16x16 shared-memory tiles, barriers"},
      {"mandelbrot", "image x image escape counts, divergent loops (ALU bound)"},
      {"reduce_shared", "uint sum: shared-memory tree per workgroup + one atomic each"},
      {"reduce_subgroup", "uint sum: subgroupAdd + one atomic per subgroup"},
      {"prefix_sum", "exclusive scan, work-efficient (Blelloch), 3 levels + add-back"},
      {"large_grid", "one-invocation workgroups, one atomic each: per-workgroup overhead"},
      {"nbody", "accuracy-vs-time: all-pairs n-body step, 2048 bodies (fixed size)"},
      {"blackscholes", "accuracy-vs-time: Black-Scholes, 262144 options (fixed size)"},
      {"dot", "accuracy-vs-time: dot product of 2^22 floats, tree reduction (fixed size)"},
      {"fft2d", "accuracy-vs-time: 256 x 256 complex 2-D FFT in shared memory (fixed size)"},
      {"jacobi", "accuracy-vs-time: 200 Jacobi sweeps, 256 x 256 (fixed size)"},
      {"first_result", "shader module + pipeline + first 64x64 matmul_tiled, to fence"},
      {"triangle", "the thesis's red triangle, 256x256, render pass + draw + copy"},
      {"scene_depth", "20,000 triangles (rectangles on whole pixels), depth test, 1024x1024"},
      {"scene_textured", "20,000 triangles (a grid), NEAREST texture, 1024x1024"},
  };
  return kWorkloads;
}

// Counted per block in the glslang (unoptimized) SPIR-V, per invocation, without OpLabel, merge
// declarations and OpVariable; loops multiply their blocks by the trip count, and blocks only
// some lanes run are weighted by the fraction of lanes that run them.
const char* const kLaneOpsNote =
    "lane-ops/s: SPIR-V instructions executed per invocation, counted in the unoptimized "
    "module (vector_add 30, saxpy 40, matmul_tiled 42+454*n/16, mandelbrot 87+49 per "
    "iteration, reduce_shared 213, reduce_subgroup 34, prefix_sum ~700 per level-0 "
    "invocation, large_grid 54), x invocations / median time";

PreparedWorkload Prepare(Harness& harness, const std::string& name, const Sizes& sizes) {
  PreparedWorkload prepared;
  if (name == "vector_add") {
    prepared = PrepareVectorAdd(harness, sizes);
    prepared.lane_ops = 30.0 * static_cast<double>(prepared.invocations);
  } else if (name == "saxpy") {
    prepared = PrepareSaxpy(harness, sizes);
    prepared.lane_ops = 40.0 * static_cast<double>(prepared.invocations);
  } else if (name == "matmul_tiled") {
    prepared = PrepareMatmul(harness, sizes);
    prepared.lane_ops =
        (42.0 + 454.0 * sizes.matrix / 16.0) * static_cast<double>(prepared.invocations);
  } else if (name == "mandelbrot") {
    prepared = PrepareMandelbrot(harness, sizes);  // sets lane_ops from the iteration counts
  } else if (name == "reduce_shared") {
    prepared = PrepareReduction(harness, sizes, "reduce_shared");
    prepared.lane_ops = 213.0 * static_cast<double>(prepared.invocations);
  } else if (name == "reduce_subgroup") {
    prepared = PrepareSubgroupReduction(harness, sizes);
    prepared.lane_ops = 34.0 * static_cast<double>(prepared.invocations);
  } else if (name == "prefix_sum") {
    prepared = PreparePrefixSum(harness, sizes);
    prepared.lane_ops = 700.0 * sizes.elements / 2.0;  // one invocation per 2 elements
  } else if (name == "large_grid") {
    prepared = PrepareLargeGrid(harness, sizes);
    prepared.lane_ops = 54.0 * static_cast<double>(prepared.invocations);
  } else if (accuracy::IsWorkload(name)) {
    // docs/accuracy-vs-time.md's workloads, checked by their relative error against a long
    // double reference (accuracy/workloads.h).
    accuracy::Prepared run = accuracy::Prepare(harness, name);
    prepared.commands = run.commands;
    prepared.before_run = run.before_run;
    prepared.check = [error = run.error]() -> std::string {
      const double e = error();
      if (e <= accuracy::kErrorBound) return "";
      char text[120];
      std::snprintf(text, sizeof(text), "relative error %.3g above %.0e", e, accuracy::kErrorBound);
      return text;
    };
  } else if (IsGraphicsWorkload(name)) {
    prepared = PrepareGraphics(harness, name, GraphicsSizes{});
  } else {
    throw BenchError("unknown workload " + name);
  }
  return prepared;
}

double RunFirstResult(Harness& harness, const Sizes& sizes, std::string& check) {
  const uint32_t n = sizes.first_matrix;
  MatmulBuffers buffers = CreateMatmulBuffers(harness, n);
  const std::vector<uint32_t> spirv = harness.LoadShader("matmul_tiled");
  const auto start = std::chrono::steady_clock::now();
  ComputeKernel kernel = harness.CreateKernel(spirv, 3, 4);
  VkDescriptorSet set = harness.CreateSet(kernel, {buffers.a, buffers.b, buffers.c});
  VkCommandBuffer commands =
      harness.Record([&](VkCommandBuffer buffer) { RecordMatmul(buffer, kernel, set, n); });
  harness.SubmitAndWait(commands);
  const auto stop = std::chrono::steady_clock::now();
  check = CheckMatmul(buffers, n);
  harness.DestroyKernel(kernel);
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

}  // namespace bench
