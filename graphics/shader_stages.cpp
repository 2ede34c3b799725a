// Vertex and fragment stages on the stage-runner seam (see shader_stages.h).
#include "graphics/shader_stages.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace vksim::graphics {

namespace {

using spirv_exec::InterfaceBuiltin;
using spirv_exec::InterfaceSlot;

uint32_t WarpWidth(const spirv_exec::Program& program) {
  return spirv_exec::GetProgramInfo(program).warp_width;
}

// One warp's interface values, slot-major as the seam lays them out.
class WarpInterface {
 public:
  WarpInterface(const std::vector<InterfaceSlot>& slots, uint32_t width)
      : slots_(slots),
        width_(width),
        bytes_(spirv_exec::InterfaceOffset(slots, slots.size(), width)) {}
  std::byte* At(size_t slot, uint32_t lane) {
    return bytes_.data() + spirv_exec::InterfaceOffset(slots_, slot, width_) +
           size_t{lane} * slots_[slot].bytes;
  }
  std::byte* data() { return bytes_.data(); }
  void Clear() { std::fill(bytes_.begin(), bytes_.end(), std::byte{0}); }

 private:
  const std::vector<InterfaceSlot>& slots_;
  uint32_t width_;
  std::vector<std::byte> bytes_;
};

void CopyFloats(const std::byte* from, uint32_t bytes, float* to, size_t capacity) {
  std::memcpy(to, from, std::min<size_t>(bytes, capacity * sizeof(float)));
}

}  // namespace

uint32_t VertexOutputWords(const spirv_exec::Program& program) {
  uint32_t words = 0;
  for (const InterfaceSlot& s : spirv_exec::GetProgramInfo(program).outputs) {
    if (s.builtin != InterfaceBuiltin::kNone) continue;
    words = std::max(words, 4 * s.location + s.component + (s.bytes + 3) / 4);
  }
  return words;
}

spirv_exec::DispatchResult RunVertexStage(const VertexStageLaunch& launch, ShadedVertices& out) {
  const spirv_exec::ProgramInfo& info = spirv_exec::GetProgramInfo(*launch.program);
  const uint32_t width = WarpWidth(*launch.program);
  const uint32_t count = static_cast<uint32_t>(launch.vertex_index.size());
  out.words_per_vertex = VertexOutputWords(*launch.program);
  out.clip.assign(count, ClipVertex{});
  out.words.assign(size_t{count} * out.words_per_vertex, 0);
  const uint32_t warp_count = (count + width - 1) / width;
  std::vector<WarpInterface> inputs, outputs;
  inputs.reserve(warp_count);
  outputs.reserve(warp_count);
  std::vector<spirv_exec::StageWarp> warps(warp_count);
  for (uint32_t w = 0; w < warp_count; ++w) {
    inputs.emplace_back(info.inputs, width);
    outputs.emplace_back(info.outputs, width);
    const uint32_t lanes = std::min(width, count - w * width);
    for (uint32_t l = 0; l < lanes; ++l) {
      const uint32_t v = w * width + l;
      for (size_t s = 0; s < info.inputs.size(); ++s) {
        const InterfaceSlot& slot = info.inputs[s];
        std::byte* at = inputs[w].At(s, l);
        switch (slot.builtin) {
          case InterfaceBuiltin::kVertexIndex:
            std::memcpy(at, &launch.vertex_index[v], 4);
            break;
          case InterfaceBuiltin::kInstanceIndex:
            std::memcpy(at, &launch.instance_index, 4);
            break;
          case InterfaceBuiltin::kNone:
            launch.fetch(v, slot, at);
            break;
          default:
            break;  // no other vertex inputs exist (the program builder refuses them)
        }
      }
    }
    warps[w].launched = simt::FullMask(lanes);
    warps[w].may_store = warps[w].launched;
    warps[w].inputs = inputs[w].data();
    warps[w].outputs = outputs[w].data();
  }
  spirv_exec::StageLaunch stage;
  stage.program = launch.program;
  stage.resources = launch.resources;
  stage.warps = warps;
  stage.machine = launch.machine;
  stage.observer = launch.observer;
  stage.label = "vertex warps";
  spirv_exec::DispatchResult result = spirv_exec::RunStage(stage);
  if (result.fault) return result;
  for (uint32_t w = 0; w < warp_count; ++w) {
    const uint32_t lanes = std::min(width, count - w * width);
    for (uint32_t l = 0; l < lanes; ++l) {
      const uint32_t v = w * width + l;
      ClipVertex& clip = out.clip[v];
      for (size_t s = 0; s < info.outputs.size(); ++s) {
        const InterfaceSlot& slot = info.outputs[s];
        const std::byte* at = outputs[w].At(s, l);
        switch (slot.builtin) {
          case InterfaceBuiltin::kPosition:
            CopyFloats(at, slot.bytes, clip.position.data(), 4);
            break;
          case InterfaceBuiltin::kClipDistance:
            CopyFloats(at, slot.bytes, clip.clip_distance.data(), kMaxClipDistances);
            break;
          case InterfaceBuiltin::kCullDistance:
            CopyFloats(at, slot.bytes, clip.cull_distance.data(), kMaxCullDistances);
            break;
          case InterfaceBuiltin::kNone:
            std::memcpy(out.words.data() + size_t{v} * out.words_per_vertex + 4 * slot.location +
                            slot.component,
                        at, slot.bytes);
            break;
          case InterfaceBuiltin::kPointSize:
            std::memcpy(&clip.point_size, at, std::min<size_t>(slot.bytes, 4));
            break;
          default:
            break;  // not a vertex output
        }
      }
    }
  }
  return result;
}

