// The accuracy workloads' setup, command recording and long double references (workloads.h).
#include "accuracy/workloads.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace accuracy {
namespace {

using bench::Harness;
using bench::HostBuffer;
using LD = long double;

// Uniform floats in [lo, hi) from a fixed seed: every child draws the same inputs.
std::vector<float> Random(size_t n, float lo, float hi, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<float> v(n);
  for (float& x : v) x = lo + (hi - lo) * static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f);
  return v;
}

Prepared PrepareNbody(Harness& h) {
  const uint32_t n = 2048;
  const float softening2 = 1e-3f;
  HostBuffer bodies = h.CreateBuffer(n * 16), acc = h.CreateBuffer(n * 16);
  const std::vector<float> pos = Random(n * 4, -1.0f, 1.0f, 1);
  float* b = bodies.As<float>();
  for (uint32_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) b[i * 4 + k] = pos[i * 4 + k];
    b[i * 4 + 3] = 0.5f + 0.5f * std::fabs(pos[i * 4 + 3]);  // mass in [0.5, 1]
  }
  bench::ComputeKernel kernel = h.CreateKernel(h.LoadShader("nbody"), 2, 8);
  VkDescriptorSet set = h.CreateSet(kernel, {bodies, acc});
  struct { uint32_t n; float softening2; } push{n, softening2};
  Prepared p;
  p.commands = h.Record([&](VkCommandBuffer c) { Harness::Dispatch(c, kernel, set, &push, n / 64); });
  p.error = [=]() {
    const float* in = bodies.As<float>();
    const float* got = acc.As<float>();
    LD max_diff = 0, max_ref = 0;
    for (uint32_t i = 0; i < n; ++i) {
      LD a[3] = {0, 0, 0};
      for (uint32_t j = 0; j < n; ++j) {
        LD d[3], r2 = softening2;
        for (int k = 0; k < 3; ++k) {
          d[k] = static_cast<LD>(in[j * 4 + k]) - in[i * 4 + k];
          r2 += d[k] * d[k];
        }
        const LD s = in[j * 4 + 3] / (r2 * sqrtl(r2));
        for (int k = 0; k < 3; ++k) a[k] += s * d[k];
      }
      for (int k = 0; k < 3; ++k) {
        max_diff = std::max(max_diff, fabsl(got[i * 4 + k] - a[k]));
        max_ref = std::max(max_ref, fabsl(a[k]));
      }
    }
    return static_cast<double>(max_diff / max_ref);
  };
  return p;
}

// The CND polynomial with the shader's constants rounded to float, evaluated in long double.
LD CndRef(LD d) {
  auto f = [](double c) { return static_cast<LD>(static_cast<float>(c)); };
  const LD k = 1 / (1 + f(0.2316419) * fabsl(d));
  const LD c = f(0.39894228040143267794) * expl(f(-0.5) * d * d) *
               (k * (f(0.31938153) + k * (f(-0.356563782) + k * (f(1.781477937) + k * (f(-1.821255978) + k * f(1.330274429))))));
  return d > 0 ? 1 - c : c;
}

Prepared PrepareBlackScholes(Harness& h) {
  const uint32_t n = 262144;
  const float r = 0.02f, v = 0.30f;
  HostBuffer options = h.CreateBuffer(n * 16), prices = h.CreateBuffer(n * 8);
  const std::vector<float> s = Random(n, 5.0f, 30.0f, 2), x = Random(n, 1.0f, 100.0f, 3), t = Random(n, 0.25f, 10.0f, 4);
  float* o = options.As<float>();
  for (uint32_t i = 0; i < n; ++i) {
    o[i * 4] = s[i];
    o[i * 4 + 1] = x[i];
    o[i * 4 + 2] = t[i];
    o[i * 4 + 3] = 0;
  }
  bench::ComputeKernel kernel = h.CreateKernel(h.LoadShader("blackscholes"), 2, 12);
  VkDescriptorSet set = h.CreateSet(kernel, {options, prices});
  struct { uint32_t n; float r, v; } push{n, r, v};
  Prepared p;
  p.commands = h.Record([&](VkCommandBuffer c) { Harness::Dispatch(c, kernel, set, &push, n / 64); });
  p.error = [=]() {
    const float* got = prices.As<float>();
    LD max_diff = 0, max_ref = 0;
    for (uint32_t i = 0; i < n; ++i) {
      const LD S = s[i], X = x[i], T = t[i], R = r, V = v;
      const LD d1 = (logl(S / X) + (R + 0.5L * V * V) * T) / (V * sqrtl(T));
      const LD d2 = d1 - V * sqrtl(T);
      const LD e = expl(-R * T);
      const LD call = S * CndRef(d1) - X * e * CndRef(d2), put = X * e * (1 - CndRef(d2)) - S * (1 - CndRef(d1));
      max_diff = std::max({max_diff, fabsl(got[i * 2] - call), fabsl(got[i * 2 + 1] - put)});
      max_ref = std::max({max_ref, fabsl(call), fabsl(put)});
    }
    return static_cast<double>(max_diff / max_ref);
  };
  return p;
}

