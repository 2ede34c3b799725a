// A GLSL rendering of a SPIR-V module by SPIRV-Cross, shown by the reports when the module
// carries no source lines (glslang without -g, or a module from another compiler).
#include "trace/glsl_rendering.h"

#include <spirv_cross/spirv_cross_c.h>

namespace vksim::trace {

bool RenderGlsl(std::span<const uint32_t> words, std::string& glsl, std::string& error) {
  spvc_context context = nullptr;
  if (spvc_context_create(&context) != SPVC_SUCCESS) {
    error = "SPIRV-Cross could not create a context";
    return false;
  }
  spvc_parsed_ir ir = nullptr;
  spvc_compiler compiler = nullptr;
  spvc_compiler_options options = nullptr;
  const char* source = nullptr;
  const bool ok =
      spvc_context_parse_spirv(context, words.data(), words.size(), &ir) == SPVC_SUCCESS &&
      spvc_context_create_compiler(context, SPVC_BACKEND_GLSL, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler) ==
          SPVC_SUCCESS &&
      spvc_compiler_create_compiler_options(compiler, &options) == SPVC_SUCCESS &&
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_GLSL_VERSION, 450) == SPVC_SUCCESS &&
      spvc_compiler_options_set_bool(options, SPVC_COMPILER_OPTION_GLSL_VULKAN_SEMANTICS, SPVC_TRUE) ==
          SPVC_SUCCESS &&
      spvc_compiler_install_compiler_options(compiler, options) == SPVC_SUCCESS &&
      spvc_compiler_compile(compiler, &source) == SPVC_SUCCESS;
  if (ok) {
    glsl = source;
  } else {
    error = std::string("SPIRV-Cross could not render the module as GLSL: ") + spvc_context_get_last_error_string(context);
  }
  spvc_context_destroy(context);
  return ok;
}

}  // namespace vksim::trace
