// The compute stage runner: the first client of the stage-runner seam (stage_runner.h).
#include "spirv_exec/compute_runner.h"

#include "spirv_exec/stage_runner.h"

namespace vksim::spirv_exec {

DispatchResult RunCompute(const DispatchRequest& request) {
  StageLaunch launch;
  launch.program = request.program;
  launch.resources = request.resources;
  launch.base_group = request.base_group;
  launch.group_count = request.group_count;
  launch.observer = request.observer;
  launch.machine = request.machine;
  launch.launch_id = request.launch_id;
  launch.label = request.label;
  return RunStage(launch);
}

}  // namespace vksim::spirv_exec