Prepared PrepareDot(Harness& h) {
  const uint32_t n = 1u << 22, groups = 256;
  HostBuffer a = h.CreateBuffer(n * 4), b = h.CreateBuffer(n * 4), partial = h.CreateBuffer(groups * 4),
             result = h.CreateBuffer(16);
  const std::vector<float> va = Random(n, -1.0f, 1.0f, 5), vb = Random(n, 0.0f, 1.0f, 6);
  std::memcpy(a.mapped, va.data(), n * 4);
  std::memcpy(b.mapped, vb.data(), n * 4);
  bench::ComputeKernel kernel = h.CreateKernel(h.LoadShader("dot"), 4, 8);
  VkDescriptorSet set = h.CreateSet(kernel, {a, b, partial, result});
  struct { uint32_t n, pass_index; } push0{n, 0}, push1{n, 1};
  Prepared p;
  p.commands = h.Record([&](VkCommandBuffer c) {
    Harness::Dispatch(c, kernel, set, &push0, groups);
    Harness::ComputeToComputeBarrier(c);
    Harness::Dispatch(c, kernel, set, &push1, 1);
  });
  p.error = [=]() {
    LD sum = 0, magnitude = 0;
    for (uint32_t i = 0; i < n; ++i) {
      sum += static_cast<LD>(va[i]) * vb[i];  // each product exact in long double's 64 bits
      magnitude += fabsl(static_cast<LD>(va[i]) * vb[i]);
    }
    return static_cast<double>(fabsl(result.As<float>()[0] - sum) / magnitude);
  };
  return p;
}

// Radix-2 FFT of one line in long double, the shader's algorithm with exact twiddles.
void FftRef(std::vector<LD>& re, std::vector<LD>& im, size_t offset, size_t stride, size_t n) {
  std::vector<LD> r(n), i(n);
  int log_n = 0;
  while ((size_t{1} << log_n) < n) ++log_n;
  for (size_t k = 0; k < n; ++k) {
    size_t rev = 0;
    for (int bit = 0; bit < log_n; ++bit) rev |= ((k >> bit) & 1) << (log_n - 1 - bit);
    r[rev] = re[offset + k * stride];
    i[rev] = im[offset + k * stride];
  }
  const LD pi = 3.141592653589793238462643383279502884L;
  for (size_t half = 1; half < n; half <<= 1) {
    for (size_t t = 0; t < n / 2; ++t) {
      const size_t j = t % half, i0 = (t / half) * 2 * half + j, i1 = i0 + half;
      const LD angle = -pi * static_cast<LD>(j) / static_cast<LD>(half);
      const LD wr = cosl(angle), wi = sinl(angle);
      const LD br = wr * r[i1] - wi * i[i1], bi = wr * i[i1] + wi * r[i1];
      const LD ar = r[i0], ai = i[i0];
      r[i0] = ar + br;
      i[i0] = ai + bi;
      r[i1] = ar - br;
      i[i1] = ai - bi;
    }
  }
  for (size_t k = 0; k < n; ++k) {
    re[offset + k * stride] = r[k];
    im[offset + k * stride] = i[k];
  }
}

Prepared PrepareFft(Harness& h) {
  const uint32_t n = 256;
  HostBuffer data = h.CreateBuffer(n * n * 8);
  const std::vector<float> input = Random(n * n * 2, -1.0f, 1.0f, 7);
  bench::ComputeKernel kernel = h.CreateKernel(h.LoadShader("fft2d"), 1, 8);
  VkDescriptorSet set = h.CreateSet(kernel, {data});
  struct { uint32_t pitch, stride; } rows{n, 1}, columns{1, n};
  Prepared p;
  p.commands = h.Record([&](VkCommandBuffer c) {
    Harness::Dispatch(c, kernel, set, &rows, n);
    Harness::ComputeToComputeBarrier(c);
    Harness::Dispatch(c, kernel, set, &columns, n);
  });
  p.before_run = [=]() { std::memcpy(data.mapped, input.data(), input.size() * 4); };
  p.error = [=]() {
    std::vector<LD> re(n * n), im(n * n);
    for (uint32_t k = 0; k < n * n; ++k) {
      re[k] = input[2 * k];
      im[k] = input[2 * k + 1];
    }
    for (uint32_t line = 0; line < n; ++line) FftRef(re, im, line * n, 1, n);
    for (uint32_t line = 0; line < n; ++line) FftRef(re, im, line, n, n);
    const float* got = data.As<float>();
    LD diff = 0, norm = 0;
    for (uint32_t k = 0; k < n * n; ++k) {
      const LD dr = got[2 * k] - re[k], di = got[2 * k + 1] - im[k];
      diff += dr * dr + di * di;
      norm += re[k] * re[k] + im[k] * im[k];
    }
    return static_cast<double>(sqrtl(diff / norm));
  };
  return p;
}

