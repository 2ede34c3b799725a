// Picking a handler instantiation from a scalar type known only at decode time. A selector
// names a class template H with a `value` member (the handler for element type T), and these
// functions return H<T>::value for the C++ type of the given width, or null for widths the
// interpreter has no type for (the selector then reports the instruction unsupported).
#pragma once

#include <cstdint>

#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {

template <template <typename> class H>
Handler ByFloatWidth(uint32_t width) {
  switch (width) {
    case 16: return H<_Float16>::value;
    case 32: return H<float>::value;
    case 64: return H<double>::value;
    default: return nullptr;
  }
}

template <template <typename> class H>
Handler ByUintWidth(uint32_t width) {
  switch (width) {
    case 8: return H<uint8_t>::value;
    case 16: return H<uint16_t>::value;
    case 32: return H<uint32_t>::value;
    case 64: return H<uint64_t>::value;
    default: return nullptr;
  }
}

template <template <typename> class H>
Handler BySintWidth(uint32_t width) {
  switch (width) {
    case 8: return H<int8_t>::value;
    case 16: return H<int16_t>::value;
    case 32: return H<int32_t>::value;
    case 64: return H<int64_t>::value;
    default: return nullptr;
  }
}

// By size in bytes, for handlers that only move bits.
template <template <typename> class H>
Handler ByLeafSize(uint32_t bytes) {
  return ByUintWidth<H>(bytes * 8);
}

}  // namespace vksim::spirv_exec
