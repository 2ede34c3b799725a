// GLSL -> SPIR-V through glslang's C interface (glsl_compiler.h).
#include "tools/run/glsl_compiler.h"

#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>

#include <mutex>

namespace vksim::run {

CompiledGlsl CompileComputeGlsl(const std::string& source, const std::string& file_name) {
  static std::once_flag initialized;
  std::call_once(initialized, [] { glslang_initialize_process(); });
  CompiledGlsl result;
  glslang_input_t input{};
  input.language = GLSLANG_SOURCE_GLSL;
  input.stage = GLSLANG_STAGE_COMPUTE;
  input.client = GLSLANG_CLIENT_VULKAN;
  input.client_version = GLSLANG_TARGET_VULKAN_1_3;
  input.target_language = GLSLANG_TARGET_SPV;
  input.target_language_version = GLSLANG_TARGET_SPV_1_6;
  input.code = source.c_str();
  input.default_version = 450;
  input.default_profile = GLSLANG_NO_PROFILE;
  input.messages = static_cast<glslang_messages_t>(GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT |
                                                   GLSLANG_MSG_DEBUG_INFO_BIT);
  input.resource = glslang_default_resource();
  glslang_shader_t* shader = glslang_shader_create(&input);
  glslang_program_t* program = nullptr;
  if (!glslang_shader_preprocess(shader, &input) || !glslang_shader_parse(shader, &input)) {
    result.error = file_name + ": " + glslang_shader_get_info_log(shader);
  } else {
    program = glslang_program_create();
    glslang_program_add_shader(program, shader);
    if (!glslang_program_link(program, GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT)) {
      result.error = file_name + ": " + glslang_program_get_info_log(program);
    } else {
      // The source the debug information embeds (DebugSource), set on the linked stage.
      glslang_program_add_source_text(program, GLSLANG_STAGE_COMPUTE, source.c_str(), source.size());
      glslang_program_set_source_file(program, GLSLANG_STAGE_COMPUTE, file_name.c_str());
      glslang_spv_options_t options{};
      options.generate_debug_info = true;
      options.disable_optimizer = true;
      options.validate = true;
      options.emit_nonsemantic_shader_debug_info = true;
      options.emit_nonsemantic_shader_debug_source = true;
      glslang_program_SPIRV_generate_with_options(program, GLSLANG_STAGE_COMPUTE, &options);
      result.words.resize(glslang_program_SPIRV_get_size(program));
      glslang_program_SPIRV_get(program, result.words.data());
      if (const char* messages = glslang_program_SPIRV_get_messages(program); messages != nullptr && *messages) {
        result.error = messages;
      }
    }
  }
  if (program != nullptr) glslang_program_delete(program);
  glslang_shader_delete(shader);
  return result;
}

}  // namespace vksim::run
