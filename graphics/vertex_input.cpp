// Vertex attribute extraction and vertex streams (see vertex_input.h).
#include "graphics/vertex_input.h"

#include <bit>
#include <unordered_map>

#include "graphics/primitive_assembly.h"

namespace vksim::graphics {

uint64_t AttributeElement(const VertexBinding& binding, uint32_t vertex_index, uint32_t instance,
                          uint32_t first_instance) {
  if (!binding.per_instance) return vertex_index;
  if (binding.divisor == 0) return first_instance;
  return uint64_t{first_instance} + instance / binding.divisor;
}

std::array<uint32_t, 4> FetchAttribute(const VertexAttribute& attribute,
                                       const VertexBinding& binding, uint64_t element) {
  const FormatInfo& format = *attribute.format;
  const TexelClass texel_class = format.texel_class(kAspectColor);
  const uint64_t start = element * binding.stride + attribute.offset;
  if (binding.data == nullptr || start > binding.size ||
      binding.size - start < format.texel_bytes) {
    if (texel_class == TexelClass::kFloat) return {0, 0, 0, std::bit_cast<uint32_t>(1.0f)};
    return {0, 0, 0, 1};
  }
  const Texel texel = DecodeTexel(format, binding.data + start, kAspectColor);
  std::array<uint32_t, 4> words{};
  for (size_t c = 0; c < 4; ++c) {
    words[c] = texel_class == TexelClass::kFloat
                   ? std::bit_cast<uint32_t>(static_cast<float>(texel.f[c]))
                   : static_cast<uint32_t>(texel.i[c]);
  }
  return words;
}

VertexStream SequentialStream(uint32_t first_vertex, uint32_t count) {
  VertexStream stream;
  stream.vertex_index.resize(count);
  stream.slots.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    stream.vertex_index[i] = first_vertex + i;
    stream.slots[i] = i;
  }
  return stream;
}

VertexStream IndexedStream(std::span<const uint32_t> indices, int32_t vertex_offset,
                           bool restart_enabled, uint32_t restart_value) {
  VertexStream stream;
  stream.slots.reserve(indices.size());
  std::unordered_map<uint32_t, uint32_t> slot_of;
  for (uint32_t index : indices) {
    if (restart_enabled && index == restart_value) {
      stream.slots.push_back(kRestartMarker);
      continue;
    }
    const uint32_t vertex_index = index + static_cast<uint32_t>(vertex_offset);
    const auto [it, inserted] =
        slot_of.try_emplace(vertex_index, static_cast<uint32_t>(stream.vertex_index.size()));
    if (inserted) {
      stream.vertex_index.push_back(vertex_index);
    } else {
      ++stream.repeated;
    }
    stream.slots.push_back(it->second);
  }
  return stream;
}

}  // namespace vksim::graphics
