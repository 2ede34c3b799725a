// textured_scene: an indexed, depth-tested scene of thousands of triangles with interpolated
// colors and a texture, as an ordinary Vulkan program, checked against a CPU reference written
// here from the spec's rules.
//
// The scene: four layers, each a grid of --size x --size cells (default 30: 7200 triangles in
// all) over its own rectangle of the image, with the grid's inner vertices jittered so the
// triangles are irregular and share every inner edge. Each layer has one depth (0.2, 0.4, 0.6,
// 0.8) and the layers are drawn in the order 0.6, 0.2, 0.8, 0.4 with depth test LESS, so the
// nearest layer must win wherever layers overlap. Every vertex has a hashed color and a texture
// coordinate; the fragment shader multiplies the interpolated color by a 64x64 RGBA8 texture
// sampled with bilinear filtering and REPEAT. One indexed draw per layer (32-bit indices into
// one vertex buffer, vertexOffset selecting the layer). The image (512x512 R8G8B8A8_UNORM) is
// copied to a buffer, written as a PNG (--out, default textured_scene.png) and compared with the
// reference:
//   - coverage by the Vulkan rasterization rules: vertices snapped to 1/256 pixel (round to
//     nearest even), pixel centres, the top-left rule on edges, in exact integers;
//   - depth: the layer's constant depth, test LESS against a clear of 1.0;
//   - color: barycentric interpolation at the pixel centre (linear: w = 1), the texture filtered
//     by the spec's "Texel Filtering" formulas for LINEAR, REPEAT, level 0, then the product
//     rounded to 8 bits.
// Tolerance: 3/255 per channel (interpolation and filtering in float on the device against
// double here; a driver may quantize filter weights to subTexelPrecisionBits = 4 bits at least,
// which on this smooth texture moves a channel by under 2/255). Coverage must agree on every
// pixel but a budget of 1 in 2000, for drivers that snap or break ties differently on the
// jittered edges (vksim follows exactly the rules above).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/reference_raster.h"
#include "common/render_app.h"

namespace {

constexpr uint32_t kSize = 512;
constexpr uint32_t kTextureSize = 64;
constexpr int kTolerance = 3;

struct Vertex {
  float x, y, z;
  float r, g, b;
  float u, v;
};

struct Layer {
  float x0, y0, x1, y1;  // clip space
  float z;
};
// In draw order.
constexpr Layer kLayers[4] = {{-0.9f, -0.6f, 0.5f, 0.9f, 0.6f},
                              {-0.4f, -0.9f, 0.8f, 0.3f, 0.2f},
                              {-0.95f, -0.95f, 0.95f, 0.95f, 0.8f},
                              {0.0f, -0.2f, 0.9f, 0.85f, 0.4f}};

float Unit(uint32_t h) { return static_cast<float>(samples::Hash32(h) >> 8) / static_cast<float>(1u << 24); }

// The texture: smooth, so that bilinear filtering is well conditioned.
std::vector<uint8_t> MakeTexture() {
  std::vector<uint8_t> texels(kTextureSize * kTextureSize * 4);
  for (uint32_t y = 0; y < kTextureSize; ++y) {
    for (uint32_t x = 0; x < kTextureSize; ++x) {
      const double fx = 2 * M_PI * x / kTextureSize, fy = 2 * M_PI * y / kTextureSize;
      const double c[3] = {0.6 + 0.4 * std::sin(fx), 0.6 + 0.4 * std::cos(fy), 0.6 + 0.4 * std::sin(fx + fy)};
      uint8_t* t = &texels[(y * kTextureSize + x) * 4];
      for (int i = 0; i < 3; ++i) t[i] = static_cast<uint8_t>(std::lround(c[i] * 255));
      t[3] = 255;
    }
  }
  return texels;
}

// One layer's grid: (cells + 1)^2 vertices, 2 * cells^2 triangles.
void BuildLayer(const Layer& layer, uint32_t cells, uint32_t seed, std::vector<Vertex>& vertices,
                std::vector<uint32_t>& indices) {
  const uint32_t n = cells + 1;
  const float dx = (layer.x1 - layer.x0) / static_cast<float>(cells), dy = (layer.y1 - layer.y0) / static_cast<float>(cells);
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t h = seed * 1000003u + j * n + i;
      float x = layer.x0 + dx * static_cast<float>(i), y = layer.y0 + dy * static_cast<float>(j);
      if (i > 0 && i < cells && j > 0 && j < cells) {
        x += (Unit(h * 3) - 0.5f) * 0.6f * dx;
        y += (Unit(h * 3 + 1) - 0.5f) * 0.6f * dy;
      }
      vertices.push_back({x, y, layer.z, 0.3f + 0.7f * Unit(h * 5), 0.3f + 0.7f * Unit(h * 5 + 1),
                          0.3f + 0.7f * Unit(h * 5 + 2), x * 1.7f + 0.1f, y * 1.3f - 0.2f});
    }
  }
  for (uint32_t j = 0; j < cells; ++j) {
    for (uint32_t i = 0; i < cells; ++i) {
      const uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      // Alternate the diagonal so edges run both ways.
      if ((i + j) % 2 == 0) {
        indices.insert(indices.end(), {a, b, d, a, d, c});
      } else {
        indices.insert(indices.end(), {a, b, c, b, d, c});
      }
    }
  }
}

