// Chapter 10, first step: per-object culling. Each object is drawn with only the lights that can
// reach its bounding sphere. A light is left out only where its contribution is exactly zero, so
// the image does not change by a single bit (tests/culling_check.cpp), while a pixel of a scene
// with many short-range lights loops over a few lights instead of all of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/scene/mesh_data.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/view.hpp"

namespace lesson {

// The object's mesh bounds carried into world space: the centre through the model matrix, the
// radius times the largest stretch of mat3(model) (the length of its longest column bounds it for
// a rotation times a scale, which is every model matrix a view can make).
shadelab::BoundingSphere world_bounds(const shadelab::SceneObject& object);

// When a light may be left out of an object's draw.
struct CullRule {
  bool range_attenuation = true;  // the lesson's "attenuation" option is "range"
  // > 0: also leave out a light whose classic attenuation keeps its contribution below this
  // everywhere on the object (an approximation: the benchmark measures what it costs).
  float classic_epsilon = 0.0F;
};

// False only where the light adds exactly 0 to every point within `bounds`:
//   - range-based attenuation is exactly 0 from d = range on (attenuation.glsl);
//   - a spot's cone, saturate(dot(-L, axis))^falloff, is exactly 0 behind the plane through the
//     spot perpendicular to its axis (for falloff > 0; falloff 0 lights every direction).
// A directional light reaches everything. The tests are made conservative by a relative margin
// for the float rounding of the positions the GPU interpolates.
bool light_reaches(const shadelab::LightSpec& light, const shadelab::BoundingSphere& bounds,
                   const CullRule& rule);

// The indices of the lights that reach `bounds`, in the view's order, so that the shader sums
// the remaining terms in the same order as without culling.
std::vector<std::uint32_t> lights_reaching(const std::vector<shadelab::LightSpec>& lights,
                                           const shadelab::BoundingSphere& bounds,
                                           const CullRule& rule);

}  // namespace lesson
