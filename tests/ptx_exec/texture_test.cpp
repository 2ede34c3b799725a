// PTX's texture and surface instructions on the PTX executor (ptx_exec/handlers_texture.cpp),
// with hand-written kernels and images of the graphics texture unit: each result is compared
// with what the same image object answers to the same request when called directly (the
// SPIR-V path's handlers call it the same way), and with values known from the texel data, so
// the coordinates, layers, offsets, levels, gather components and byte offsets are checked as
// well as the plumbing. Bad handles and mismatched surface access sizes fault by name.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <string>
#include <vector>

#include "graphics/texture_unit.h"
#include "ptx_exec/program.h"

namespace vksim::ptx_exec {
namespace {

// A 2-D RGBA32F image of `layers` layers, `levels` levels (each half the size), texel
// (x, y, layer, level) = (x, y, layer, level) + 0.25.
struct TestImage {
  std::vector<std::vector<float>> storage;
  graphics::SampledImage image;
  TestImage(uint32_t w, uint32_t h, uint32_t layers, uint32_t levels, graphics::FormatId format = graphics::FormatId::kR32G32B32A32_SFLOAT) {
    const graphics::FormatInfo& info = graphics::LookUpFormat(format);
    image.format = &info;
    image.dimensions = 2;
    image.layer_count = layers;
    image.level_count = levels;
    storage.resize(levels);
    for (uint32_t level = 0; level < levels; ++level) {
      const uint32_t lw = std::max(1u, w >> level), lh = std::max(1u, h >> level);
      const size_t layer_floats = size_t{lw} * lh * info.texel_bytes / 4;
      storage[level].assign(layer_floats * layers, 0.0f);
      if (info.texel_bytes == 16) {
        for (uint32_t layer = 0; layer < layers; ++layer) {
          for (uint32_t y = 0; y < lh; ++y) {
            for (uint32_t x = 0; x < lw; ++x) {
              float* t = &storage[level][layer * layer_floats + (size_t{y} * lw + x) * 4];
              t[0] = x + 0.25f;
              t[1] = y + 0.25f;
              t[2] = layer + 0.25f;
              t[3] = level + 0.25f;
            }
          }
        }
      }
      auto* data = reinterpret_cast<std::byte*>(storage[level].data());
      image.levels[level] = {&info, data, lw, lh, 1, size_t{lw} * info.texel_bytes, layer_floats * 4};
    }
    image.layer_pitch = image.levels[0].slice_pitch;
  }
};

graphics::SamplerState NearestClamp() {
  graphics::SamplerState s;
  s.min_filter = s.mag_filter = graphics::Filter::kNearest;
  s.mipmap_mode = graphics::MipmapMode::kNearest;
  s.address = {graphics::AddressMode::kClampToEdge, graphics::AddressMode::kClampToEdge,
               graphics::AddressMode::kClampToEdge};
  s.max_lod = 16;
  return s;
}

graphics::SamplerState LinearClamp() {
  graphics::SamplerState s = NearestClamp();
  s.min_filter = s.mag_filter = graphics::Filter::kLinear;
  s.mipmap_mode = graphics::MipmapMode::kLinear;
  return s;
}

std::string Kernel(const std::string& params, const std::string& body) {
  return ".version 7.8\n.target sm_80\n.address_size 64\n.visible .entry k(" + params +
         ")\n{\n  .reg .pred %p<4>;\n  .reg .b32 %r<32>;\n  .reg .f32 %f<32>;\n  .reg .b64 %rd<16>;\n" + body +
         "\n  ret;\n}\n";
}

// Stores the four words {%r0..} / {%f0..} of each lane at out[lane * 4].
const char* kStoreFloats =
    "  mov.u32 %r31, %tid.x;\n  mul.wide.u32 %rd15, %r31, 16;\n  add.s64 %rd15, %rd1, %rd15;\n"
    "  st.global.v4.f32 [%rd15], {%f1, %f2, %f3, %f4};\n";

struct KernelRun {
  PtxLaunchResult result;
  std::string build_error;
  std::vector<float> out;
};

// One CTA of 32 threads; `out` (the first parameter) holds `out_floats` floats.
KernelRun RunKernel(const std::string& text, std::vector<PtxArgument> extra, size_t out_floats = 32 * 4) {
  KernelRun run;
  PtxProgramOptions options;
  options.block_size = simt::Dim3{32, 1, 1};
  PtxBuildResult built = BuildPtxProgram(text, "k", options);
  if (!built.program) {
    run.build_error = built.error;
    return run;
  }
  run.out.assign(out_floats, -1.0f);
  PtxLaunch launch;
  launch.program = built.program.get();
  launch.arguments.push_back(PtxArgument::Buffer(run.out.data(), run.out.size() * 4));
  for (PtxArgument& a : extra) launch.arguments.push_back(std::move(a));
  run.result = RunPtxKernel(launch);
  return run;
}

float F(uint32_t w) { return std::bit_cast<float>(w); }

TEST(PtxTextures, IntegerCoordinatesFetchTexelsOfALayerAndLevel) {
  TestImage t(8, 4, 3, 2);
  const graphics::TextureImage image(t.image);
  // Lane l fetches texel (l % 8 - 1, 1) of layer 2 at level l / 16, offset +1 in x: lanes with
  // x outside the level read zero.
  const std::string body =
      "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd2, [tex];\n  mov.u32 %r1, %tid.x;\n"
      "  and.b32 %r2, %r1, 7;\n  sub.s32 %r2, %r2, 1;\n  mov.u32 %r3, 1;\n  mov.u32 %r4, 2;\n"
      "  shr.u32 %r5, %r1, 4;\n  mov.u32 %r6, 1;\n"
      "  tex.level.a2d.v4.f32.s32 {%f1, %f2, %f3, %f4}, [%rd2, {%r4, %r2, %r3, %r3}], %r5, {%r6, %r6};\n" +
      std::string(kStoreFloats);
  KernelRun run = RunKernel(Kernel(".param .u64 out, .param .u64 tex", body), {PtxArgument::Texture(&image, nullptr)});
  ASSERT_EQ(run.build_error, "");
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t l = 0; l < 32; ++l) {
    const int32_t x = static_cast<int32_t>(l % 8) - 1 + 1, level = static_cast<int32_t>(l / 16);
    const simt::TexelWords want = image.Load({x, 2, 0}, 2, level);  // y = 1 + offset 1
    for (int c = 0; c < 4; ++c) EXPECT_EQ(run.out[l * 4 + c], F(want.words[c])) << "lane " << l << " component " << c;
    if (level == 0 && x < 8) {
      EXPECT_EQ(run.out[l * 4 + 0], x + 0.25f);
      EXPECT_EQ(run.out[l * 4 + 2], 2.25f);
    }
  }
}

TEST(PtxTextures, SamplingAtALevelAndWithGradientsMatchesTheTextureUnit) {
  TestImage t(8, 8, 1, 3);
  const graphics::TextureImage image(t.image);
  const graphics::TextureSampler linear(LinearClamp());
  // u = (lane + 0.5) / 32, v = 0.3; tex.level at lod lane / 12; tex.grad with dx = (lane / 64, 0).
  const std::string body =
      "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd2, [tex];\n  mov.u32 %r1, %tid.x;\n"
      "  cvt.rn.f32.u32 %f10, %r1;\n  add.f32 %f11, %f10, 0f3F000000;\n  mul.f32 %f11, %f11, 0f3D000000;\n"
      "  mov.f32 %f12, 0f3E99999A;\n  div.rn.f32 %f13, %f10, 0f41400000;\n"
      "  tex.level.2d.v4.f32.f32 {%f1, %f2, %f3, %f4}, [%rd2, {%f11, %f12}], %f13;\n" + std::string(kStoreFloats) +
      "  mul.f32 %f14, %f10, 0f3C800000;\n  mov.f32 %f15, 0f00000000;\n"
      "  tex.grad.2d.v4.f32.f32 {%f1, %f2, %f3, %f4}, [%rd2, {%f11, %f12}], {%f14, %f15}, {%f15, %f15};\n"
      "  add.s64 %rd15, %rd15, 512;\n  st.global.v4.f32 [%rd15], {%f1, %f2, %f3, %f4};\n";
  const KernelRun run = RunKernel(Kernel(".param .u64 out, .param .u64 tex", body), {PtxArgument::Texture(&image, &linear)}, 32 * 8);
  ASSERT_EQ(run.build_error, "");
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  const std::vector<float>& out = run.out;
  bool some_between_levels = false;
  for (uint32_t l = 0; l < 32; ++l) {
    simt::SampleRequest req;
    req.coord = {(static_cast<float>(l) + 0.5f) * 0.03125f, std::bit_cast<float>(0x3E99999Au), 0};
    req.lod_source = simt::LodSource::kExplicit;
    req.lod = static_cast<float>(l) / 12.0f;
    const simt::TexelWords want = image.Sample(linear, req);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out[l * 4 + c], F(want.words[c])) << "level, lane " << l;
    some_between_levels = some_between_levels || (out[l * 4 + 3] > 0.25f && out[l * 4 + 3] < 1.25f);
    req.lod_source = simt::LodSource::kGradients;
    req.ddx = {static_cast<float>(l) * 0.015625f, 0, 0};
    req.ddy = {0, 0, 0};
    const simt::TexelWords grad = image.Sample(linear, req);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out[128 + l * 4 + c], F(grad.words[c])) << "grad, lane " << l;
  }
  EXPECT_TRUE(some_between_levels) << "the levels were blended somewhere (alpha holds the level)";
}

