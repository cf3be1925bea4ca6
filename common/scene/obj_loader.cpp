#include "common/scene/obj_loader.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <utility>

#include "common/core/error.hpp"

namespace shadelab {
namespace {

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

glm::vec3 read_vec3(const std::vector<tinyobj::real_t>& values, int index) {
  const auto at = static_cast<std::size_t>(index) * 3;
  return {values[at], values[at + 1], values[at + 2]};
}

glm::vec2 read_vec2(const std::vector<tinyobj::real_t>& values, int index) {
  const auto at = static_cast<std::size_t>(index) * 2;
  return {values[at], values[at + 1]};
}

struct ParsedObj {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning;
};

// The file through tinyobjloader, with its .mtl looked for in the file's folder.
ParsedObj parse_obj(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    throw Error(name + ": OBJ file not found");
  }
  ParsedObj obj;
  std::string error;
  // A file named without a folder lies in the current one, not in "/".
  const std::string folder =
      path.has_parent_path() ? path.parent_path().string() + "/" : std::string("./");
  const bool ok = tinyobj::LoadObj(&obj.attrib, &obj.shapes, &obj.materials, &obj.warning,
                                   &error, name.c_str(), folder.c_str(), /*triangulate=*/true);
  if (!ok || !error.empty()) {
    throw Error(name + ": malformed OBJ file: " + first_line(error.empty() ? obj.warning : error));
  }
  return obj;
}

// A texture as an .mtl names it, relative to `folder`. Empty when the material names none.
std::filesystem::path texture_file(const std::filesystem::path& folder, const std::string& name) {
  if (name.empty()) return {};
  return (folder / mtl_texture_name(name)).lexically_normal();
}

// The names tinyobjloader gives each usemtl line whose material its .mtl lacks, each once.
std::vector<std::string> unknown_material_names(const std::string& warning) {
  static const std::string before = "material [ '";
  static const std::string after = "' ] not found in .mtl";
  std::vector<std::string> names;
  for (std::size_t at = 0; (at = warning.find(before, at)) != std::string::npos;) {
    at += before.size();
    const std::size_t end = warning.find(after, at);
    if (end == std::string::npos) break;
    std::string name = warning.substr(at, end - at);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    at = end;
  }
  return names;
}

glm::vec3 vec3_of(const tinyobj::real_t* values) { return {values[0], values[1], values[2]}; }

}  // namespace

