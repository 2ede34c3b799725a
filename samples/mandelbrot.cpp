// mandelbrot: iteration counts (at most 256) of z <- z^2 + c over a 2048 x 2048 grid
// (--size N for N x N) covering [-2, 0.5] x [-1.25, 1.25], on a 2-D dispatch of 16 x 16
// workgroups (shaders/mandelbrot.comp). Every count is checked exactly against the same float
// arithmetic on the CPU: the shader marks its operations `precise` and this file is compiled
// with -ffp-contract=off (samples/CMakeLists.txt), so both round every multiply and add
// separately, in the same order, and a count can only differ if the driver's float arithmetic
// is not IEEE single precision.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultSide = 2048;
constexpr uint32_t kWorkgroupSide = 16;  // local_size_x and _y in mandelbrot.comp
constexpr uint32_t kMaxIterations = 256;

struct PushConstants {  // layout(push_constant) in mandelbrot.comp
  uint32_t width, height, max_iterations;
  float x_min, y_min, dx, dy;
};

// The shader's loop, operation for operation.
uint32_t Iterations(const PushConstants& p, uint32_t px, uint32_t py) {
  const float cx = p.x_min + static_cast<float>(px) * p.dx;
  const float cy = p.y_min + static_cast<float>(py) * p.dy;
  float zx = 0.0f;
  float zy = 0.0f;
  uint32_t iteration = 0;
  while (iteration < p.max_iterations) {
    const float x2 = zx * zx;
    const float y2 = zy * zy;
    if (x2 + y2 > 4.0f) break;
    const float xy = zx * zy;
    zy = (xy + xy) + cy;
    zx = (x2 - y2) + cx;
    ++iteration;
  }
  return iteration;
}

samples::Outcome RunMandelbrot(samples::Context& context, const samples::Options& options) {
  const auto side = samples::SizeOr(options, kDefaultSide);
  const PushConstants push{side,
                           side,
                           kMaxIterations,
                           -2.0f,
                           -1.25f,
                           2.5f / static_cast<float>(side),
                           2.5f / static_cast<float>(side)};
  const samples::ComputePipeline pipeline =
      context.CreateStoragePipeline(options, "mandelbrot", 1, sizeof(PushConstants));
  const uint64_t pixels = uint64_t{side} * side;
  const samples::HostBuffer counts =
      context.CreateHostBuffer(pixels * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindStorageBuffers(pipeline, {&counts});
  auto* data = static_cast<uint32_t*>(counts.mapped);
  std::memset(data, 0xFF, pixels * sizeof(uint32_t));  // a pixel left unwritten fails
  context.FlushToDevice(counts);

  const uint32_t groups = (side + kWorkgroupSide - 1) / kWorkgroupSide;
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, &push, groups, groups);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(counts);

  samples::MismatchReport report("pixels");
  uint64_t inside = 0;
  uint64_t total_iterations = 0;
  for (uint32_t py = 0; py < side; ++py) {
    for (uint32_t px = 0; px < side; ++px) {
      const uint32_t expected = Iterations(push, px, py);
      const uint32_t got = data[uint64_t{py} * side + px];
      report.Expect(uint64_t{py} * side + px, got, expected);
      inside += expected == kMaxIterations ? 1 : 0;
      total_iterations += expected;
    }
  }
  std::printf(
      "computed: Mandelbrot iteration counts (max %u) for %ux%u pixels "
      "(%ux%u workgroups of %ux%u)\n",
      kMaxIterations, side, side, groups, groups, kWorkgroupSide, kWorkgroupSide);
  std::printf("  %llu pixels inside the set, %llu iterations in all\n",
              static_cast<unsigned long long>(inside),
              static_cast<unsigned long long>(total_iterations));
  // A coarse picture of the result, one character per block of pixels, read from the device's
  // counts (so a wrong image is visible in the log).
  constexpr uint32_t kColumns = 64;
  constexpr uint32_t kRows = 24;
  if (side >= kColumns) {
    for (uint32_t row = 0; row < kRows; ++row) {
      char line[kColumns + 1];
      for (uint32_t column = 0; column < kColumns; ++column) {
        const uint32_t count = data[uint64_t{row * side / kRows} * side + column * side / kColumns];
        line[column] = count >= kMaxIterations ? '#' : count > 16 ? '+' : count > 4 ? '.' : ' ';
      }
      line[kColumns] = '\0';
      std::printf("  |%s|\n", line);
    }
  }
  outcome.correct = report.Summarize(pixels);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "mandelbrot", RunMandelbrot);
}
