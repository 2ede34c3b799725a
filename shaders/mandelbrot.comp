// Mandelbrot set: iteration counts of z <- z^2 + c over a width x height grid of points c, one
// invocation per pixel on a 2-D dispatch of 16x16 workgroups. Neighbouring lanes escape after
// very different numbers of iterations, so warps diverge heavily inside the loop.
//
// The host checks the counts exactly against the same arithmetic, so every operation here is
// `precise` (no contraction into fma, no reassociation) and written in the order the CPU
// reference (samples/mandelbrot.cpp, built with -ffp-contract=off) uses.
#version 450

layout(local_size_x = 16, local_size_y = 16) in;

layout(push_constant) uniform Params {
  uint width;
  uint height;
  uint max_iterations;
  float x_min;  // c = (x_min + px * dx, y_min + py * dy)
  float y_min;
  float dx;
  float dy;
} params;

layout(std430, set = 0, binding = 0) writeonly buffer Counts { uint counts[]; };

void main() {
  const uint px = gl_GlobalInvocationID.x;
  const uint py = gl_GlobalInvocationID.y;
  if (px >= params.width || py >= params.height) return;

  precise float cx = params.x_min + float(px) * params.dx;
  precise float cy = params.y_min + float(py) * params.dy;
  precise float zx = 0.0;
  precise float zy = 0.0;
  uint iteration = 0;
  while (iteration < params.max_iterations) {
    precise float x2 = zx * zx;
    precise float y2 = zy * zy;
    precise float radius2 = x2 + y2;
    if (radius2 > 4.0) break;
    precise float xy = zx * zy;
    zy = (xy + xy) + cy;
    zx = (x2 - y2) + cx;
    ++iteration;
  }
  counts[py * params.width + px] = iteration;
}
