// thesis_triangle: the graphics program of Chandra's 2018 thesis ("Developing a Simulation
// Framework for Vulkan", section 4.3), as an ordinary Vulkan program. An upright triangle, top
// middle (0, -1), bottom right (1, 1), bottom left (-1, 1), goes through a vertex shader that
// rotates it 90 degrees clockwise on screen ((x, y) -> (-y, x), the thesis's Appendix C) and a
// fragment shader that paints it red (Appendix D), into a 256x256 R8G8B8A8_UNORM image cleared
// to black, in a render pass with one subpass. The image is copied to a buffer, written as a
// PNG (--out, default thesis_triangle.png) and checked pixel for pixel against a CPU reference
// of the Vulkan rasterization rules written here: vertices snapped to 1/256 pixel, coverage at
// pixel centres, the top-left rule for centres on an edge (spec "Rasterization": "Polygons").
//
// The rotated triangle is (1, 0), (-1, 1), (-1, -1) in normalized coordinates: (256, 128),
// (0, 256), (0, 0) in framebuffer coordinates. A pixel (x, y) is red when its centre lies
// strictly between the edges y = x / 2 and y = 256 - x / 2; no centre lies on an edge, so the
// image is 32768 red pixels (half the image, the triangle's area) whatever the fill rule.
//
// Where this differs from the thesis's listed fragments, and why: the thesis lists only its
// first 100 fragments, as (row, column): row r covers columns 0..2r for rows 0 to 9, ending at
// (9, 18). Those are exactly the red pixels of rows 0-9 here. Its total is missing from the text
// ("we got covered fragments"), and its rasterizer was not Vulkan's: it tested "every pixel ...
// if it lies within the triangle or on edge", with no sub-pixel snapping and no fill rule. If it
// tested pixels' integer corners inclusively, the upper half agrees (a corner on y = x / 2
// and the centre half a pixel further both fall inside), but from row 128 down it would add the
// pixels whose corner lies on y = 256 - x / 2 (row 128 all 256 columns instead of 255, and each
// later row r columns 0..512-2r instead of 0..510-2r): pixels the Vulkan rules exclude, since
// their centres lie outside the triangle. Its Figure 4.7 cannot settle it at this precision.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/render_app.h"

namespace {

constexpr uint32_t kSize = 256;
constexpr uint32_t kRed = 0xff0000ffu;    // R8G8B8A8_UNORM (1, 0, 0, 1), little-endian
constexpr uint32_t kBlack = 0xff000000u;  // the clear color (0, 0, 0, 1)

struct Vertex {
  float x, y, z;
};
constexpr Vertex kTriangle[3] = {{0, -1, 0}, {1, 1, 0}, {-1, 1, 0}};

// The CPU reference: which pixels a triangle with these normalized-device vertices covers in a
// size x size framebuffer under the Vulkan rules, in exact integer arithmetic.
std::vector<bool> ReferenceCoverage(const double (&ndc)[3][2], uint32_t size) {
  struct Point {
    int64_t x, y;  // 1/256 pixel
  };
  Point v[3];
  for (int i = 0; i < 3; ++i) {
    // Viewport transform (x, y, width, height = 0, 0, size, size), then round to nearest even.
    const double fx = (ndc[i][0] + 1.0) * size / 2.0, fy = (ndc[i][1] + 1.0) * size / 2.0;
    v[i] = {static_cast<int64_t>(std::nearbyint(fx * 256)), static_cast<int64_t>(std::nearbyint(fy * 256))};
  }
  std::vector<bool> covered(size_t{size} * size, false);
  const int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
  if (area == 0) return covered;
  for (uint32_t py = 0; py < size; ++py) {
    for (uint32_t px = 0; px < size; ++px) {
      const Point p{int64_t{px} * 256 + 128, int64_t{py} * 256 + 128};
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e) {
        const Point a = v[e], b = v[(e + 1) % 3], c = v[(e + 2) % 3];
        const int64_t dx = b.x - a.x, dy = b.y - a.y;
        // Which side of a->b the point is on, signed so that the interior is positive.
        const int64_t side = (dx * (p.y - a.y) - dy * (p.x - a.x)) * (area > 0 ? 1 : -1);
        if (side > 0) continue;
        if (side < 0) {
          inside = false;
          continue;
        }
        // On the edge: a top edge (horizontal, the third vertex below it, y grows down) or a
        // left edge (the interior lies to its right at the same height) owns the point.
        const bool top = dy == 0 && c.y > a.y;
        const bool left = dy != 0 && ((c.x - a.x) * dy - dx * (c.y - a.y)) * dy > 0;
        inside = top || left;
      }
      covered[size_t{py} * size + px] = inside;
    }
  }
  return covered;
}

