// Textured surfaces in the reference: texture coordinates on the exact shapes, and nearest or
// bilinear sampling of the same PNG files a chapter uploads, in double precision and written
// from the definitions (the OpenGL 4.6 core specification, section 8.14 "Texture Minification"
// and 8.15 "Texture Magnification"; the sRGB curves of formulas.hpp), not from the GLSL. Which
// file a chapter's parameter names, and what it scales, is the chapter's own reference model.
// Mip selection is not reproduced: a view whose answer depends on it is "excluded" in its
// chapter.json.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/gpu/texture.hpp"
#include "common/scene/options.hpp"
#include "reference/formulas.hpp"
#include "reference/ray_cast.hpp"

namespace shadelab::reference {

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

// What a map parameter samples: a view's own image file, or the project's file of its built-in
// choice, `files[choice index]` ("" for "none").
struct MapSource {
  const MapFile* file = nullptr;
  const std::string* builtin = nullptr;
  [[nodiscard]] bool empty() const { return file == nullptr && builtin->empty(); }
};
MapSource map_source(const Options& parameters, const std::string& name,
                     const std::vector<std::string>& files);

// Texture images by file name (assets/textures/), or a view's own file (read_map_image, as
// the lessons read it), each file read once.
class TextureCache {
 public:
  const TextureImage& get(const std::string& file);
  const TextureImage& get(const MapFile& file);

 private:
  std::map<std::string, TextureImage> images_;
  std::map<std::filesystem::path, TextureImage> files_;
};

}  // namespace shadelab::reference
