// Mandelbrot set, one invocation per pixel: an ALU-bound loop whose trip count differs from lane
// to lane, so warps diverge and reconverge. Stores the escape iteration count (at most
// max_iterations). `precise` keeps every multiply and add separately rounded, so the CPU
// reference reproduces each pixel exactly.
#version 450

layout(local_size_x = 16, local_size_y = 16) in;

layout(push_constant) uniform Params {
  uint width;
  uint height;
  uint max_iterations;
  float x_origin;
  float y_origin;
  float step;  // complex-plane distance between neighbouring pixels
} params;

layout(std430, set = 0, binding = 0) writeonly buffer Iterations { uint iterations[]; };

void main() {
  const uint x = gl_GlobalInvocationID.x;
  const uint y = gl_GlobalInvocationID.y;
  if (x >= params.width || y >= params.height) return;
  precise float cx = params.x_origin + params.step * float(x);
  precise float cy = params.y_origin + params.step * float(y);
  precise float zx = 0.0;
  precise float zy = 0.0;
  uint count = 0;
  while (count < params.max_iterations) {
    precise float zx2 = zx * zx;
    precise float zy2 = zy * zy;
    if (zx2 + zy2 > 4.0) break;
    precise float zxy = zx * zy;
    zy = zxy + zxy + cy;
    zx = zx2 - zy2 + cx;
    ++count;
  }
  iterations[y * params.width + x] = count;
}
