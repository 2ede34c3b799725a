// Hostile draws through graphics/ (see draw_inputs.h).
#include "fuzz/draw_inputs.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "graphics/draw.h"
#include "graphics/format.h"
#include "graphics/primitive_assembly.h"
#include "graphics/vertex_input.h"

namespace vksim::fuzz {

namespace {

constexpr uint32_t kTargetSize = 48;  // not a multiple of the 64-pixel tile
constexpr size_t kGuard = 64;
constexpr std::byte kGuardByte{0x5a};
constexpr uint32_t kMaxVertices = 512;
constexpr uint32_t kMaxInstances = 3;

// Reads the input front to back; past its end every read gives zeros.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  template <typename T>
  T Take() {
    T value{};
    const size_t n = std::min(sizeof(T), size_ - std::min(size_, at_));
    if (n > 0) std::memcpy(&value, data_ + at_, n);
    at_ += sizeof(T);
    return value;
  }
  const uint8_t* Rest(size_t* size) const {
    *size = size_ - std::min(size_, at_);
    return data_ + std::min(size_, at_);
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t at_ = 0;
};

// An attachment with guard bytes on both sides.
struct GuardedImage {
  std::vector<std::byte> bytes;
  graphics::SubresourceView view;
  GuardedImage(graphics::FormatId format, std::byte fill) {
    view.format = &graphics::LookUpFormat(format);
    view.width = view.height = kTargetSize;
    view.depth = 1;
    view.row_pitch = size_t{view.format->texel_bytes} * kTargetSize;
    view.slice_pitch = view.row_pitch * kTargetSize;
    bytes.assign(view.slice_pitch + 2 * kGuard, kGuardByte);
    std::fill(bytes.begin() + kGuard, bytes.end() - kGuard, fill);
    view.data = bytes.data() + kGuard;
  }
  bool GuardsIntact() const {
    return std::all_of(bytes.begin(), bytes.begin() + kGuard, [](std::byte b) { return b == kGuardByte; }) &&
           std::all_of(bytes.end() - kGuard, bytes.end(), [](std::byte b) { return b == kGuardByte; });
  }
};

// Colors each fragment from its first varying; discards where it is negative.
class CpuFragmentStage final : public graphics::FragmentStage {
 public:
  bool Shade(graphics::FragmentBatch& batch) override {
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      uint32_t word = batch.varying_count > 0 ? batch.varyings[size_t{lane} * batch.varying_count] : 0;
      float value;
      std::memcpy(&value, &word, 4);
      if (value < 0) batch.kept &= ~(1u << lane);
      for (uint32_t t = 0; t < batch.color_count; ++t) {
        batch.color[size_t{lane} * batch.color_count + t] = {word, word, word, 0x3f800000u};
      }
    }
    return true;
  }
  bool WritesDepth() const override { return false; }
};

}  // namespace

