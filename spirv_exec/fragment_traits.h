// Reading a fragment entry point's FragmentTraits (program.h) from its module: the execution
// modes that fix when the fragment tests run, and a scan of every function for what makes
// testing before shading observable (discards, writes to shared memory, depth and sample-mask
// outputs). Private to spirv_exec; BuildProgram fills ProgramInfo::fragment with it.
#pragma once

#include "spirv_exec/module.h"
#include "spirv_exec/program.h"

namespace vksim::spirv_exec {

FragmentTraits ReadFragmentTraits(const Module& module, const EntryPoint& entry);

}  // namespace vksim::spirv_exec