std::vector<ObjMaterial> load_obj_materials(const std::filesystem::path& path,
                                            std::vector<std::string>& warnings) {
  const ParsedObj obj = parse_obj(path);
  // tinyobjloader warns of a missing .mtl ("Material file [ x ] not found") and goes on.
  if (const std::size_t at = obj.warning.find("Material file ["); at != std::string::npos) {
    warnings.push_back(path.string() + ": " + first_line(obj.warning.substr(at)) +
                       "; its objects keep the view's colour");
  }
  // Material ids in order of first use; -1 for the faces that use none of the .mtl's.
  std::vector<int> used;
  for (const tinyobj::shape_t& shape : obj.shapes) {
    for (int id : shape.mesh.material_ids) {
      if (id < 0 || static_cast<std::size_t>(id) >= obj.materials.size()) id = -1;
      if (std::find(used.begin(), used.end(), id) == used.end()) used.push_back(id);
    }
  }
  // A file whose faces use no material is one object, as a file without an .mtl is.
  if (std::find_if(used.begin(), used.end(), [](int id) { return id >= 0; }) == used.end()) {
    return {};
  }
  if (used.size() > kMaxObjMaterials) {
    throw Error(path.string() + ": its faces use " + std::to_string(used.size()) +
                " materials, more than the " + std::to_string(kMaxObjMaterials) +
                " a scene takes (each is an object of its own): merge materials in a modelling "
                "program");
  }
  for (const std::string& name : unknown_material_names(obj.warning)) {
    warnings.push_back(path.string() + ": usemtl " + name +
                       " names no material of its .mtl; those faces keep the view's material");
  }
  std::vector<ObjMaterial> materials;
  const std::filesystem::path folder = path.parent_path();
  for (const int id : used) {
    if (id < 0) {
      ObjMaterial none;
      none.name = kFacesWithoutMaterial;
      none.given = false;
      materials.push_back(std::move(none));
      continue;
    }
    const tinyobj::material_t& m = obj.materials[static_cast<std::size_t>(id)];
    ObjMaterial material;
    material.name = m.name;
    material.diffuse = vec3_of(m.diffuse);
    material.specular = vec3_of(m.specular);
    material.shininess = m.shininess;
    material.emission = vec3_of(m.emission);
    material.opacity = m.dissolve;
    const std::pair<const char*, const std::string*> textures[] = {
        {"map_Kd", &m.diffuse_texname},   {"map_Ks", &m.specular_texname},
        {"map_Ke", &m.emissive_texname},  {"norm", &m.normal_texname},
        {"norm", &m.bump_texname},        {"map_Pr", &m.roughness_texname},
        {"map_Pm", &m.metallic_texname}};
    for (const auto& [keyword, texture] : textures) {
      const std::filesystem::path file = texture_file(folder, *texture);
      if (!file.empty() && material.maps.count(keyword) == 0) material.maps[keyword] = file;
    }
    const bool pbr = m.roughness != 0.0F || m.metallic != 0.0F ||
                     material.maps.count("map_Pr") != 0 || material.maps.count("map_Pm") != 0;
    if (pbr) {
      material.roughness = m.roughness;
      material.metallic = m.metallic;
    }
    materials.push_back(std::move(material));
  }
  return materials;
}

