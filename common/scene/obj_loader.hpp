// Wavefront OBJ files through tinyobjloader. Polygons are triangulated (as fans); every shape in
// the file becomes part of one mesh, or of one mesh per material of its .mtl file (Wavefront's
// MTL format, with the PBR extension's Pr, Pm, Ke and their maps). Normals are kept only if
// every face corner has one; otherwise the mesh has none and the chapter computes them
// (averaging face normals, say).
// Zero-area triangles are kept: the normal lessons decide what they mean.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/mesh_data.hpp"

namespace shadelab {

// One material of an OBJ file's .mtl, as the file gives it. Texture paths are resolved against
// the OBJ file's folder (where tinyobjloader finds the .mtl), written as .mtl files really write
// them: relative, with spaces, with Windows' backslashes (".\\wood.jpg").
struct ObjMaterial {
  std::string name;
  // false for the faces that use no material of the .mtl (before any usemtl, or an unknown
  // name): they keep the view's and the chapter's defaults, and the values below mean nothing.
  bool given = true;
  glm::vec3 diffuse{0.8F};   // Kd
  glm::vec3 specular{0.0F};  // Ks
  float shininess = 0.0F;    // Ns, the Phong exponent
  glm::vec3 emission{0.0F};  // Ke
  float opacity = 1.0F;      // d (dissolve)
  // The PBR extension's Pr and Pm: present when the material gives either or their maps.
  std::optional<float> roughness;
  std::optional<float> metallic;
  // The texture files it names, by MTL keyword: map_Kd, map_Ks, map_Ke, norm (map_Bump and
  // bump too), map_Pr, map_Pm. Whether each exists is for the chapter that uses it to say.
  std::map<std::string, std::filesystem::path> maps;
};

// The name that stands for the faces without a material. usemtl names are one word, so no
// material a face uses can be called this.
inline constexpr const char* kFacesWithoutMaterial = "(no material)";

// At most this many materials a model's faces use (each becomes an object, a draw call and its
// textures); an .mtl may declare no more than this either (the grader, grader/staging.cpp).
inline constexpr std::size_t kMaxObjMaterials = 256;

// The materials the file's faces use, in order of first use; none when the file names no .mtl
// or its faces use none. Faces without a material, in a file whose others have one, are one
// more entry, kFacesWithoutMaterial (given false). A missing .mtl, and each usemtl name the
// .mtl lacks (once per name), add a line to `warnings`. Throws Error for more than
// kMaxObjMaterials materials.
std::vector<ObjMaterial> load_obj_materials(const std::filesystem::path& path,
                                            std::vector<std::string>& warnings);

// Throws Error naming the file (and line, where the parser gives one) when the file is missing,
// malformed, has an index out of range, or holds no triangles. With a `material`, only the faces
// that use it (kFacesWithoutMaterial: those that use none).
MeshData load_obj(const std::filesystem::path& path, const std::string& material = {});

// A texture's name as an .mtl writes it, as the path the loader reads relative to the .mtl's
// folder: Windows' backslashes are folder separators, trailing spaces are not part of it.
std::filesystem::path mtl_texture_name(std::string name);

// A line of an .mtl that names a texture, parsed as tinyobjloader parses it: the keyword, the
// options after it (-s 1 1 1, ...), then the name, the rest of the line. `name_at` is where the
// name starts in the line; `read` says whether load_obj_materials reads this keyword (map_Kd,
// map_Ks, map_Ke, norm, map_Bump, bump, map_Pr, map_Pm) or it is one no chapter uses (map_Ka,
// map_Ns, map_d, disp, refl, map_Ps). None for a line that names no texture.
struct MtlTextureStatement {
  std::string keyword;
  std::string name;
  std::size_t name_at = 0;
  bool read = false;
};
std::optional<MtlTextureStatement> mtl_texture_statement(const std::string& line);

}  // namespace shadelab
