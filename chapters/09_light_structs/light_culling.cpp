#include "09_light_structs/light_culling.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>

#include "09_light_structs/light_buffer.hpp"
#include "common/core/error.hpp"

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

ObjectLightBuffer::ObjectLightBuffer() { glGenBuffers(1, &id_); }

ObjectLightBuffer::~ObjectLightBuffer() { glDeleteBuffers(1, &id_); }

void ObjectLightBuffer::upload(const std::vector<shadelab::LightSpec>& lights,
                               const std::vector<std::vector<std::uint32_t>>& lists,
                               int max_lights) {
  GLint alignment = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  // The block as light_block.glsl declares it with this MAX_LIGHTS: the count's 16 bytes, then
  // 64 bytes per Light (the static_asserts in light_buffer.hpp).
  block_size_ = 16 + static_cast<GLsizeiptr>(sizeof(Light)) * max_lights;
  stride_ = (block_size_ + alignment - 1) / alignment * alignment;
  std::vector<unsigned char> bytes(static_cast<std::size_t>(stride_) * lists.size(), 0);
  for (std::size_t object = 0; object < lists.size(); ++object) {
    const std::vector<std::uint32_t>& list = lists[object];
    if (list.size() > static_cast<std::size_t>(max_lights)) {
      throw shadelab::Error("object " + std::to_string(object) + " has " +
                            std::to_string(list.size()) + " lights, MAX_LIGHTS is " +
                            std::to_string(max_lights));
    }
    unsigned char* block = bytes.data() + static_cast<std::size_t>(stride_) * object;
    const auto count = static_cast<std::int32_t>(list.size());
    std::memcpy(block, &count, sizeof(count));
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Light light = pack_light(lights[list[i]]);
      std::memcpy(block + 16 + sizeof(Light) * i, &light, sizeof(Light));
    }
  }
  if (bytes == sent_) return;  // a still frame sends nothing
  glBindBuffer(GL_UNIFORM_BUFFER, id_);
  if (bytes.size() != sent_.size()) {
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(),
                 GL_DYNAMIC_DRAW);
  } else {
    glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(bytes.size()), bytes.data());
  }
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  sent_ = std::move(bytes);
}

void ObjectLightBuffer::bind(std::size_t object) const {
  glBindBufferRange(GL_UNIFORM_BUFFER, kLightBlockBinding, id_,
                    stride_ * static_cast<GLintptr>(object), block_size_);
}

int specialised_max_lights(std::size_t n) {
  int max = 1;
  while (static_cast<std::size_t>(max) < n) max *= 2;
  return max;
}

}  // namespace lesson
