#include "common/gpu/parameter_uniforms.hpp"

namespace shadelab {

void set_parameter_uniforms(const ShaderProgram& program, const Options& parameters,
                            const std::string& prefix) {
  const OptionSet* declared = parameters.declared();
  if (declared == nullptr) return;
  for (const OptionSpec& spec : declared->specs()) {
    const std::string uniform = prefix + spec.name;
    // A parameter the program never mentions is the chapter's to use elsewhere (which texture an
    // object wears, say).
    if (!program.declares(uniform)) continue;
    if (spec.optional) program.set(prefix + "has_" + spec.name, parameters.has(spec.name) ? 1 : 0);
    if (!parameters.has(spec.name)) continue;
    switch (spec.kind) {
      case OptionSpec::Kind::number:
        program.set(uniform, parameters.number(spec.name));
        break;
      case OptionSpec::Kind::color:
        program.set(uniform, parameters.color(spec.name));
        break;
      case OptionSpec::Kind::flag:
        program.set(uniform, parameters.flag(spec.name) ? 1 : 0);
        break;
      case OptionSpec::Kind::choice:
        program.set(uniform, parameters.choice_index(spec.name));
        break;
    }
  }
}

std::string glsl_fields(const OptionSet& declared) {
  std::string fields;
  for (const OptionSpec& spec : declared.specs()) {
    if (spec.optional) fields += "bool has_" + spec.name + "; ";
    switch (spec.kind) {
      case OptionSpec::Kind::number:
        fields += "float ";
        break;
      case OptionSpec::Kind::color:
        fields += "vec3 ";
        break;
      case OptionSpec::Kind::flag:
        fields += "bool ";
        break;
      case OptionSpec::Kind::choice:
        fields += "int ";
        break;
    }
    fields += spec.name + "; ";
  }
  return fields;
}

}  // namespace shadelab
