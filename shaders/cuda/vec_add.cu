// Vector add from the seed thesis (Chandra 2018, Appendix B): A[i] = A[i] + B[i] on ints, one
// thread per block, the element chosen by the block index, exactly as the thesis's PTX
// (_Z7vec_addPiS_) does it. The thesis runs it on 16384 elements, so 16384 blocks of one
// thread; samples/ptx_vecadd.cpp dispatches it that way.
#include "cuda_compat.h"

__global__ void vec_add(int* a, int* b) {
  int i = blockIdx.x;
  a[i] = a[i] + b[i];
}