MeshData load_obj(const std::filesystem::path& path, const std::string& material) {
  const std::string name = path.string();
  ParsedObj obj = parse_obj(path);
  const tinyobj::attrib_t& attrib = obj.attrib;
  std::vector<tinyobj::shape_t>& shapes = obj.shapes;
  if (!material.empty()) {
    // Only the faces of `material` (triangles: three corners a face).
    // kFacesWithoutMaterial: -1, which stands for every id the .mtl has no material for.
    const int count = static_cast<int>(obj.materials.size());
    int id = -1;
    for (int i = 0; i < count; ++i) {
      if (obj.materials[static_cast<std::size_t>(i)].name == material) id = i;
    }
    if (id < 0 && material != kFacesWithoutMaterial) {
      throw Error(name + ": the file's .mtl has no material '" + material + "'");
    }
    for (tinyobj::shape_t& shape : shapes) {
      std::vector<tinyobj::index_t> kept;
      for (std::size_t face = 0; face < shape.mesh.material_ids.size(); ++face) {
        int face_id = shape.mesh.material_ids[face];
        if (face_id >= count) face_id = -1;
        if (face_id != id) continue;
        for (std::size_t k = 0; k < 3 && face * 3 + k < shape.mesh.indices.size(); ++k) {
          kept.push_back(shape.mesh.indices[face * 3 + k]);
        }
      }
      shape.mesh.indices = std::move(kept);
    }
  }

  const int vertex_count = static_cast<int>(attrib.vertices.size() / 3);
  const int normal_count = static_cast<int>(attrib.normals.size() / 3);
  const int uv_count = static_cast<int>(attrib.texcoords.size() / 2);
  bool every_corner_has_normal = true;
  bool every_corner_has_uv = true;
  for (const tinyobj::shape_t& shape : shapes) {
    for (const tinyobj::index_t& corner : shape.mesh.indices) {
      if (corner.vertex_index < 0 || corner.vertex_index >= vertex_count) {
        throw Error(name + ": malformed OBJ file: a face uses vertex " +
                    std::to_string(corner.vertex_index + 1) + " but the file has " +
                    std::to_string(vertex_count));
      }
      if (corner.normal_index >= normal_count) {
        throw Error(name + ": malformed OBJ file: a face uses normal " +
                    std::to_string(corner.normal_index + 1) + " but the file has " +
                    std::to_string(normal_count));
      }
      if (corner.texcoord_index >= uv_count) {
        throw Error(name + ": malformed OBJ file: a face uses texture coordinate " +
                    std::to_string(corner.texcoord_index + 1) + " but the file has " +
                    std::to_string(uv_count));
      }
      every_corner_has_normal = every_corner_has_normal && corner.normal_index >= 0;
      every_corner_has_uv = every_corner_has_uv && corner.texcoord_index >= 0;
    }
  }

  MeshData mesh;
  // One output vertex per distinct (position, normal, texture coordinate); without normals or
  // coordinates, per position, so faces keep sharing vertices and smoothing can find their
  // neighbours. Texture coordinates count only when every corner has one (a texture seam then
  // splits vertices, as it must).
  std::map<std::tuple<int, int, int>, std::uint32_t> vertex_of;
  for (const tinyobj::shape_t& shape : shapes) {
    for (const tinyobj::index_t& corner : shape.mesh.indices) {
      const int normal = every_corner_has_normal ? corner.normal_index : -1;
      const int uv = every_corner_has_uv ? corner.texcoord_index : -1;
      const auto key = std::make_tuple(corner.vertex_index, normal, uv);
      auto [it, inserted] =
          vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (inserted) {
        mesh.positions.push_back(read_vec3(attrib.vertices, corner.vertex_index));
        if (normal >= 0) mesh.normals.push_back(read_vec3(attrib.normals, normal));
        if (uv >= 0) mesh.uvs.push_back(read_vec2(attrib.texcoords, uv));
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (mesh.indices.empty()) throw Error(name + ": the OBJ file has no faces");
  // With normals from the file the tangents follow now; without, whoever computes the normals
  // (a chapter's smoothing) can call uv_tangents() after.
  mesh.tangents = uv_tangents(mesh);
  for (const glm::vec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw Error(name + ": malformed OBJ file: a vertex position is not a finite number");
    }
  }
  return mesh;
}

std::filesystem::path mtl_texture_name(std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  while (!name.empty() && (name.back() == ' ' || name.back() == '\r')) name.pop_back();
  return name;
}

std::optional<MtlTextureStatement> mtl_texture_statement(const std::string& line) {
  // tinyobjloader's LoadMtl: trailing blanks, then the line's end, go; leading blanks are
  // skipped; a keyword counts when a blank follows it.
  std::string text = line.substr(0, line.find_last_not_of(" \t") + 1);
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty() && text.back() == '\r') text.pop_back();
  const std::size_t start = text.find_first_not_of(" \t");
  if (start == std::string::npos) return std::nullopt;
  static const std::pair<const char*, bool> keywords[] = {
      {"map_Ka", false},  {"map_Kd", true},    {"map_Ks", true},    {"map_Ns", false},
      {"map_bump", true}, {"map_Bump", true},  {"bump", true},      {"map_d", false},
      {"map_disp", false}, {"map_Disp", false}, {"disp", false},    {"refl", false},
      {"map_Pr", true},   {"map_Pm", true},    {"map_Ps", false},   {"map_Ke", true},
      {"norm", true}};
  for (const auto& [keyword, read] : keywords) {
    const std::size_t length = std::char_traits<char>::length(keyword);
    if (text.compare(start, length, keyword) != 0 || start + length >= text.size() ||
        (text[start + length] != ' ' && text[start + length] != '\t')) {
      continue;
    }
    MtlTextureStatement statement{keyword, {}, text.size(), read};
    tinyobj::texture_option_t options{};
    if (tinyobj::ParseTextureNameAndOption(&statement.name, &options,
                                           text.c_str() + start + length + 1)) {
      statement.name_at = text.size() - statement.name.size();
    }
    return statement;
  }
  return std::nullopt;
}

}  // namespace shadelab
