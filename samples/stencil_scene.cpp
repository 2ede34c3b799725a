// stencil_scene: a textured, blended, multisampled, stencil-masked scene of several draws, as an
// ordinary Vulkan program, checked against a CPU reference written here from the spec's rules
// (issue 14).
//
// One render pass at 4 samples per pixel (--size x --size, default 256), a combined
// depth/stencil attachment and a resolve attachment, four pipelines, five draws in order:
//   1. the mask: a star of 12 triangles around the centre writes stencil 1 (REPLACE, compare
//      ALWAYS) and no color (write mask 0);
//   2. a textured rectangle over the whole image where the stencil is 1 (EQUAL): a 16x16 RGBA8
//      checker-like texture, NEAREST, its texels 1/16 of the image wide so no pixel centre lies
//      on a texel border;
//   3. a fan of 24 colored triangles, alpha 0.55, blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA for
//      color and alpha) where the stencil is not 1 (NOT_EQUAL);
//   4. and 5. two large triangles of alpha 0.3, blended over everything (stencil test off).
// The multisampled color resolves into the single-sampled image at the end of the subpass; that
// image is copied out, written as a PNG (--out, default stencil_scene.png) and compared with the
// reference, which keeps every sample: coverage of the standard 4 sample locations by the
// rasterization rules (samples/common/reference_raster.h: 1/256-pixel snapping, the top-left
// rule), the stencil test and operation per sample, one color per pixel and triangle evaluated at
// the pixel centre (no sample shading: the spec shades once per pixel), the texture by NEAREST
// at the interpolated coordinate, blending per sample in 8-bit UNORM (each result rounded, as the
// attachment stores it), and the resolve as the rounded mean of the 4 samples.
// Tolerance: 2/255 per channel (rounding of blends and of the mean may differ by one step on a
// driver that rounds ties another way); coverage (whether a pixel's resolved value comes from
// the same set of covered samples) may differ on 1 pixel in 2000, for drivers that snap or break
// ties otherwise (vksim follows the rules above exactly).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/reference_raster.h"
#include "common/render_app.h"

