// Capture mode: statistics (and, when asked, timelines and instruction traces) of chosen
// dispatches of an unmodified application, on either path (SPIR-V or PTX), written to a folder. Turned on by one environment
// variable, read once per process:
//   VKSIM_CAPTURE=dir=FOLDER[,pipeline=TEXT][,shader=HEX][,dispatch=N|N-M][,max=K][,outputs=LIST]
//     dir       the folder the files go to (created if missing)
//     pipeline  only pipelines whose name ("module 0x<hash>:<entry point>") contains TEXT
//     shader    only shader modules whose 64-bit hash starts with these hex digits
//     dispatch  only the process's dispatches with these indices (every vkCmdDispatch* executed,
//               counted from 0 in execution order)
//     draw      only the process's draws with these indices (every vkCmdDraw* executed, counted
//               from 0 in execution order, apart from dispatches)
//     max       at most K captures (default 16)
//     outputs   '+'-separated: listing, json, html, timeline, trace (default listing+json+html)
// Each captured dispatch N writes dispatch-N.txt / .json / .html / .timeline.json / .trace.txt;
// each captured draw N writes draw-N.vertex.* and draw-N.fragment.* (the vertex and fragment
// shaders' statistics over the whole draw: every instance, every tile's fragment batches; no
// timeline, whose launch clock assumes one launch at a time).
// A capture only observes: the dispatch computes exactly what it computes without one. An
// invalid value is reported once on stderr and capture stays off.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "simt/dim3.h"
#include "simt/observer.h"
#include "ptx_exec/program.h"
#include "spirv_exec/program.h"

namespace vksim::icd {

class DispatchCapture {
 public:
  virtual ~DispatchCapture() = default;
  virtual simt::Observer* observer() = 0;
  // Writes the files; `faulted` adds the fault report to the listing.
  virtual void Finish(const std::string& fault) = 0;
};

// The capture of this dispatch, or null when capture is off or the filters leave it out. Every
// call counts one dispatch (the index the `dispatch` filter and the file names use).
// `pipeline_name` is the Pipeline's report name, "module 0x<hash>:<entry point>".
std::unique_ptr<DispatchCapture> StartCapture(const spirv_exec::Program& program, const std::string& pipeline_name,
                                              simt::Dim3 group_count);
// The same for a dispatch on the PTX path (a PTX shader module, or VKSIM_EXECUTOR=ptx): the
// listing and the per-line figures are by line of `ptx_text`, the kernel's PTX.
std::unique_ptr<DispatchCapture> StartPtxCapture(const ptx_exec::Program& program, std::string_view ptx_text,
                                                 const std::string& pipeline_name, simt::Dim3 group_count);

// A draw's capture: one observer per shader stage (the fragment one is called from every tile
// thread at once).
class DrawCapture {
 public:
  virtual ~DrawCapture() = default;
  virtual simt::Observer* vertex_observer() = 0;
  virtual simt::Observer* fragment_observer() = 0;  // null when the pipeline has no fragment shader
  virtual void Finish(const std::string& fault) = 0;
};

// The capture of this draw, or null; every call counts one draw (the `draw` filter's index).
std::unique_ptr<DrawCapture> StartDrawCapture(const spirv_exec::Program& vertex, const spirv_exec::Program* fragment,
                                              const std::string& pipeline_name);

}  // namespace vksim::icd