// The spec's bilinear filter (LINEAR, REPEAT, level 0) of the RGBA8 texture.
void SampleTexture(const std::vector<uint8_t>& texels, double u, double v, double out[3]) {
  const double x = u * kTextureSize - 0.5, y = v * kTextureSize - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double a = x - fx, b = y - fy;
  auto wrap = [](long i) { return static_cast<uint32_t>(((i % long(kTextureSize)) + long(kTextureSize)) % long(kTextureSize)); };
  const uint32_t i0 = wrap(long(fx)), i1 = wrap(long(fx) + 1), j0 = wrap(long(fy)), j1 = wrap(long(fy) + 1);
  for (int c = 0; c < 3; ++c) {
    auto t = [&](uint32_t i, uint32_t j) { return texels[(j * kTextureSize + i) * 4 + c] / 255.0; };
    out[c] = (1 - a) * (1 - b) * t(i0, j0) + a * (1 - b) * t(i1, j0) + (1 - a) * b * t(i0, j1) + a * b * t(i1, j1);
  }
}

struct Reference {
  std::vector<uint32_t> color;
  std::vector<double> depth;
};

// Rasterizes one triangle into the reference (see the top of the file).
void ReferenceTriangle(const Vertex& v0, const Vertex& v1, const Vertex& v2,
                       const std::vector<uint8_t>& texels, Reference& ref) {
  const double cx[3] = {v0.x, v1.x, v2.x}, cy[3] = {v0.y, v1.y, v2.y};
  const samples::SnappedTriangle t = samples::SnapTriangle(cx, cy, kSize, kSize);
  if (t.degenerate) return;
  int64_t min_x, min_y, max_x, max_y;
  samples::PixelBounds(t, kSize, kSize, &min_x, &min_y, &max_x, &max_y);
  for (int64_t py = min_y; py <= max_y; ++py) {
    for (int64_t px = min_x; px <= max_x; ++px) {
      int64_t e[3];
      if (!samples::Covers(t, px * 256 + 128, py * 256 + 128, e)) continue;
      const size_t at = size_t(py) * kSize + size_t(px);
      const double z = v0.z;  // constant per layer
      if (!(z < ref.depth[at])) continue;
      ref.depth[at] = z;
      const double total = double(e[0]) + double(e[1]) + double(e[2]);
      const double w[3] = {e[0] / total, e[1] / total, e[2] / total};
      auto lerp = [&](float Vertex::*f) { return w[0] * v0.*f + w[1] * v1.*f + w[2] * v2.*f; };
      double tex[3];
      SampleTexture(texels, lerp(&Vertex::u), lerp(&Vertex::v), tex);
      const double c[3] = {lerp(&Vertex::r) * tex[0], lerp(&Vertex::g) * tex[1], lerp(&Vertex::b) * tex[2]};
      uint32_t packed = 0xff000000u;
      for (int i = 0; i < 3; ++i) packed |= static_cast<uint32_t>(std::lround(std::clamp(c[i], 0.0, 1.0) * 255)) << (8 * i);
      ref.color[at] = packed;
    }
  }
}

