// vksim-spirv-to-ptx IN.spv ENTRY [OUT.ptx] [--spec ID=U32]...: translates one compute entry
// point to PTX (spirv_to_ptx/translate.h) and prints the kernel's parameters on stderr, so the
// translator's output can be read, assembled by ptxas, or run on a real GPU
// (tests/ptx_exec/run_on_nvidia.sh). Exits 1 naming what could not be translated.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "spirv_to_ptx/translate.h"

int main(int argc, char** argv) {
  using namespace vksim::spirv_to_ptx;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s IN.spv ENTRY [OUT.ptx] [--spec ID=U32]...\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 2;
  }
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  std::string out_path;
  std::vector<SpecializationValue> spec;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--spec" && i + 1 < argc) {
      const std::string value = argv[++i];
      const size_t eq = value.find('=');
      SpecializationValue v;
      v.constant_id = static_cast<uint32_t>(std::stoul(value.substr(0, eq)));
      const uint32_t bits = static_cast<uint32_t>(std::stoul(value.substr(eq + 1)));
      v.bytes.resize(4);
      std::memcpy(v.bytes.data(), &bits, 4);
      spec.push_back(v);
    } else {
      out_path = arg;
    }
  }
  const Translation t = TranslateCompute(words, argv[2], spec);
  if (t.ptx.empty()) {
    std::fprintf(stderr, "%s: %s\n", argv[1], t.error.c_str());
    return 1;
  }
  for (const KernelParameter& p : t.parameters) {
    const char* kind = p.kind == KernelParameter::Kind::kBuffer ? "buffer"
                       : p.kind == KernelParameter::Kind::kBufferBytes ? "buffer_bytes" : "push_constants";
    std::fprintf(stderr, "param %s %s set=%u binding=%u element=%u bytes=%u\n", p.name.c_str(), kind, p.set,
                 p.binding, p.element, p.bytes);
  }
  std::fprintf(stderr, "kernel %s block %ux%ux%u\n", t.kernel_name.c_str(), t.block_size[0], t.block_size[1],
               t.block_size[2]);
  if (out_path.empty()) {
    std::cout << t.ptx;
  } else {
    std::ofstream(out_path) << t.ptx;
  }
  return 0;
}
