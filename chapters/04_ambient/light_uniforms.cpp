#include "04_ambient/light_uniforms.hpp"

#include <string>

#include "common/error.hpp"

namespace lesson {

void set_lights(const shadelab::ShaderProgram& program,
                const std::vector<shadelab::LightSpec>& lights) {
  if (lights.size() > static_cast<std::size_t>(kMaxLights)) {
    throw shadelab::Error("this chapter draws at most " + std::to_string(kMaxLights) +
                          " lights; the view has " + std::to_string(lights.size()));
  }
  program.set("u_light_count", static_cast<int>(lights.size()));
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const shadelab::LightSpec& light = lights[i];
    const std::string at = "u_lights[" + std::to_string(i) + "].";
    program.set(at + "type", static_cast<int>(light.type));
    program.set(at + "color", light.color);
    program.set(at + "intensity", light.intensity);
    program.set(at + "direction", light.direction);
    program.set(at + "position", light.position);
    program.set(at + "has_range", light.range.has_value() ? 1 : 0);
    program.set(at + "range", light.range.value_or(0.0F));
    program.set(at + "linear", light.linear);
    program.set(at + "quadratic", light.quadratic);
    program.set(at + "spot_falloff", light.spot_falloff);
  }
}

glm::vec3 ambient_term(const glm::vec3& ambient_color, const glm::vec3& surface_color) {
  return ambient_color * surface_color;
}

}  // namespace lesson