samples::Outcome Run(samples::Context& ctx, const samples::Options& options) {
  const uint32_t cells = samples::SizeOr(options, 30);
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<uint32_t> layer_first_vertex;
  for (uint32_t l = 0; l < 4; ++l) {
    layer_first_vertex.push_back(static_cast<uint32_t>(vertices.size()));
    std::vector<uint32_t> layer_indices;
    BuildLayer(kLayers[l], cells, l + 1, vertices, layer_indices);
    if (l == 0) indices = layer_indices;  // every layer has the same index pattern
  }
  const std::vector<uint8_t> texels = MakeTexture();

  samples::RenderTarget target =
      samples::CreateRenderTarget(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_D32_SFLOAT, kSize, kSize);
  const samples::Texture texture =
      samples::CreateTexture(ctx, texels, kTextureSize, kTextureSize, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);

  samples::GraphicsPipelineDesc desc;
  desc.vertex_shader = "textured_scene.vert";
  desc.fragment_shader = "textured_scene.frag";
  desc.vertex_layout.bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_layout.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                   {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                                   {2, 0, VK_FORMAT_R32G32_SFLOAT, 24}};
  desc.depth_test = true;
  desc.set_bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  samples::GraphicsPipeline pipeline = samples::CreateGraphicsPipeline(ctx, options, desc, target);

  const VkDescriptorSet set = samples::CreateTextureSet(ctx, pipeline, texture);

  samples::HostBuffer vertex_buffer =
      ctx.CreateHostBuffer(vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(vertex_buffer.mapped, vertices.data(), vertices.size() * sizeof(Vertex));
  samples::HostBuffer index_buffer = ctx.CreateHostBuffer(indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  std::memcpy(index_buffer.mapped, indices.data(), indices.size() * 4);
  for (const samples::HostBuffer* b : {&vertex_buffer, &index_buffer}) ctx.FlushToDevice(*b);
  samples::HostBuffer pixels = ctx.CreateHostBuffer(VkDeviceSize{kSize} * kSize * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  samples::Outcome outcome;
  outcome.setup_ms = ctx.SinceStartMs();
  outcome.dispatch_ms = ctx.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdUploadTexture(commands, texture);

    VkClearValue clears[2];
    clears[0].color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = target.render_pass;
    begin.framebuffer = target.framebuffer;
    begin.renderArea = {{0, 0}, {kSize, kSize}};
    begin.clearValueCount = 2;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(commands, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout, 0, 1, &set, 0, nullptr);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(commands, 0, 1, &vertex_buffer.buffer, &offset);
    vkCmdBindIndexBuffer(commands, index_buffer.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (uint32_t l = 0; l < 4; ++l) {
      vkCmdDrawIndexed(commands, static_cast<uint32_t>(indices.size()), 1, 0,
                       static_cast<int32_t>(layer_first_vertex[l]), 0);
    }
    vkCmdEndRenderPass(commands);
    samples::CmdCopyImageToHost(commands, target.color, pixels);
  });
  ctx.InvalidateFromDevice(pixels);

  const auto* rgba = static_cast<const uint8_t*>(pixels.mapped);
  const std::string path = options.output.empty() ? "textured_scene.png" : options.output;
  if (!samples::WritePng(path, kSize, kSize, rgba)) {
    std::fprintf(stderr, "textured_scene: cannot write %s\n", path.c_str());
    return outcome;
  }

  Reference ref{std::vector<uint32_t>(size_t{kSize} * kSize, 0xff000000u),
                std::vector<double>(size_t{kSize} * kSize, 1.0)};
  for (uint32_t l = 0; l < 4; ++l) {
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      const Vertex* v = vertices.data() + layer_first_vertex[l];
      ReferenceTriangle(v[indices[t]], v[indices[t + 1]], v[indices[t + 2]], texels, ref);
    }
  }
  uint64_t coverage_differs = 0, color_differs = 0, covered = 0;
  int worst = 0;
  samples::MismatchReport report("pixels");
  for (size_t i = 0; i < ref.color.size(); ++i) {
    uint32_t got;
    std::memcpy(&got, rgba + i * 4, 4);
    const uint32_t want = ref.color[i];
    covered += ref.depth[i] < 1.0 ? 1 : 0;
    const bool got_background = got == 0xff000000u, want_background = want == 0xff000000u;
    if (got_background != want_background) {
      ++coverage_differs;
      continue;
    }
    int diff = 0;
    for (int c = 0; c < 4; ++c) {
      diff = std::max(diff, std::abs(int((got >> (8 * c)) & 0xff) - int((want >> (8 * c)) & 0xff)));
    }
    worst = std::max(worst, diff);
    if (diff > kTolerance) {
      ++color_differs;
      char detail[96];
      std::snprintf(detail, sizeof(detail), "pixel (%zu, %zu) is 0x%08x, expected 0x%08x", i % kSize, i / kSize, got,
                    want);
      report.Fail(i, detail);
    }
  }
  const uint64_t budget = ref.color.size() / 2000;
  std::printf("textured_scene: %zu triangles in 4 layers, %llu pixels covered; %llu pixels differ in coverage "
              "(budget %llu), %llu in color beyond %d/255 (worst %d/255); wrote %s\n",
              4 * indices.size() / 3, static_cast<unsigned long long>(covered),
              static_cast<unsigned long long>(coverage_differs), static_cast<unsigned long long>(budget),
              static_cast<unsigned long long>(color_differs), kTolerance, worst, path.c_str());
  outcome.correct = coverage_differs <= budget && color_differs == 0 && covered > ref.color.size() / 2;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "textured_scene", Run); }