samples::Outcome Run(samples::Context& ctx, const samples::Options& options) {
  VkDevice device = ctx.device();
  samples::RenderTarget target =
      samples::CreateRenderTarget(ctx, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, kSize, kSize);
  samples::GraphicsPipelineDesc desc;
  desc.vertex_shader = "thesis_triangle.vert";
  desc.fragment_shader = "thesis_triangle.frag";
  desc.vertex_layout.bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_layout.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  samples::GraphicsPipeline pipeline = samples::CreateGraphicsPipeline(ctx, options, desc, target);

  samples::HostBuffer vertices = ctx.CreateHostBuffer(sizeof(kTriangle), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(vertices.mapped, kTriangle, sizeof(kTriangle));
  ctx.FlushToDevice(vertices);
  samples::HostBuffer pixels = ctx.CreateHostBuffer(VkDeviceSize{kSize} * kSize * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  samples::Outcome outcome;
  outcome.setup_ms = ctx.SinceStartMs();
  outcome.dispatch_ms = ctx.SubmitAndWait([&](VkCommandBuffer commands) {
    VkClearValue clear{};
    clear.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = target.render_pass;
    begin.framebuffer = target.framebuffer;
    begin.renderArea = {{0, 0}, {kSize, kSize}};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(commands, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(commands, 0, 1, &vertices.buffer, &offset);
    vkCmdDraw(commands, 3, 1, 0, 0);
    vkCmdEndRenderPass(commands);
    samples::CmdCopyImageToHost(commands, target.color, pixels);
  });
  ctx.InvalidateFromDevice(pixels);
  (void)device;

  const auto* rgba = static_cast<const uint8_t*>(pixels.mapped);
  const std::string path = options.output.empty() ? "thesis_triangle.png" : options.output;
  if (!samples::WritePng(path, kSize, kSize, rgba)) {
    std::fprintf(stderr, "thesis_triangle: cannot write %s\n", path.c_str());
    return outcome;
  }

  // The reference: the vertex shader's rotation, then the rasterization rules.
  double ndc[3][2];
  for (int i = 0; i < 3; ++i) {
    ndc[i][0] = -kTriangle[i].y;
    ndc[i][1] = kTriangle[i].x;
  }
  const std::vector<bool> expected = ReferenceCoverage(ndc, kSize);
  samples::MismatchReport report("pixels");
  uint64_t red = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      uint32_t texel;
      std::memcpy(&texel, rgba + (size_t{y} * kSize + x) * 4, 4);
      const bool want_red = expected[size_t{y} * kSize + x];
      red += texel == kRed ? 1 : 0;
      if (texel != (want_red ? kRed : kBlack)) {
        char detail[96];
        std::snprintf(detail, sizeof(detail), "pixel (%u, %u) is 0x%08x, expected 0x%08x", x, y, texel,
                      want_red ? kRed : kBlack);
        report.Fail(size_t{y} * kSize + x, detail);
      }
    }
  }
  // The thesis's listed fragments, (row, column): row r covers columns 0..2r, rows 0 to 9.
  uint32_t thesis_listed = 0, thesis_agree = 0;
  for (uint32_t row = 0; row < 10; ++row) {
    for (uint32_t column = 0; column < kSize; ++column) {
      const bool listed = column <= 2 * row;
      thesis_listed += listed ? 1 : 0;
      thesis_agree += (expected[size_t{row} * kSize + column] == listed) ? 1 : 0;
    }
  }
  std::printf("thesis_triangle: %llu red pixels of %u (reference: the Vulkan rasterization rules), "
              "wrote %s\n",
              static_cast<unsigned long long>(red), kSize * kSize, path.c_str());
  std::printf("thesis_triangle: the thesis's %u listed fragments (rows 0-9): %s\n", thesis_listed,
              thesis_agree == 10 * kSize ? "the same pixels" : "DIFFERENT");
  outcome.correct = report.Summarize(uint64_t{kSize} * kSize) && red == 32768 && thesis_agree == 10 * kSize;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "thesis_triangle", Run); }
