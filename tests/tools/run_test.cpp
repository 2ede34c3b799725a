// vksim-run: malformed inputs are refused with messages that name what is wrong (and nothing
// runs), and a well-formed run computes its buffers and writes its reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/run/run_spec.h"
#include "tools/run/runner.h"

namespace vksim::run {
namespace {

std::string TempFile(const std::string& name, const std::string& contents) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vksim_run_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

const char* kDoubler = R"(#version 450
layout(local_size_x = 32) in;
layout(set = 0, binding = 0) readonly buffer In { uint src[]; };
layout(set = 0, binding = 1) writeonly buffer Out { uint dst[]; };
layout(push_constant) uniform Push { uint add; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  dst[i] = src[i] * 2u + add;
}
)";

struct Outcome {
  int status = 0;
  std::string out, err;
};

Outcome RunTool(const RunOptions& options) {
  std::ostringstream out, err;
  Outcome o;
  o.status = RunShader(options, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

BufferSpec Buffer(const std::string& text) {
  std::string error;
  std::optional<BufferSpec> spec = ParseBufferSpec(text, error);
  EXPECT_TRUE(spec) << error;
  return spec.value_or(BufferSpec{});
}

RunOptions Doubler() {
  RunOptions o;
  o.shader = TempFile("doubler.comp", kDoubler);
  o.groups = {2, 1, 1};
  o.buffers = {Buffer("binding=0,pattern=iota,count=64"), Buffer("binding=1,count=64,print")};
  std::string error;
  o.push_constants = *ParseTypedValues("u32:5", error);
  return o;
}

TEST(VksimRun, RunsGlslAndPrintsItsBuffers) {
  RunOptions o = Doubler();
  o.json = TempFile("doubler.json", "");
  o.html = TempFile("doubler.html", "");
  const Outcome r = RunTool(o);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("set 0 binding 1 (u32):\n0: 5 7 9 11 13 15 17 19\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("56: 117 119 121 123 125 127 129 131\n"), std::string::npos) << r.out;
  std::ifstream json_file(o.json);
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_EQ(j["warps"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["totals"]["simd_efficiency"].get<double>(), 1.0);
  // Compiled with debug information: the line of the store is known by its text.
  bool store_line = false;
  for (const auto& line : j["lines"]) store_line = store_line || line["source"] == "  dst[i] = src[i] * 2u + add;";
  EXPECT_TRUE(store_line) << j["lines"].dump(1);
  EXPECT_GT(std::filesystem::file_size(o.html), 1000u);
}

TEST(VksimRun, RunsSpirvBinaries) {
  RunOptions o;
  o.shader = std::string(VKSIM_TRACE_TEST_SHADER_DIR) + "/half_branch.comp.spv";
  o.groups = {1, 1, 1};
  o.buffers = {Buffer("binding=0,count=64,print")};
  o.listing = "-";
  const Outcome r = RunTool(o);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0: 1 9 7 11 13 13 19 15\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("source lines, hottest first"), std::string::npos);
}

TEST(VksimRun, RunsOnThePtxPathWithStatisticsPerPtxLine) {
  RunOptions o = Doubler();
  o.executor = "ptx";
  o.json = TempFile("doubler_ptx.json", "");
  const Outcome r = RunTool(o);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("56: 117 119 121 123 125 127 129 131\n"), std::string::npos) << r.out;
  std::ifstream json_file(o.json);
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_EQ(j["warps"].size(), 2u);
  // The rows are the translated kernel's PTX lines: one of them is the store of dst[i].
  bool store_line = false;
  for (const auto& line : j["lines"]) {
    const std::string text = line["source"].get<std::string>();
    if (text.find("st.global.u32") != std::string::npos) {
      store_line = true;
      EXPECT_EQ(line["warp_instructions"].get<uint64_t>(), 2u) << text;  // once per warp
    }
  }
  EXPECT_TRUE(store_line) << j["lines"].dump(1);
}

TEST(VksimRun, BothPathsSideBySide) {
  RunOptions o = Doubler();
  o.executor = "both";
  o.listing = "-";
  const Outcome r = RunTool(o);
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("warp instructions"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("set 0 binding 1: both paths left the same 256 bytes"), std::string::npos) << r.out;
  // Each path stores 64 words in 2 warp accesses of 4 sectors each.
  EXPECT_NE(r.out.find("global sectors"), std::string::npos) << r.out;
  o.json = TempFile("both.json", "");
  EXPECT_EQ(RunTool(o).status, 1);  // both: the comparison is the only report
  o.json.clear();
  o.executor = "cuda";
  EXPECT_NE(RunTool(o).err.find("--executor cuda is not one of spirv, ptx, both"), std::string::npos);
}

// A shader whose result SPIR-V leaves undefined (a shuffle from a lane past the subgroup: the
// SPIR-V executor reads lane 0, PTX's shfl.sync.idx the index modulo 32): the comparison names
// the first word the paths wrote differently, the lane, and both instructions.
TEST(VksimRun, BothPathsNameTheirFirstDifferentWrite) {
  RunOptions o;
  o.shader = TempFile("shuffle_past.comp", R"(#version 450
#extension GL_KHR_shader_subgroup_shuffle : require
layout(local_size_x = 32) in;
layout(set = 0, binding = 3) buffer Out { uint o[]; };
void main() {
  o[gl_LocalInvocationIndex] = 7u;
  o[gl_LocalInvocationIndex] = subgroupShuffle(gl_LocalInvocationIndex + 100u, gl_LocalInvocationIndex + 40u);
}
)");
  o.buffers = {Buffer("binding=3,count=32")};
  o.executor = "both";
  o.listing = "-";
  const Outcome r = RunTool(o);
  EXPECT_EQ(r.status, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("set 0 binding 3: the paths differ from byte 0"), std::string::npos) << r.out;
  // Lane 0 reads index 40: lane 0's 100 on the SPIR-V path, lane 8's 108 on PTX. Its first
  // word (7) agrees, its second does not.
  EXPECT_NE(r.out.find("first different write: workgroup (0,0,0) warp 0 lane 0, its word write #1: "
                       "SPIR-V wrote 0x00000064 to set 0 binding 3 offset 0"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("PTX wrote 0x0000006c to set 0 binding 3 offset 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 7: o[gl_LocalInvocationIndex] = subgroupShuffle"), std::string::npos) << r.out;

  // The doubler agrees word for word.
  RunOptions d = Doubler();
  d.executor = "both";
  d.listing = "-";
  const Outcome same = RunTool(d);
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.out.find("every lane wrote the same words in the same order on both paths (64 words)"), std::string::npos)
      << same.out;
}

TEST(VksimRun, WritesBuffersToFiles) {
  RunOptions o = Doubler();
  o.buffers[1].out = TempFile("doubler.bin", "");
  o.buffers[1].print = false;
  o.listing = TempFile("doubler.txt", "");
  ASSERT_EQ(RunTool(o).status, 0);
  std::ifstream file(o.buffers[1].out, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 64u * 4u);
  uint32_t last = 0;
  std::memcpy(&last, bytes.data() + 63 * 4, 4);
  EXPECT_EQ(last, 63u * 2u + 5u);
  // A buffer read back from that file gives the same bytes.
  RunOptions again = Doubler();
  again.buffers[0] = Buffer("binding=0,file=" + o.buffers[1].out);
  again.buffers[1].print = true;
  const Outcome r = RunTool(again);
  EXPECT_NE(r.out.find("0: 15 19 23 27"), std::string::npos) << r.out;  // (2i + 5) * 2 + 5
}

TEST(VksimRun, MissingOrWrongInputsAreNamed) {
  {
    RunOptions o = Doubler();
    o.buffers.pop_back();
    const Outcome r = RunTool(o);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "vksim-run: set 0 binding 1 is used by the shader but no --buffer gives it\n");
  }
  {
    RunOptions o = Doubler();
    o.push_constants.clear();
    const Outcome r = RunTool(o);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "vksim-run: the shader reads 4 bytes of push constants, but --push gives 0\n");
  }
  {
    RunOptions o = Doubler();
    o.buffers[0].kind = BufferKind::kUniform;
    EXPECT_NE(RunTool(o).err.find("set 0 binding 0 is a storage buffer in the shader, but its --buffer says 'uniform'"),
              std::string::npos);
  }
  {
    RunOptions o = Doubler();
    o.buffers.push_back(o.buffers[0]);
    EXPECT_EQ(RunTool(o).err, "vksim-run: set 0 binding 0 is given twice\n");
  }
  {
    RunOptions o = Doubler();
    o.entry_point = "not_main";
    const Outcome r = RunTool(o);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot run"), std::string::npos) << r.err;
  }
}

TEST(VksimRun, MalformedShadersAreRefused) {
  {
    RunOptions o = Doubler();
    o.shader = TempFile("missing_dir/none.comp", "");
    std::filesystem::remove(o.shader);
    EXPECT_NE(RunTool(o).err.find("cannot read '" + o.shader + "'"), std::string::npos);
  }
  {
    RunOptions o = Doubler();
    o.shader = TempFile("short.spv", std::string("\x03\x02\x23\x07\x00", 5));
    EXPECT_EQ(RunTool(o).err, "vksim-run: '" + o.shader +
                              "' is not a SPIR-V module: 5 bytes (a module is a whole number of 4-byte words, at "
                              "least a 5-word header)\n");
  }
  {
    RunOptions o = Doubler();
    o.shader = TempFile("zeros.spv", std::string(20, '\0'));
    EXPECT_NE(RunTool(o).err.find("its first word is not the magic number 0x07230203"), std::string::npos);
  }
  {
    RunOptions o = Doubler();
    o.shader = TempFile("broken.comp", "#version 450\nvoid main() { undeclared = 1; }\n");
    const Outcome r = RunTool(o);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("glslang could not compile"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("undeclared"), std::string::npos) << r.err;
  }
  {
    // A module that parses but breaks a validation rule (its bound is too small).
    std::ifstream file(std::string(VKSIM_TRACE_TEST_SHADER_DIR) + "/store_lane.comp.spv", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 20u);
    bytes[12] = 2;
    bytes[13] = bytes[14] = bytes[15] = 0;
    RunOptions o;
    o.shader = TempFile("bad_bound.spv", bytes);
    EXPECT_NE(RunTool(o).err.find("is not a valid Vulkan 1.3 module"), std::string::npos);
  }
}

TEST(VksimRun, ArgumentLanguagesRejectTypos) {
  std::string error;
  EXPECT_FALSE(ParseBufferSpec("pattern=iota,count=4", error));
  EXPECT_EQ(error, "--buffer 'pattern=iota,count=4': binding= is missing");
  EXPECT_FALSE(ParseBufferSpec("binding=0,pattern=iota", error));
  EXPECT_EQ(error, "--buffer 'binding=0,pattern=iota': count= (elements) is missing");
  EXPECT_FALSE(ParseBufferSpec("binding=0,count=4,pattern=ramp", error));
  EXPECT_EQ(error, "--buffer 'binding=0,count=4,pattern=ramp': unknown pattern 'ramp' (zero, iota, fill, random; or file=PATH)");
  EXPECT_FALSE(ParseBufferSpec("binding=0,count=4,type=u33", error));
  EXPECT_NE(error.find("unknown type 'u33'"), std::string::npos);
  EXPECT_FALSE(ParseBufferSpec("binding=x,count=4", error));
  EXPECT_NE(error.find("binding must be an integer"), std::string::npos);
  EXPECT_FALSE(ParseBufferSpec("binding=0,count=0", error));
  EXPECT_NE(error.find("count must be at least 1"), std::string::npos);
  EXPECT_FALSE(ParseBufferSpec("binding=0,count=4,pattern=fill,value=300,type=u8", error));
  EXPECT_NE(error.find("'300' is not a u8 value"), std::string::npos) << error;
  EXPECT_FALSE(ParseBufferSpec("binding=0,count=4,colour=red", error));
  EXPECT_NE(error.find("unknown key 'colour'"), std::string::npos);
  EXPECT_FALSE(ParseBufferSpec("binding=0,count", error));
  EXPECT_NE(error.find("'count' is not key=value"), std::string::npos);
  EXPECT_FALSE(ParseTypedValues("u32:1,x", error));
  EXPECT_EQ(error, "'x' is not a u32 value");
  EXPECT_FALSE(ParseTypedValues("1,2", error));
  EXPECT_FALSE(ParseTypedValues("f32:1.5e", error));
  EXPECT_FALSE(ParseSpecialization("a=1", error));
  EXPECT_FALSE(ParseDim3("4,0", error));
  EXPECT_FALSE(ParseDim3("1,2,3,4", error));
  EXPECT_FALSE(ParseDim3("", error));
  const std::optional<simt::Dim3> dims = ParseDim3("4,2", error);
  ASSERT_TRUE(dims);
  EXPECT_EQ(dims->x, 4u);
  EXPECT_EQ(dims->y, 2u);
  EXPECT_EQ(dims->z, 1u);
  const std::optional<std::vector<std::byte>> values = ParseTypedValues("i16:-2,3", error);
  ASSERT_TRUE(values);
  EXPECT_EQ(values->size(), 4u);
  EXPECT_EQ(static_cast<uint8_t>((*values)[0]), 0xfeu);
  EXPECT_EQ(static_cast<uint8_t>((*values)[1]), 0xffu);
}

TEST(VksimRun, PatternsAreExact) {
  std::string error;
  const auto iota = MakeBufferContents(Buffer("binding=0,pattern=iota,type=f32,count=3"), error);
  ASSERT_TRUE(iota);
  EXPECT_EQ(FormatElements(*iota, ElementType::kF32), "0: 0 1 2\n");
  const auto fill = MakeBufferContents(Buffer("binding=0,pattern=fill,value=-3,type=i32,count=2"), error);
  EXPECT_EQ(FormatElements(*fill, ElementType::kI32), "0: -3 -3\n");
  const auto a = MakeBufferContents(Buffer("binding=0,pattern=random,seed=9,count=16"), error);
  const auto b = MakeBufferContents(Buffer("binding=0,pattern=random,seed=9,count=16"), error);
  const auto c = MakeBufferContents(Buffer("binding=0,pattern=random,seed=10,count=16"), error);
  EXPECT_EQ(*a, *b);
  EXPECT_NE(*a, *c);
  EXPECT_FALSE(MakeBufferContents(Buffer("binding=2,file=/nonexistent/x.bin"), error));
  EXPECT_NE(error.find("binding 2: cannot read '/nonexistent/x.bin'"), std::string::npos);
}

}  // namespace
}  // namespace vksim::run
