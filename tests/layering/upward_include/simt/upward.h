// A deliberate layering violation for the layering check's own test (tests/CMakeLists.txt):
// simt/ including an executor header must make scripts/check-layering.py fail.
#pragma once
#include "spirv_exec/program.h"
#include <spirv/unified1/spirv.hpp11>