namespace {

constexpr uint32_t kSamples = 4;
constexpr uint32_t kTextureSize = 16;
constexpr int kTolerance = 2;
// The standard locations of 4 samples in 1/256 pixel.
constexpr int64_t kSampleX[kSamples] = {96, 224, 32, 160}, kSampleY[kSamples] = {32, 96, 160, 224};
constexpr float kClear[4] = {0.1f, 0.15f, 0.3f, 1.0f};

struct Vertex {
  float x, y;
  float r, g, b, a;
  float u, v;
};

enum class Kind { kMask, kTextured, kOutside, kOver };
struct Draw {
  Kind kind;
  uint32_t first, count;  // vertices (triangle lists)
};

float Unit(uint32_t h) { return static_cast<float>(samples::Hash32(h) >> 8) / static_cast<float>(1u << 24); }

std::vector<uint8_t> MakeTexture() {
  std::vector<uint8_t> texels(kTextureSize * kTextureSize * 4);
  for (uint32_t y = 0; y < kTextureSize; ++y) {
    for (uint32_t x = 0; x < kTextureSize; ++x) {
      uint8_t* t = &texels[(y * kTextureSize + x) * 4];
      const bool dark = (x + y) % 2 == 0;
      t[0] = static_cast<uint8_t>(dark ? 40 + 10 * x : 200);
      t[1] = static_cast<uint8_t>(dark ? 60 : 120 + 8 * y);
      t[2] = static_cast<uint8_t>(dark ? 180 : 30 + 12 * ((x * y) % 16));
      t[3] = 255;
    }
  }
  return texels;
}

// The scene's vertices and draws (see the top of the file).
void BuildScene(std::vector<Vertex>& vertices, std::vector<Draw>& draws) {
  auto triangle = [&](std::array<float, 2> a, std::array<float, 2> b, std::array<float, 2> c, std::array<float, 4> col) {
    for (auto p : {a, b, c}) vertices.push_back({p[0], p[1], col[0], col[1], col[2], col[3], 0, 0});
  };
  const float pi = static_cast<float>(M_PI);
  // 1. A 6-pointed star: 12 triangles from the centre, alternating radii.
  uint32_t first = 0;
  for (uint32_t i = 0; i < 12; ++i) {
    const float a0 = 2 * pi * float(i) / 12 + 0.1f, a1 = 2 * pi * float(i + 1) / 12 + 0.1f;
    const float r0 = i % 2 == 0 ? 0.8f : 0.35f, r1 = i % 2 == 0 ? 0.35f : 0.8f;
    triangle({0.03f, -0.02f}, {r0 * std::cos(a0), r0 * std::sin(a0)}, {r1 * std::cos(a1), r1 * std::sin(a1)},
             {1, 1, 1, 1});
  }
  draws.push_back({Kind::kMask, first, 36});
  // 2. The textured rectangle over the whole image: uv 0..1 across it.
  first = static_cast<uint32_t>(vertices.size());
  const Vertex corners[4] = {{-1, -1, 1, 1, 1, 1, 0, 0}, {1, -1, 1, 1, 1, 1, 1, 0},
                             {-1, 1, 1, 1, 1, 1, 0, 1}, {1, 1, 1, 1, 1, 1, 1, 1}};
  for (int i : {0, 1, 2, 1, 3, 2}) vertices.push_back(corners[i]);
  draws.push_back({Kind::kTextured, first, 6});
  // 3. A fan of 24 colored, half-transparent triangles around an off-centre point.
  first = static_cast<uint32_t>(vertices.size());
  for (uint32_t i = 0; i < 24; ++i) {
    const float a0 = 2 * pi * float(i) / 24, a1 = 2 * pi * float(i + 1) / 24;
    const float r = 0.75f + 0.5f * Unit(i);
    triangle({-0.1f, 0.12f}, {r * std::cos(a0) - 0.1f, r * std::sin(a0) + 0.12f},
             {r * std::cos(a1) - 0.1f, r * std::sin(a1) + 0.12f},
             {Unit(3 * i + 100), Unit(3 * i + 101), Unit(3 * i + 102), 0.55f});
  }
  draws.push_back({Kind::kOutside, first, 72});
  // 4, 5. Two large triangles over everything.
  first = static_cast<uint32_t>(vertices.size());
  triangle({-0.95f, 0.9f}, {0.7f, -0.97f}, {0.9f, 0.6f}, {0.9f, 0.8f, 0.1f, 0.3f});
  draws.push_back({Kind::kOver, first, 3});
  triangle({-0.9f, -0.85f}, {0.2f, -0.9f}, {-0.6f, 0.95f}, {0.1f, 0.9f, 0.7f, 0.3f});
  draws.push_back({Kind::kOver, first + 3, 3});
}

uint8_t ToUnorm8(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

struct Reference {
  uint32_t size;
  std::vector<std::array<uint8_t, 4>> color;  // per sample: pixel * kSamples + s
  std::vector<uint8_t> stencil;
};

void ReferenceDraw(const Draw& draw, const std::vector<Vertex>& vertices, const std::vector<uint8_t>& texels,
                   Reference& ref) {
  const uint32_t size = ref.size;
  for (uint32_t t = draw.first; t < draw.first + draw.count; t += 3) {
    const Vertex* v = &vertices[t];
    const double cx[3] = {v[0].x, v[1].x, v[2].x}, cy[3] = {v[0].y, v[1].y, v[2].y};
    const samples::SnappedTriangle tri = samples::SnapTriangle(cx, cy, size, size);
    if (tri.degenerate) continue;
    int64_t x0, y0, x1, y1;
    samples::PixelBounds(tri, size, size, &x0, &y0, &x1, &y1);
    for (int64_t py = y0; py <= y1; ++py) {
      for (int64_t px = x0; px <= x1; ++px) {
        // The color of the pixel: its centre's barycentrics (outside the triangle too).
        int64_t e[3];
        samples::Covers(tri, px * 256 + 128, py * 256 + 128, e);
        const double total = double(e[0]) + double(e[1]) + double(e[2]);
        auto lerp = [&](float Vertex::*f) { return (e[0] * v[0].*f + e[1] * v[1].*f + e[2] * v[2].*f) / total; };
        double src[4] = {lerp(&Vertex::r), lerp(&Vertex::g), lerp(&Vertex::b), lerp(&Vertex::a)};
        if (draw.kind == Kind::kTextured) {
          const auto tx = static_cast<uint32_t>(std::clamp(std::floor(lerp(&Vertex::u) * kTextureSize), 0.0, 15.0));
          const auto ty = static_cast<uint32_t>(std::clamp(std::floor(lerp(&Vertex::v) * kTextureSize), 0.0, 15.0));
          for (int c = 0; c < 4; ++c) src[c] *= texels[(ty * kTextureSize + tx) * 4 + c] / 255.0;
        }
        for (uint32_t s = 0; s < kSamples; ++s) {
          int64_t es[3];
          if (!samples::Covers(tri, px * 256 + kSampleX[s], py * 256 + kSampleY[s], es)) continue;
          const size_t at = (size_t(py) * size + size_t(px)) * kSamples + s;
          uint8_t& stencil = ref.stencil[at];
          std::array<uint8_t, 4>& dst = ref.color[at];
          switch (draw.kind) {
            case Kind::kMask:
              stencil = 1;
              break;
            case Kind::kTextured:
              if (stencil != 1) break;
              for (int c = 0; c < 4; ++c) dst[c] = ToUnorm8(src[c]);
              break;
            case Kind::kOutside:
            case Kind::kOver:
              if (draw.kind == Kind::kOutside && stencil == 1) break;
              for (int c = 0; c < 4; ++c) dst[c] = ToUnorm8(src[c] * src[3] + dst[c] / 255.0 * (1 - src[3]));
              break;
          }
        }
      }
    }
  }
}

VkFormat DepthStencilFormat(VkPhysicalDevice physical) {
  for (VkFormat format : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
    VkFormatProperties properties;
    vkGetPhysicalDeviceFormatProperties(physical, format, &properties);
    if (properties.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
  }
  throw samples::SampleError("no combined depth/stencil attachment format");
}

samples::Outcome Run(samples::Context& ctx, const samples::Options& options) {
  const uint32_t size = samples::SizeOr(options, 256);
  std::vector<Vertex> vertices;
  std::vector<Draw> draws;
  BuildScene(vertices, draws);
  const std::vector<uint8_t> texels = MakeTexture();

  samples::RenderTarget target = samples::CreateMultisampleTarget(
      ctx, VK_FORMAT_R8G8B8A8_UNORM, DepthStencilFormat(ctx.physical_device()), VK_SAMPLE_COUNT_4_BIT, size, size);
  const samples::Texture texture = samples::CreateTexture(ctx, texels, kTextureSize, kTextureSize, VK_FILTER_NEAREST,
                                                          VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);

  samples::GraphicsPipelineDesc desc;
  desc.vertex_shader = "stencil_scene_color.vert";
  desc.fragment_shader = "stencil_scene_color.frag";
  desc.vertex_layout.bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_layout.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 8}};
  desc.stencil_test = true;
  desc.stencil = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF, 1};
  desc.color_write_mask = 0;
  const samples::GraphicsPipeline mask = samples::CreateGraphicsPipeline(ctx, options, desc, target);
  desc.color_write_mask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                          VK_COLOR_COMPONENT_A_BIT;
  desc.stencil = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_NOT_EQUAL, 0xFF, 0, 1};
  desc.alpha_blend = true;
  const samples::GraphicsPipeline outside = samples::CreateGraphicsPipeline(ctx, options, desc, target);
  desc.stencil_test = false;
  const samples::GraphicsPipeline over = samples::CreateGraphicsPipeline(ctx, options, desc, target);
  desc.stencil_test = true;
  desc.alpha_blend = false;
  desc.stencil = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL, 0xFF, 0, 1};
  desc.vertex_shader = "stencil_scene.vert";
  desc.fragment_shader = "stencil_scene_textured.frag";
  desc.vertex_layout.attributes.push_back({2, 0, VK_FORMAT_R32G32_SFLOAT, 24});
  desc.set_bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  const samples::GraphicsPipeline textured = samples::CreateGraphicsPipeline(ctx, options, desc, target);

  const VkDescriptorSet set = samples::CreateTextureSet(ctx, textured, texture);

  samples::HostBuffer vertex_buffer =
      ctx.CreateHostBuffer(vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(vertex_buffer.mapped, vertices.data(), vertices.size() * sizeof(Vertex));
  ctx.FlushToDevice(vertex_buffer);
  samples::HostBuffer pixels = ctx.CreateHostBuffer(VkDeviceSize{size} * size * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  samples::Outcome outcome;
  outcome.setup_ms = ctx.SinceStartMs();
  outcome.dispatch_ms = ctx.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdUploadTexture(commands, texture);

    VkClearValue clears[3] = {};
    clears[0].color = {{kClear[0], kClear[1], kClear[2], kClear[3]}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = target.render_pass;
    begin.framebuffer = target.framebuffer;
    begin.renderArea = {{0, 0}, {size, size}};
    begin.clearValueCount = 3;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(commands, &begin, VK_SUBPASS_CONTENTS_INLINE);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(commands, 0, 1, &vertex_buffer.buffer, &offset);
    for (const Draw& draw : draws) {
      const samples::GraphicsPipeline& p = draw.kind == Kind::kMask       ? mask
                                           : draw.kind == Kind::kTextured ? textured
                                           : draw.kind == Kind::kOutside  ? outside
                                                                          : over;
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
      if (draw.kind == Kind::kTextured) {
        vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
      }
      vkCmdDraw(commands, draw.count, 1, draw.first, 0);
    }
    vkCmdEndRenderPass(commands);
    samples::CmdCopyImageToHost(commands, target.result(), pixels);
  });
  ctx.InvalidateFromDevice(pixels);

  const auto* rgba = static_cast<const uint8_t*>(pixels.mapped);
  const std::string path = options.output.empty() ? "stencil_scene.png" : options.output;
  if (!samples::WritePng(path, size, size, rgba)) {
    std::fprintf(stderr, "stencil_scene: cannot write %s\n", path.c_str());
    return outcome;
  }

  const size_t pixel_count = size_t{size} * size;
  std::array<uint8_t, 4> clear{};
  for (int c = 0; c < 4; ++c) clear[c] = ToUnorm8(kClear[c]);
  Reference ref{size, std::vector<std::array<uint8_t, 4>>(pixel_count * kSamples, clear),
                std::vector<uint8_t>(pixel_count * kSamples, 0)};
  for (const Draw& draw : draws) ReferenceDraw(draw, vertices, texels, ref);
  uint64_t differs = 0, masked = 0;
  int worst = 0;
  samples::MismatchReport report("pixels");
  for (size_t i = 0; i < pixel_count; ++i) {
    int diff = 0;
    for (int c = 0; c < 4; ++c) {
      double sum = 0;
      for (uint32_t s = 0; s < kSamples; ++s) sum += ref.color[i * kSamples + s][c] / 255.0;
      const int want = ToUnorm8(sum / kSamples);
      diff = std::max(diff, std::abs(int(rgba[i * 4 + c]) - want));
    }
    for (uint32_t s = 0; s < kSamples; ++s) masked += ref.stencil[i * kSamples + s];
    if (diff <= kTolerance) {
      worst = std::max(worst, diff);
      continue;
    }
    ++differs;
    char detail[96];
    std::snprintf(detail, sizeof(detail), "pixel (%zu, %zu) differs by %d/255", i % size, i / size, diff);
    report.Fail(i, detail);
  }
  const uint64_t budget = pixel_count / 2000;
  std::printf("stencil_scene: %zu draws, %zu triangles at %u samples, %llu samples stencil-masked; %llu pixels "
              "differ beyond %d/255 (budget %llu, worst within: %d/255); wrote %s\n",
              draws.size(), vertices.size() / 3, kSamples, static_cast<unsigned long long>(masked),
              static_cast<unsigned long long>(differs), kTolerance, static_cast<unsigned long long>(budget), worst,
              path.c_str());
  outcome.correct = differs <= budget && masked > pixel_count * kSamples / 8;  // the star covers over 1/8
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "stencil_scene", Run); }