std::vector<VaryingSource> FragmentVaryings(const spirv_exec::Program& program) {
  std::vector<VaryingSource> varyings;
  for (const InterfaceSlot& s : spirv_exec::GetProgramInfo(program).inputs) {
    if (s.builtin != InterfaceBuiltin::kNone) continue;
    const InterpolationMode mode = s.flat             ? InterpolationMode::kFlat
                                   : s.no_perspective ? InterpolationMode::kNoPerspective
                                                      : InterpolationMode::kSmooth;
    for (uint32_t k = 0; k < (s.bytes + 3) / 4; ++k)
      varyings.push_back(VaryingSource{4 * s.location + s.component + k, mode});
  }
  return varyings;
}

SeamFragmentStage::SeamFragmentStage(const spirv_exec::Program& program,
                                     spirv_exec::BoundResources resources,
                                     const simt::MachineConfig* machine, simt::Observer* observer)
    : program_(program),
      info_(spirv_exec::GetProgramInfo(program)),
      resources_(resources),
      machine_(machine),
      observer_(observer) {
  for (const InterfaceSlot& s : info_.outputs) {
    if (s.builtin == InterfaceBuiltin::kFragDepth) frag_depth_ = &s;
  }
}

namespace {

// A tile's machine session, kept with its batch (FragmentStageState).
struct SeamTileState final : FragmentStageState {
  SeamTileState(const spirv_exec::StageLaunch& launch, uint32_t warp_count) : session(launch) {
    warps.resize(warp_count);
  }
  spirv_exec::StageSession session;
  std::vector<spirv_exec::StageWarp> warps;
};

// What the machine's invocation-memory callbacks of one warp need (simt::WarpInvocations).
struct WarpValues {
  const spirv_exec::ProgramInfo* info = nullptr;
  FragmentBatch* batch = nullptr;
  uint32_t first_lane = 0;  // the batch lane of the warp's lane 0
};

// Places each lane's inputs straight into its invocation memory: builtins from the batch's
// lanes, Location inputs from its interpolated varyings (in FragmentVaryings order).
void PlaceFragmentInputs(void* context, std::byte* memory, size_t lane_bytes, uint32_t lanes) {
  const WarpValues& values = *static_cast<const WarpValues*>(context);
  const FragmentBatch& batch = *values.batch;
  const std::vector<InterfaceSlot>& slots = values.info->inputs;
  for (uint32_t l = 0; l < lanes; ++l) {
    const uint32_t lane = values.first_lane + l;
    const FragmentLane& fragment = batch.lane[lane];
    std::byte* invocation = memory + l * lane_bytes;
    const uint32_t* varyings = batch.varyings.data() + size_t{lane} * batch.varying_count;
    for (const InterfaceSlot& slot : slots) {
      std::byte* at = invocation + slot.offset;
      switch (slot.builtin) {
        case InterfaceBuiltin::kFragCoord:
          std::memcpy(at, fragment.frag_coord.data(), std::min<size_t>(slot.bytes, 16));
          break;
        case InterfaceBuiltin::kFrontFacing: {
          const uint32_t front = fragment.front_facing ? 1 : 0;
          std::memcpy(at, &front, std::min<size_t>(slot.bytes, 4));
          break;
        }
        case InterfaceBuiltin::kNone:
          simt::CopySlotValue(at, reinterpret_cast<const std::byte*>(varyings), slot.bytes);
          varyings += (slot.bytes + 3) / 4;
          break;
        case InterfaceBuiltin::kPointCoord:
          std::memcpy(at, fragment.point_coord.data(), std::min<size_t>(slot.bytes, 8));
          break;
        case InterfaceBuiltin::kSampleId:
          std::memcpy(at, &fragment.sample_id, std::min<size_t>(slot.bytes, 4));
          break;
        case InterfaceBuiltin::kSamplePosition:
          std::memcpy(at, fragment.sample_position.data(), std::min<size_t>(slot.bytes, 8));
          break;
        case InterfaceBuiltin::kSampleMask:  // SampleMaskIn: one word (maxSampleMaskWords 1)
          std::memcpy(at, &fragment.sample_mask_in, std::min<size_t>(slot.bytes, 4));
          break;
        default:
          break;  // not a fragment input
      }
    }
  }
}

// Reads each lane's outputs straight from its invocation memory into the batch: FragDepth,
// SampleMask and the color outputs of the batch's targets (and their second sources).
void TakeFragmentOutputs(void* context, std::byte* memory, size_t lane_bytes, uint32_t lanes) {
  const WarpValues& values = *static_cast<const WarpValues*>(context);
  FragmentBatch& batch = *values.batch;
  const std::vector<InterfaceSlot>& slots = values.info->outputs;
  for (uint32_t l = 0; l < lanes; ++l) {
    const uint32_t lane = values.first_lane + l;
    const std::byte* invocation = memory + l * lane_bytes;
    for (const InterfaceSlot& slot : slots) {
      const std::byte* at = invocation + slot.offset;
      if (slot.builtin == InterfaceBuiltin::kFragDepth) {
        std::memcpy(&batch.frag_depth[lane], at, 4);
      } else if (slot.builtin == InterfaceBuiltin::kSampleMask) {
        std::memcpy(&batch.sample_mask[lane], at, 4);
      } else if (slot.builtin == InterfaceBuiltin::kNone && slot.location < batch.color_count) {
        // Index 1: the second source of dual-source blending.
        std::array<uint32_t, 4>& color = (slot.index == 1 ? batch.color1 : batch.color)[
            size_t{lane} * batch.color_count + slot.location];
        simt::CopySlotValue(reinterpret_cast<std::byte*>(color.data() + slot.component), at,
                            std::min<uint32_t>(slot.bytes, 4 * (4 - slot.component)));
      }
    }
  }
}

}  // namespace

