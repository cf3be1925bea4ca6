#include "10_light_culling/light_culling.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace lesson {
namespace {

// Float positions on the GPU are rounded: widen every test by this share of the distances
// involved (1e-4 is hundreds of float ulps, so the margin can only keep a light, never drop one).
constexpr float kMargin = 1e-4F;

}  // namespace

shadelab::BoundingSphere world_bounds(const shadelab::SceneObject& object) {
  const shadelab::BoundingSphere local = shadelab::bounding_sphere(object.geometry);
  const glm::mat4& m = object.model;
  const float stretch = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])),
                                  glm::length(glm::vec3(m[2]))});
  return {glm::vec3(m * glm::vec4(local.center, 1.0F)), local.radius * stretch};
}

// [light-reaches]
bool light_reaches(const shadelab::LightSpec& light, const shadelab::BoundingSphere& bounds,
                   const CullRule& rule) {
  if (light.type == shadelab::LightType::directional) return true;
  const glm::vec3 offset = bounds.center - light.position;
  const float distance = glm::length(offset);
  const float margin = kMargin * (distance + bounds.radius) + 1e-6F;
  // Nearest point of the sphere to the light; 0 when the light is inside it.
  const float nearest = std::max(distance - bounds.radius - margin, 0.0F);
  const shadelab::Options& parameters = light.parameters;  // chapter 07's and 08's
  const bool ranged = parameters.has("range") && rule.range_attenuation;
  if (ranged && nearest >= parameters.number("range")) return false;
  if (light.type == shadelab::LightType::spot && parameters.number("spot_falloff") > 0.0F &&
      glm::dot(offset, light.direction) < -(bounds.radius + margin)) {
    return false;  // the whole sphere is behind the spot
  }
  if (rule.classic_epsilon > 0.0F && !ranged) {
    // Diffuse and specular are each at most the light's radiance times a colour <= 1.
    const float radiance = light.intensity * std::max({light.color.r, light.color.g, light.color.b});
    const float attenuation =
        1.0F / (1.0F + parameters.number("linear") * nearest +
                parameters.number("quadratic") * nearest * nearest);
    if (2.0F * radiance * attenuation < rule.classic_epsilon) return false;
  }
  return true;
}
// [light-reaches]

std::vector<std::uint32_t> lights_reaching(const std::vector<shadelab::LightSpec>& lights,
                                           const shadelab::BoundingSphere& bounds,
                                           const CullRule& rule) {
  std::vector<std::uint32_t> list;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (light_reaches(lights[i], bounds, rule)) list.push_back(static_cast<std::uint32_t>(i));
  }
  return list;
}

}  // namespace lesson