DrawOutcome RunDrawInput(const uint8_t* data, size_t size) {
  Reader in(data, size);
  DrawOutcome outcome;
  graphics::DrawInput input;
  graphics::RasterState& raster = input.raster;
  raster.viewport = {in.Take<float>(), in.Take<float>(), in.Take<float>(), in.Take<float>(),
                     in.Take<float>(), in.Take<float>()};
  raster.scissor = {in.Take<int32_t>(), in.Take<int32_t>(), in.Take<int32_t>(), in.Take<int32_t>()};
  // The render area lies inside the attachments (the ICD's contract with graphics/).
  const uint8_t area = in.Take<uint8_t>();
  raster.render_area = {area % 8, area / 32, static_cast<int32_t>(kTargetSize - area % 5),
                        static_cast<int32_t>(kTargetSize)};
  const uint8_t flags = in.Take<uint8_t>();
  raster.cull = static_cast<graphics::CullMode>(flags & 3);
  raster.front_face = (flags & 4) ? graphics::FrontFace::kClockwise : graphics::FrontFace::kCounterClockwise;
  raster.depth_clip = (flags & 8) == 0;
  const bool indexed = (flags & 16) != 0, restart = (flags & 32) != 0, index32 = (flags & 64) != 0;
  const bool blend = (flags & 128) != 0;
  const uint8_t topology_byte = in.Take<uint8_t>();
  const graphics::Topology topology = static_cast<graphics::Topology>(
      static_cast<uint8_t>(graphics::Topology::kTriangleList) + topology_byte % 3);
  const graphics::ProvokingVertexMode provoking =
      (topology_byte & 0x80) ? graphics::ProvokingVertexMode::kLast : graphics::ProvokingVertexMode::kFirst;
  const uint8_t depth_byte = in.Take<uint8_t>();
  graphics::DepthState depth_state;
  depth_state.test_enable = (depth_byte & 8) != 0;
  depth_state.write_enable = (depth_byte & 16) != 0;
  depth_state.compare_op = static_cast<graphics::CompareOp>(depth_byte & 7);
  depth_state.clamp_enable = !raster.depth_clip;
  depth_state.range_min = std::min(raster.viewport.min_depth, raster.viewport.max_depth);
  depth_state.range_max = std::max(raster.viewport.min_depth, raster.viewport.max_depth);
  const uint32_t count = in.Take<uint16_t>() % (kMaxVertices + 1);
  const uint32_t instances = 1 + in.Take<uint8_t>() % kMaxInstances;
  const uint32_t first = in.Take<uint16_t>();
  const int32_t vertex_offset = in.Take<int32_t>();
  const graphics::VaryingSource varying{0, static_cast<graphics::InterpolationMode>(in.Take<uint8_t>() % 3)};

  // One vertex binding with an attribute in any format, read by the vertex-input stage.
  graphics::VertexBinding binding;
  binding.stride = in.Take<uint16_t>() % 257;
  binding.per_instance = (in.Take<uint8_t>() & 1) != 0;
  binding.divisor = in.Take<uint8_t>() % 3;
  graphics::VertexAttribute attribute;
  const auto formats = graphics::SupportedFormats();
  attribute.format = &formats[in.Take<uint16_t>() % formats.size()];
  attribute.offset = in.Take<uint16_t>() % 300;
  const bool attribute_usable = !attribute.format->compressed() && attribute.format->encoding == graphics::Encoding::kChannels;

  // Indices, then the rest of the input as clip positions (x, y, z, w) of the vertices.
  std::vector<uint32_t> indices;
  if (indexed) {
    for (uint32_t i = 0; i < count; ++i) indices.push_back(index32 ? in.Take<uint32_t>() : in.Take<uint16_t>());
  }
  size_t rest_size = 0;
  const uint8_t* rest = in.Rest(&rest_size);
  binding.data = reinterpret_cast<const std::byte*>(rest);
  binding.size = rest_size;

  graphics::VertexStream stream =
      indexed ? graphics::IndexedStream(indices, vertex_offset, restart, index32 ? 0xFFFFFFFFu : 0xFFFFu)
              : graphics::SequentialStream(first, count);
  // Positions of the shaded vertices: element VertexIndex of the float array; past its end, the
  // attribute stage's default (0, 0, 0, 1).
  std::vector<graphics::ClipVertex> vertices(stream.vertex_index.size());
  std::vector<uint32_t> words(stream.vertex_index.size(), 0);
  const size_t position_count = rest_size / 16;

  GuardedImage color(graphics::FormatId::kR8G8B8A8_UNORM, std::byte{0});
  GuardedImage depth(graphics::FormatId::kD32_SFLOAT, std::byte{0});
  graphics::DrawTargets targets;
  graphics::ColorTarget color_target{color.view, 0, {}};
  if (blend) {
    color_target.blend.blend_enable = true;
    color_target.blend.src_color = color_target.blend.dst_color = graphics::BlendFactor::kOne;
  }
  targets.color.push_back(color_target);
  targets.depth = graphics::DepthTarget{depth.view, 0, depth_state};
  const std::array<graphics::VaryingSource, 1> varyings{varying};
  CpuFragmentStage stage;
  graphics::DrawOptions options;
  options.max_threads = 2;
  options.skips = (depth_byte & 32) == 0;

  std::vector<graphics::Primitive> primitives;
  for (uint32_t instance = 0; instance < instances; ++instance) {
    for (size_t v = 0; v < stream.vertex_index.size(); ++v) {
      const uint32_t index = stream.vertex_index[v];
      if (index < position_count) std::memcpy(vertices[v].position.data(), rest + size_t{index} * 16, 16);
      if (attribute_usable) {
        const std::array<uint32_t, 4> fetched = graphics::FetchAttribute(
            attribute, binding, graphics::AttributeElement(binding, index, instance, 0));
        words[v] = fetched[0];
      }
    }
    primitives.clear();
    graphics::AssemblePrimitives(topology, provoking, stream.slots, primitives);
    outcome.primitives += primitives.size();
    input.vertices = vertices;
    input.vertex_words = words;
    input.words_per_vertex = 1;
    input.primitives = primitives;
    input.varyings = varyings;
    graphics::DrawCounters counters;
    graphics::RasterizeDraw(input, targets, stage, options, counters);
    outcome.fragments += counters.fragment_invocations;
  }
  outcome.guards_intact = color.GuardsIntact() && depth.GuardsIntact();
  return outcome;
}

}  // namespace vksim::fuzz