TEST(PtxTextures, GathersQueriesAndSeparateSamplers) {
  TestImage t(4, 4, 1, 3);
  const graphics::TextureImage image(t.image);
  const graphics::TextureSampler nearest(NearestClamp());
  // tld4.g at (0.5, 0.5) with the sampler as its own handle: the y of the 2x2 footprint (1, 2).
  const std::string body =
      "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd2, [img];\n  ld.param.u64 %rd3, [smp];\n"
      "  mov.f32 %f10, 0f3F000000;\n"
      "  tld4.g.2d.v4.f32.f32 {%f1, %f2, %f3, %f4}, [%rd2, %rd3, {%f10, %f10}];\n" + std::string(kStoreFloats) +
      "  txq.width.b32 %r1, [%rd2];\n  txq.level.height.b32 %r2, [%rd2], 1;\n"
      "  txq.num_mipmap_levels.b32 %r3, [%rd2];\n  txq.array_size.b32 %r4, [%rd2];\n"
      "  st.global.v4.u32 [%rd15+512], {%r1, %r2, %r3, %r4};\n";
  const KernelRun run = RunKernel(Kernel(".param .u64 out, .param .u64 img, .param .u64 smp", body),
                                  {PtxArgument::Texture(&image, nullptr), PtxArgument::Texture(nullptr, &nearest)}, 32 * 8);
  ASSERT_EQ(run.build_error, "");
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  const std::vector<float>& out = run.out;
  simt::SampleRequest req;
  req.coord = {0.5f, 0.5f, 0};
  const simt::TexelWords want = image.Gather(nearest, req, 1);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c], F(want.words[c]));
  EXPECT_EQ(out[0], 2.25f);  // (i0, j1): row 2
  EXPECT_EQ(out[3], 1.25f);  // (i0, j0): row 1
  uint32_t queries[4];
  std::memcpy(queries, &out[128], 16);
  EXPECT_EQ(queries[0], 4u);
  EXPECT_EQ(queries[1], 2u);
  EXPECT_EQ(queries[2], 3u);
  EXPECT_EQ(queries[3], 1u);
}