Prepared PrepareJacobi(Harness& h) {
  const uint32_t n = 256, sweeps = 200;
  HostBuffer source = h.CreateBuffer(n * n * 4), u0 = h.CreateBuffer(n * n * 4), u1 = h.CreateBuffer(n * n * 4);
  std::vector<float> h2f(n * n);
  const float hh = 1.0f / static_cast<float>(n - 1);
  for (uint32_t y = 0; y < n; ++y) {
    for (uint32_t x = 0; x < n; ++x) {
      // A smooth source plus a point load: values with long, non-terminating binary expansions.
      h2f[y * n + x] = hh * hh * (1.0f + std::sin(3.0f * x * hh) * std::cos(2.0f * y * hh)) +
                       (x == n / 3 && y == n / 2 ? 0.1f : 0.0f);
    }
  }
  std::memcpy(source.mapped, h2f.data(), n * n * 4);
  bench::ComputeKernel kernel = h.CreateKernel(h.LoadShader("jacobi"), 3, 4);
  VkDescriptorSet forward = h.CreateSet(kernel, {source, u0, u1}), back = h.CreateSet(kernel, {source, u1, u0});
  const uint32_t push = n;
  Prepared p;
  p.commands = h.Record([&](VkCommandBuffer c) {
    for (uint32_t s = 0; s < sweeps; ++s) {
      Harness::Dispatch(c, kernel, s % 2 == 0 ? forward : back, &push, n * n / 64);
      Harness::ComputeToComputeBarrier(c);
    }
  });
  p.before_run = [=]() {
    std::memset(u0.mapped, 0, n * n * 4);
    std::memset(u1.mapped, 0, n * n * 4);
  };
  p.error = [=]() {
    std::vector<LD> u(n * n, 0), v(n * n, 0);
    for (uint32_t s = 0; s < sweeps; ++s) {
      for (uint32_t y = 1; y + 1 < n; ++y) {
        for (uint32_t x = 1; x + 1 < n; ++x) {
          const uint32_t i = y * n + x;
          v[i] = 0.25L * (u[i - 1] + u[i + 1] + u[i - n] + u[i + n] + h2f[i]);
        }
      }
      std::swap(u, v);
    }
    const float* got = (sweeps % 2 == 0 ? u0 : u1).As<float>();
    LD max_diff = 0, max_ref = 0;
    for (uint32_t i = 0; i < n * n; ++i) {
      max_diff = std::max(max_diff, fabsl(got[i] - u[i]));
      max_ref = std::max(max_ref, fabsl(u[i]));
    }
    return static_cast<double>(max_diff / max_ref);
  };
  return p;
}

}  // namespace

const std::vector<WorkloadInfo>& Workloads() {
  static const std::vector<WorkloadInfo> list = {
      {"nbody", "one all-pairs n-body step, 2048 bodies (inversesqrt, fma chains)",
       "max |a - a_ref| / max |a_ref| over all components"},
      {"blackscholes", "Black-Scholes call and put, 262144 options (exp, log, sqrt)",
       "max |p - p_ref| / max |p_ref| over calls and puts"},
      {"dot", "dot product of 2^22 elements, grid-stride then shared-memory tree reduction",
       "|d - d_ref| / sum |a_i b_i|"},
      {"fft2d", "256 x 256 complex 2-D FFT, radix-2 in shared memory (cos/sin twiddles)",
       "||X - X_ref||_2 / ||X_ref||_2"},
      {"jacobi", "200 Jacobi sweeps of a 256 x 256 Poisson problem",
       "max |u - u_ref| / max |u_ref|"},
  };
  return list;
}


bool IsWorkload(const std::string& name) {
  for (const WorkloadInfo& w : Workloads()) {
    if (name == w.name) return true;
  }
  return false;
}

Prepared Prepare(Harness& harness, const std::string& name) {
  if (name == "nbody") return PrepareNbody(harness);
  if (name == "blackscholes") return PrepareBlackScholes(harness);
  if (name == "dot") return PrepareDot(harness);
  if (name == "fft2d") return PrepareFft(harness);
  if (name == "jacobi") return PrepareJacobi(harness);
  throw bench::BenchError("unknown workload " + name);
}

}  // namespace accuracy
