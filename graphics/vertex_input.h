// Vertex input (Vulkan spec, "Vertex Input Description": "Vertex Attribute Extraction") and the
// vertex stream of a draw, with each distinct vertex shaded once.
//
// An attribute's element lies at binding.data + element * stride + offset, with element the
// vertex index (VertexIndex: firstVertex + i, or vertexOffset + index) for per-vertex bindings and
// firstInstance + instance / divisor for per-instance ones. Its texel decodes through the
// format table into four 32-bit words the shader reads: floats for UNORM/SNORM/USCALED/SSCALED/
// float formats, integers for UINT/SINT, missing components from (0, 0, 0, 1). An element that
// does not lie wholly inside the bound range reads (0, 0, 0, 1) instead (robustBufferAccess's
// allowed result); memory outside the range is never touched.
//
// Indexed draws: the index stream becomes a stream of shaded-vertex slots; an index that
// repeats reuses its slot (vertices shaded once per draw), and the primitive-restart value
// becomes kRestartMarker when restart is enabled.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "graphics/format.h"

namespace vksim::graphics {

struct VertexBinding {
  const std::byte* data = nullptr;  // the buffer at the bound offset
  uint64_t size = 0;                // bytes from there to the end of the bound range
  uint32_t stride = 0;
  bool per_instance = false;
  uint32_t divisor = 1;  // per-instance: elements advance every `divisor` instances (0: never)
};

struct VertexAttribute {
  uint32_t location = 0;
  uint32_t binding = 0;
  const FormatInfo* format = nullptr;
  uint32_t offset = 0;
};

// The element an attribute of `binding` reads for this vertex and instance.
uint64_t AttributeElement(const VertexBinding& binding, uint32_t vertex_index, uint32_t instance,
                          uint32_t first_instance);

// The attribute's four 32-bit words for `element`.
std::array<uint32_t, 4> FetchAttribute(const VertexAttribute& attribute,
                                       const VertexBinding& binding, uint64_t element);

struct VertexStream {
  std::vector<uint32_t> vertex_index;  // VertexIndex of each slot to shade, in first-use order
  std::vector<uint32_t> slots;         // the draw's elements as slots (kRestartMarker: restart)
  uint64_t repeated = 0;               // elements that reused a slot (shading skipped)
};

// Non-indexed draws: vertices first_vertex .. first_vertex + count - 1, one slot each.
VertexStream SequentialStream(uint32_t first_vertex, uint32_t count);

// Indexed draws: `indices` as read from the index buffer; VertexIndex = index + vertex_offset
// (wrapping as the spec's 32-bit sum). With `restart_enabled`, elements equal to
// `restart_value` restart assembly.
VertexStream IndexedStream(std::span<const uint32_t> indices, int32_t vertex_offset,
                           bool restart_enabled, uint32_t restart_value);

}  // namespace vksim::graphics
