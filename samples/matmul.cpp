// matmul: C = A * B for square float matrices (default 1024 x 1024, --size N for N x N) with the
// shared-memory tiled shader shaders/matmul.comp (16 x 16 tiles, two barriers per tile step).
// Every entry of C is checked against a double-precision CPU product, within the standard
// error bound of a K-term float dot product, gamma(K) * sum_k |a_ik * b_kj| with
// gamma(K) = K u / (1 - K u) and u = 2^-24: it holds whatever order the driver sums in and
// whether or not it fuses multiply-adds, and is far below the size of any indexing mistake.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultOrder = 1024;
constexpr uint32_t kTile = 16;  // TILE in matmul.comp

struct PushConstants {  // layout(push_constant) in matmul.comp
  uint32_t m, n, k;
};

// Values in [-1, 1] with three decimal digits, different for A and B.
void FillMatrix(float* out, uint32_t count, uint32_t seed) {
  for (uint32_t i = 0; i < count; ++i) {
    out[i] =
        static_cast<float>(static_cast<int>(samples::Hash32(i ^ seed) % 2001u) - 1000) / 1000.0f;
  }
}

samples::Outcome RunMatmul(samples::Context& context, const samples::Options& options) {
  const auto order = samples::SizeOr(options, kDefaultOrder);
  const PushConstants push{order, order, order};
  const samples::ComputePipeline pipeline =
      context.CreateStoragePipeline(options, "matmul", 3, sizeof(PushConstants));

  const VkDeviceSize bytes = VkDeviceSize{order} * order * sizeof(float);
  const samples::HostBuffer a = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer b = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer c = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindStorageBuffers(pipeline, {&a, &b, &c});
  auto* a_data = static_cast<float*>(a.mapped);
  auto* b_data = static_cast<float*>(b.mapped);
  auto* c_data = static_cast<float*>(c.mapped);
  const uint32_t elements = order * order;
  FillMatrix(a_data, elements, 0x0A0A0A0Au);
  FillMatrix(b_data, elements, 0x0B0B0B0Bu);
  std::fill(c_data, c_data + elements, std::nanf(""));  // an entry left unwritten fails
  context.FlushToDevice(a);
  context.FlushToDevice(b);
  context.FlushToDevice(c);

  const uint32_t groups = (order + kTile - 1) / kTile;
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, &push, groups, groups);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(c);

  // Row by row (i-k-j order, so the inner loop streams through rows of B): the exact product
  // in double and sum |a_ik * b_kj|, which scales the tolerance.
  const double unit_roundoff = std::ldexp(1.0, -24);
  const double gamma = order * unit_roundoff / (1.0 - order * unit_roundoff);
  samples::MismatchReport report("entries of C");
  std::vector<double> exact(order);
  std::vector<double> magnitude(order);
  double worst_ratio = 0;  // largest |error| / tolerance seen
  for (uint32_t i = 0; i < order; ++i) {
    std::fill(exact.begin(), exact.end(), 0.0);
    std::fill(magnitude.begin(), magnitude.end(), 0.0);
    for (uint32_t k = 0; k < order; ++k) {
      const double a_ik = a_data[i * order + k];
      const float* b_row = b_data + k * order;
      for (uint32_t j = 0; j < order; ++j) {
        exact[j] += a_ik * b_row[j];
        magnitude[j] += std::fabs(a_ik * b_row[j]);
      }
    }
    for (uint32_t j = 0; j < order; ++j) {
      const double got = c_data[i * order + j];
      const double tolerance = gamma * magnitude[j] + 1e-30;
      const double error = std::fabs(got - exact[j]);
      if (!(error <= tolerance)) {
        char detail[128];
        std::snprintf(detail, sizeof detail, "C[%u][%u] = %.9g, expected %.9g (tolerance %.3g)", i,
                      j, got, exact[j], tolerance);
        report.Fail(uint64_t{i} * order + j, detail);
      } else {
        worst_ratio = std::max(worst_ratio, error / tolerance);
      }
    }
  }

  std::printf("computed: C = A * B for %ux%u floats (%ux%u tiles, %ux%u workgroups)\n", order,
              order, kTile, kTile, groups, groups);
  for (const uint32_t i : {0u, order / 3, order - 1}) {
    std::printf("  C[%u][%u] = %.6f\n", i, order - 1 - i, c_data[i * order + (order - 1 - i)]);
  }
  std::printf("checked all %u entries; largest error %.3f of the bound gamma(K) * sum|a*b|\n",
              elements, worst_ratio);
  outcome.correct = report.Summarize(elements);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "matmul", RunMatmul); }