bool SeamFragmentStage::Shade(FragmentBatch& batch) {
  const uint32_t width = info_.warp_width;
  if (batch.stage_state == nullptr) {
    spirv_exec::StageLaunch stage;
    stage.program = &program_;
    stage.resources = resources_;
    stage.machine = machine_;
    stage.observer = observer_;
    stage.label = "fragment warps";
    batch.stage_state =
        std::make_unique<SeamTileState>(stage, (kLanesPerBatch + width - 1) / width);
  }
  SeamTileState& tile = static_cast<SeamTileState&>(*batch.stage_state);
  const uint32_t lanes_total = batch.LaneCount();
  const uint32_t warp_count = (lanes_total + width - 1) / width;
  const std::span<spirv_exec::StageWarp> warps(tile.warps.data(), warp_count);
  std::array<WarpValues, kLanesPerBatch> values;  // one per warp (at least one lane each)
  const uint32_t covered = batch.CoveredMask();
  for (uint32_t w = 0; w < warp_count; ++w) {
    const uint32_t first = w * width, lanes = std::min(width, lanes_total - first);
    values[w] = WarpValues{&info_, &batch, first};
    warps[w].launched = simt::FullMask(lanes);
    const uint32_t covered_here = (covered >> first) & (lanes == 32 ? ~0u : (1u << lanes) - 1);
    warps[w].may_store = covered_here;
    warps[w].place_inputs = PlaceFragmentInputs;
    warps[w].take_outputs = TakeFragmentOutputs;
    warps[w].context = &values[w];
  }
  const spirv_exec::DispatchResult result = tile.session.Run(warps);
  if (result.fault) {
    std::lock_guard lock(fault_mutex_);
    if (fault_.empty()) fault_ = result.fault.Describe();
    return false;
  }
  uint32_t kept = 0;
  for (uint32_t w = 0; w < warp_count; ++w) {
    kept |= static_cast<uint32_t>(warps[w].kept) << (w * width);
  }
  batch.kept &= kept;
  return true;
}

std::string SeamFragmentStage::FaultReport() const {
  std::lock_guard lock(fault_mutex_);
  return fault_;
}

}  // namespace vksim::graphics
