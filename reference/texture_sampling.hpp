// Chapter 11's textured surfaces in the reference: the sRGB curves, texture coordinates on the
// exact shapes, and nearest or bilinear sampling of the same PNG files the chapter uploads, all
// in double precision and written from the definitions (IEC 61966-2-1; the OpenGL 4.6 core
// specification, section 8.14 "Texture Minification" and 8.15 "Texture Magnification"), not from
// the GLSL. Mip selection is not reproduced: a view whose answer depends on it is "excluded" in
// its chapter.json.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>

#include "common/gpu/texture.hpp"
#include "common/scene/options.hpp"
#include "reference/ray_cast.hpp"

namespace shadelab::reference {

double srgb_decode(double encoded);
double srgb_encode(double linear);  // clamps to [0, 1] first, as a display does

// When the sRGB decode happens: in the sampler, per texel before filtering (GL_SRGB8_ALPHA8);
// never (an sRGB file read as linear values); or after filtering (GL_RGBA8, decoded in the
// shader).
enum class Decode { before_filter, none, after_filter };

// The texture at uv: GL_REPEAT, v = 0 the image's bottom row, texel centres at (i + 0.5) / size.
Vec3 sample_texture(const TextureImage& image, glm::dvec2 uv, bool bilinear, Decode decode);

// The mesh's texture coordinates at an object-space point of an exact shape, as
// common/scene/primitives.cpp lays them out; none for the torus and OBJ meshes, which the
// reference does not texture.
std::optional<glm::dvec2> surface_uv(Shape shape, const Vec3& point);

// Chapter 11's surface at one point: its maps read at uv, scaled by the object's parameters.
struct TexturedSurface {
  Vec3 albedo;
  double specular = 0.0;  // the strength of a white highlight
  Vec3 emission;
  double shininess = 32.0;
};

// The chapter's textures, each file read once.
class TextureCache {
 public:
  const TextureImage& get(const std::string& file);

 private:
  std::map<std::string, TextureImage> images_;
};

// The object's parameters (albedo_map, specular_map, emissive_map, specular, emission,
// emission_strength, uv_scale, shininess) and colour at uv; `options` are the view's options
// (gamma, filter) for this pixel.
TexturedSurface textured_surface(const Options& parameters, const glm::vec3& color,
                                 const Options& options, glm::dvec2 uv, TextureCache& textures);

}  // namespace shadelab::reference
