// The reference renderer's lighting: the equations the chapters teach, evaluated in double
// precision and written from the published formulas, not from the GLSL. One LightingModel says
// which terms a chapter computes for one render (its options applied); shade() evaluates them at
// one point.
#pragma once

#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/options.hpp"
#include "common/scene/view.hpp"

namespace shadelab::reference {

using Vec3 = glm::dvec3;

// Which family of equations a chapter uses: the chapter declares it by name in its chapter.json
// ("reference": {"equations": "spot"}); 01-03 share one fixed light.
enum class Equations {
  fixed_light,  // 01-03: one fixed directional light, 0.25 + 0.75 max(N.L, 0)
  ambient,      // 04: ambient + directional light, no cosine
  lambert,      // 05: ambient + Lambert, directional lights only
  phong,        // 06: + Phong or Blinn-Phong specular, directional lights only
  attenuation,  // 07: every light, attenuated; a spot is lit like a point light
  spot,         // 08, 09: every light, attenuated, spots with their cone
  textured,     // 11: spot's lights on textured surfaces with a white Blinn-Phong highlight,
                // plus emission, encoded to sRGB (reference/texture_sampling.hpp)
  cook_torrance,  // 12: the lights of `spot`, Cook-Torrance microfacet BRDF, tone map, sRGB
};

// What the reference needs to know about a chapter, from the chapter itself: what its lesson
// declares (options and parameters, to read its view files) and the equations and normals its chapter.json
// declares. Never inferred from the chapter's number.
struct ChapterModel {
  std::string name;
  Equations equations = Equations::spot;
  bool flat_normals = false;  // "normals": "flat": one normal per face by definition (chapter 01)
  ViewSchema schema;
};

// Reads DIRECTORY/chapter.json's "reference" section for the chapter NAME whose lesson declared
// `schema`. Throws Error naming the file when the equations are missing or unknown.
ChapterModel chapter_model(const std::string& name, const std::filesystem::path& directory,
                           ViewSchema schema);

struct LightingModel {
  Equations equations = Equations::spot;
  bool show_normals = false;  // 01-03 output=normals: the normal as a colour
  int ambient_term = 0;       // 04: 0 total, 1 ambient only, 2 light only
  bool blinn_phong = false;   // 06+: Blinn-Phong instead of Phong
  double blinn_scale = 4.0;   // 06: the matched exponent (4x), or 1 for "same"
  bool classic_only = false;  // 07+: attenuation=classic for every light
  // An option value that shows an approximation the reference does not reproduce (flat normals,
  // mat3(model), per-vertex lighting): the reference computes the exact answer instead, and the
  // accuracy tests do not hold such pixels to the bound.
  bool approximate = false;
  // Flat normals (chapter 01, 02's normals=flat) are only approximate on curved shapes: on a
  // cube, a plane or a mesh's own triangles one normal per face is the exact answer.
  bool flat_normals = false;
  bool encode_output = false;  // 11: the output encoded to sRGB (its gamma option)
  // 12: brdf=blinn_phong (Blinn-Phong at the highlight size of the roughness), tone_map=clamp
  // (no tone map), and the exposure that scales the light before the tone map.
  bool blinn_phong_brdf = false;
  bool tone_map = true;
  double exposure = 1.0;
};

// The terms `chapter` computes with `options` in force.
LightingModel lighting_model(const ChapterModel& chapter, const Options& options);

struct SurfacePoint {
  Vec3 position;  // world space
  Vec3 normal;    // world space, unit length
  Vec3 color;     // the object's colour
  double shininess = 32.0;  // chapter 06's parameter, where the chapter declares it
  const Options* parameters = nullptr;  // the object's parameters, as its chapter declared them
  std::optional<Vec3> specular_color;  // 11: the highlight's own colour; else the object's
  Vec3 emission{0.0};                  // 11: light the surface emits, L_e
};

// The colour at `point` seen from `camera`: ambient + the sum over lights of (diffuse +
// specular) x attenuation x spot cone (Phong 1975's sum, with OpenGL's attenuation and spot).
Vec3 shade(const LightingModel& model, const SurfacePoint& point, const Vec3& camera,
           const Vec3& ambient, const std::vector<LightSpec>& lights);

}  // namespace shadelab::reference