TEST(PtxTextures, SurfacesMoveRawTexelsAtByteOffsetsAndDropOutOfRangeWrites) {
  TestImage t(4, 2, 1, 1);
  const graphics::TextureImage image(t.image);
  // Lane l writes (l, l+1, l+2, l+3) as raw words to texel (l - 2, 1) (x in bytes, .zero), then
  // reads texel (l % 4, 0) back; lanes 0, 1 and 6.. are outside and their writes are dropped.
  const std::string body =
      "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd2, [surf];\n  mov.u32 %r1, %tid.x;\n"
      "  add.u32 %r2, %r1, 1;\n  add.u32 %r3, %r1, 2;\n  add.u32 %r4, %r1, 3;\n"
      "  sub.s32 %r5, %r1, 2;\n  shl.b32 %r5, %r5, 4;\n  mov.u32 %r6, 1;\n"
      "  sust.b.2d.v4.b32.zero [%rd2, {%r5, %r6}], {%r1, %r2, %r3, %r4};\n"
      "  and.b32 %r7, %r1, 3;\n  shl.b32 %r7, %r7, 4;\n  mov.u32 %r8, 0;\n"
      "  suld.b.2d.v4.b32.zero {%f1, %f2, %f3, %f4}, [%rd2, {%r7, %r8}];\n" + std::string(kStoreFloats) +
      "  suq.width.b32 %r9, [%rd2];\n  st.global.u32 [%rd15+512], %r9;\n";
  KernelRun run = RunKernel(Kernel(".param .u64 out, .param .u64 surf", body), {PtxArgument::Texture(&image, nullptr)});
  ASSERT_EQ(run.build_error, "");
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t x = 0; x < 4; ++x) {
    const uint32_t lane = x + 2;
    const float* texel = &t.storage[0][(4 + x) * 4];
    for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(std::bit_cast<uint32_t>(texel[c]), lane + c) << "texel " << x;
  }
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(run.out[l * 4], (l % 4) + 0.25f);  // row 0 untouched
}

