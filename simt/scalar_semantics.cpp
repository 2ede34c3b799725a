// scalar_semantics.h is header-only (handlers inline it); this unit checks it compiles alone
// and pins a few rules at compile time.
#include "simt/scalar_semantics.h"

namespace vksim::simt {
static_assert(UDiv<uint32_t>(7, 0) == 0xffffffffu);
static_assert(SDiv<int32_t>(std::numeric_limits<int32_t>::min(), -1) ==
              std::numeric_limits<int32_t>::min());
static_assert(SMod<int32_t>(-7, 3) == 2 && SRem<int32_t>(-7, 3) == -1);
static_assert(ShiftLeft<uint32_t, uint32_t>(1, 32) == 0);
static_assert(ShiftRightArithmetic<int32_t, uint32_t>(-8, 40) == -1);
}  // namespace vksim::simt
