// A chapter's declared parameters (Lesson::declare_object, declare_light) on their way to GLSL:
// as uniforms, and as the fields of a struct that the framework writes for the chapter.
#pragma once

#include <string>

#include "common/gpu/shader_program.hpp"
#include "common/scene/options.hpp"

namespace shadelab {

// Sets each declared parameter as the uniform PREFIX + name, where the program declares it: a
// number as a float, a colour as a vec3, a flag as 0 or 1, a choice as the index of its value.
// An optional number also sets PREFIX + "has_" + name to whether the view gave it.
void set_parameter_uniforms(const ShaderProgram& program, const Options& parameters,
                            const std::string& prefix);

// The GLSL struct fields for `declared`, in declaration order ("bool has_range; float range;
// float linear;"), the same types set_parameter_uniforms() sets.
std::string glsl_fields(const OptionSet& declared);

}  // namespace shadelab