TEST(PtxTextures, BadHandlesAndMismatchedSurfaceSizesFault) {
  TestImage t(4, 2, 1, 1);
  const graphics::TextureImage image(t.image);
  const std::string read = "  ld.param.u64 %rd1, [out];\n  ld.param.u64 %rd2, [surf];\n  mov.u32 %r1, 0;\n";
  // A handle the kernel made itself.
  KernelRun forged = RunKernel(Kernel(".param .u64 out, .param .u64 surf",
                                read + "  add.s64 %rd2, %rd2, 8;\n  suld.b.2d.v4.b32.zero {%r2, %r3, %r4, %r5}, [%rd2, {%r1, %r1}];"),
                         {PtxArgument::Texture(&image, nullptr)});
  ASSERT_EQ(forged.build_error, "");
  EXPECT_EQ(forged.result.fault.kind, simt::FaultKind::kInvalidHandle) << forged.result.fault.Describe();
  // A buffer passed where the kernel reads a texture.
  std::vector<float> not_an_image(16);
  KernelRun buffer = RunKernel(Kernel(".param .u64 out, .param .u64 surf",
                                read + "  tex.2d.v4.f32.s32 {%f1, %f2, %f3, %f4}, [%rd2, {%r1, %r1}];"),
                         {PtxArgument::Buffer(not_an_image.data(), 64)});
  EXPECT_EQ(buffer.result.fault.kind, simt::FaultKind::kInvalidHandle) << buffer.result.fault.Describe();
  // A 4-byte access to 16-byte texels is not reinterpreted.
  KernelRun size = RunKernel(Kernel(".param .u64 out, .param .u64 surf", read + "  suld.b.2d.b32.zero %r2, [%rd2, {%r1, %r1}];"),
                       {PtxArgument::Texture(&image, nullptr)});
  EXPECT_EQ(size.result.fault.kind, simt::FaultKind::kOutOfBoundsAccess) << size.result.fault.Describe();
  EXPECT_NE(size.result.fault.detail.find("16-byte texels"), std::string::npos) << size.result.fault.detail;
  // .trap outside the image.
  KernelRun trap = RunKernel(Kernel(".param .u64 out, .param .u64 surf",
                              read + "  mov.u32 %r6, 64;\n  suld.b.2d.v4.b32.trap {%r2, %r3, %r4, %r5}, [%rd2, {%r6, %r1}];"),
                       {PtxArgument::Texture(&image, nullptr)});
  EXPECT_EQ(trap.result.fault.kind, simt::FaultKind::kOutOfBoundsAccess) << trap.result.fault.Describe();
  // A null descriptor's handle reads zero.
  KernelRun null = RunKernel(Kernel(".param .u64 out, .param .u64 surf",
                              read + "  tex.2d.v4.f32.s32 {%f1, %f2, %f3, %f4}, [%rd2, {%r1, %r1}];\n" + kStoreFloats),
                       {PtxArgument::Texture(nullptr, nullptr)});
  ASSERT_FALSE(null.result.fault) << null.result.fault.Describe();
  EXPECT_EQ(null.out[0], 0.0f);
}

TEST(PtxTextures, MalformedTextureInstructionsAreRefusedAtBuild) {
  PtxProgramOptions options;
  const std::string params = ".param .u64 out, .param .u64 tex";
  const char* bodies[][2] = {
      {"  ld.param.u64 %rd2, [tex];\n  tex.v4.f32.f32 {%f1, %f2, %f3, %f4}, [%rd2, {%f5, %f6}];", "needs a geometry"},
      {"  ld.param.u64 %rd2, [tex];\n  tex.2d.v4.f32.f32 {%f1, %f2, %f3, %f4}, [%rd2, {%f5}];", "takes 2 coordinates"},
      {"  ld.param.u64 %rd2, [tex];\n  tex.2d.v4.f32.f32 {%f1, %f2, %f3, %f4}, [tex, {%f5, %f6}];", "texture references by name"},
      {"  ld.param.u64 %rd2, [tex];\n  suld.p.2d.v4.b32.trap {%r1, %r2, %r3, %r4}, [%rd2, {%r5, %r6}];", "unsupported modifier .p"},
      {"  ld.param.u64 %rd2, [tex];\n  tex.2dms.v4.f32.s32 {%f1, %f2, %f3, %f4}, [%rd2, {%r5, %r6, %r7, %r8}];", "multisampled"},
  };
  for (const auto& [body, why] : bodies) {
    SCOPED_TRACE(body);
    const PtxBuildResult built = BuildPtxProgram(Kernel(params, body), "k", options);
    EXPECT_EQ(built.program, nullptr);
    EXPECT_NE(built.error.find(why), std::string::npos) << built.error;
  }
}

}  // namespace
}  // namespace vksim::ptx_exec
