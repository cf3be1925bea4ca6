#include "common/scene/view.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/scene/obj_loader.hpp"
#include "common/scene/primitives.hpp"

namespace shadelab {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// Generous bounds that keep every value finite and far from float overflow in the shaders.
constexpr double kMaxCoordinate = 1e7;

std::string type_name(const Json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "true/false";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return "null";
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Reads one JSON object, remembering which keys were read, so that finish() can reject the rest.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string path, const fs::path& file)
      : object_(object), path_(std::move(path)), file_(file) {
    if (!object_.is_object()) fail(path_, "expected an object, got " + type_name(object_));
  }

  [[nodiscard]] bool has(const std::string& key) const { return object_.contains(key); }
  [[nodiscard]] const fs::path& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key_path, const std::string& message) const {
    throw Error(file_.string() + ": " + (key_path.empty() ? "top level" : key_path) + ": " +
                message);
  }

  [[nodiscard]] std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  const Json* get(const std::string& key) {
    read_.insert(key);
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  double number(const std::string& key, double fallback, double low, double high) {
    const Json* value = get(key);
    if (value == nullptr) return fallback;
    return check_number(*value, key_path(key), low, high);
  }

  double check_number(const Json& value, const std::string& where, double low, double high) const {
    if (!value.is_number()) fail(where, "expected a number, got " + type_name(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, "must be a finite number");
    if (x < low || x > high) {
      fail(where, "must be between " + format_number(low) + " and " + format_number(high) +
                      ", got " + format_number(x));
    }
    return x;
  }

  glm::vec3 vec3(const std::string& key, glm::vec3 fallback, double low, double high) {
    const Json* value = get(key);
    if (value == nullptr) return fallback;
    return check_vec3(*value, key_path(key), low, high);
  }

  glm::vec3 check_vec3(const Json& value, const std::string& where, double low, double high) const {
    if (!value.is_array() || value.size() != 3) {
      fail(where, "expected an array of 3 numbers, got " + type_name(value));
    }
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      v[i] = static_cast<float>(check_number(value[static_cast<std::size_t>(i)],
                                             where + "[" + std::to_string(i) + "]", low, high));
    }
    return v;
  }

  glm::vec3 direction(const std::string& key, glm::vec3 fallback) {
    const glm::vec3 v = vec3(key, fallback, -kMaxCoordinate, kMaxCoordinate);
    if (!(glm::length(v) > 1e-6F)) fail(key_path(key), "a direction must not be zero");
    return glm::normalize(v);
  }

  std::string string(const std::string& key, const std::string& fallback) {
    const Json* value = get(key);
    if (value == nullptr) return fallback;
    if (!value->is_string()) {
      fail(key_path(key), "expected a string, got " + type_name(*value));
    }
    return value->get<std::string>();
  }

  const Json& array(const std::string& key) {
    static const Json empty = Json::array();
    const Json* value = get(key);
    if (value == nullptr) return empty;
    if (!value->is_array()) fail(key_path(key), "expected an array, got " + type_name(*value));
    return *value;
  }

  // Rejects every key that was never read, listing the ones that are allowed here.
  void finish() const {
    for (const auto& [key, unused] : object_.items()) {
      if (read_.count(key) != 0) continue;
      std::string allowed;
      for (const std::string& known : read_) allowed += (allowed.empty() ? "" : ", ") + known;
      fail(key_path(key), "unknown key (allowed here: " + allowed + ")");
    }
  }

 private:
  const Json& object_;
  std::string path_;
  const fs::path& file_;
  std::set<std::string> read_;
};

Camera read_camera(ObjectReader& reader) {
  Camera camera;
  camera.position = reader.vec3("position", camera.position, -kMaxCoordinate, kMaxCoordinate);
  camera.target = reader.vec3("target", camera.target, -kMaxCoordinate, kMaxCoordinate);
  camera.up = reader.direction("up", camera.up);
  camera.fov_y_degrees = static_cast<float>(reader.number("fov_y", 45.0, 1.0, 170.0));
  camera.near_plane = static_cast<float>(reader.number("near", 0.1, 1e-6, kMaxCoordinate));
  camera.far_plane = static_cast<float>(reader.number("far", 100.0, 1e-6, kMaxCoordinate));
  if (const Json* fit = reader.get("fit"); fit != nullptr) {
    if (!fit->is_boolean()) {
      reader.fail(reader.key_path("fit"), "expected true or false, got " + type_name(*fit));
    }
    camera.fit = fit->get<bool>();
  }
  reader.finish();
  const glm::vec3 forward = camera.target - camera.position;
  if (!(glm::length(forward) > 1e-6F)) {
    reader.fail(reader.key_path("target"), "the camera's target must differ from its position");
  }
  if (glm::length(glm::cross(glm::normalize(forward), camera.up)) < 1e-4F) {
    reader.fail(reader.key_path("up"), "must not be parallel to the viewing direction");
  }
  if (!(camera.far_plane > camera.near_plane)) {
    reader.fail(reader.key_path("far"), "must be greater than camera.near");
  }
  return camera;
}

// The file types stb_image decodes that a map may name (lower case; compared without case).
constexpr std::array<std::string_view, 5> kImageExtensions = {".png", ".jpg", ".jpeg", ".tga",
                                                               ".bmp"};
constexpr std::string_view kImageExtensionsText = "PNG, JPEG, TGA or BMP";

bool is_builtin(const OptionSpec& spec, const Json& value) {
  return std::find(spec.choices.begin(), spec.choices.end(), value.get<std::string>()) !=
         spec.choices.end();
}

// A map's image file: "wood.jpg", or {"file": "wood.jpg", "encoding": "linear"} for a file
// stored otherwise than its role says (a roughness map saved as sRGB, a linear albedo). The
// file must exist when the view is read, so that a typo is reported with its key, not later
// as a black object.
MapFile read_map_file(const ObjectReader& reader, const OptionSpec& spec, const Json& value,
                      const std::string& where, const std::string& allowed) {
  MapFile map;
  map.srgb = spec.map_role == MapRole::color;
  std::string name;
  if (value.is_object()) {
    ObjectReader object(value, where, reader.file());
    name = object.string("file", "");
    if (name.empty()) object.fail(where + ".file", "a map given as an object needs a \"file\"");
    const std::string encoding = object.string("encoding", map.srgb ? "srgb" : "linear");
    if (encoding != "srgb" && encoding != "linear") {
      object.fail(where + ".encoding", "expected srgb or linear, got \"" + encoding + "\"");
    }
    map.srgb = encoding == "srgb";
    object.finish();
  } else {
    name = value.get<std::string>();
  }
  if (!is_image_file_name(name)) {
    reader.fail(where, "expected one of:" + allowed + "; got \"" + name + "\"");
  }
  map.path = fs::path(name).is_absolute() ? fs::path(name) : reader.file().parent_path() / name;
  std::error_code status;
  if (!fs::is_regular_file(map.path, status)) {
    reader.fail(where, "no image file " + map.path.string() +
                           " (a map's path is relative to the view file's folder)");
  }
  return map;
}

OptionValue read_option_value(const ObjectReader& reader, const OptionSpec& spec, const Json& value,
                              const std::string& where) {
  switch (spec.kind) {
    case OptionSpec::Kind::flag:
      if (!value.is_boolean())
        reader.fail(where, "expected true or false, got " + type_name(value));
      return value.get<bool>();
    case OptionSpec::Kind::number:
      return reader.check_number(value, where, spec.minimum, spec.maximum);
    case OptionSpec::Kind::color:
      return reader.check_vec3(value, where, 0.0, 1.0);
    case OptionSpec::Kind::choice: {
      std::string allowed;
      for (const std::string& choice : spec.choices) allowed += " " + choice;
      if (spec.map_role != MapRole::none) {
        allowed += ", or an image file (" + std::string(kImageExtensionsText) +
                   ") relative to the view";
        if (value.is_object() || (value.is_string() && !is_builtin(spec, value))) {
          return read_map_file(reader, spec, value, where, allowed);
        }
      }
      if (!value.is_string()) {
        reader.fail(where, "expected one of:" + allowed + "; got " + type_name(value));
      }
      const auto text = value.get<std::string>();
      if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
        reader.fail(where, "expected one of:" + allowed + "; got \"" + text + "\"");
      }
      return text;
    }
  }
  return {};
}

// The chapter's parameters of one object or light: each declared name the JSON object holds.
// What is left over is reported by finish() with the declared names among the allowed keys.
// `kind` is the light's type, for a parameter that only some types of light take.
Options read_parameters(ObjectReader& reader, const OptionSet& declared,
                        const std::string& kind = {}) {
  Options parameters(declared);
  for (const OptionSpec& spec : declared.specs()) {
    const auto& only = spec.only_for;
    if (!only.empty() && std::find(only.begin(), only.end(), kind) == only.end()) continue;
    if (const Json* value = reader.get(spec.name); value != nullptr) {
      parameters[spec.name] = read_option_value(reader, spec, *value, reader.key_path(spec.name));
    }
  }
  return parameters;
}

// An OBJ material's values on the chapter's own parameters, each where the chapter declares a
// parameter of that name and kind (a chapter uses what it teaches) and the view gives none:
// Kd the colour, Ks's mean the specular strength, Ns the shininess (only with a non-black Ks:
// Ns is meaningless without a highlight), Ke the emission, d an opacity, the PBR extension's Pr
// and Pm the roughness and metallic, and the maps their maps. A texture that is missing or not
// an image file stb_image reads is a warning, and the material's colour stays.
void apply_material(const ObjMaterial& material, const ObjectReader& reader, ObjectSpec& object,
                    std::vector<std::string>& warnings) {
  if (!reader.has("color")) object.color = glm::clamp(material.diffuse, 0.0F, 1.0F);
  Options& parameters = object.parameters;
  const auto declared = [&](const char* name, OptionSpec::Kind kind) {
    const OptionSpec* spec = parameters.spec(name);
    return spec != nullptr && spec->kind == kind && !reader.has(name) ? spec : nullptr;
  };
  const auto number = [&](const char* name, double value) {
    if (const OptionSpec* spec = declared(name, OptionSpec::Kind::number)) {
      parameters[name] = std::clamp(value, spec->minimum, spec->maximum);
    }
  };
  const auto color = [&](const char* name, glm::vec3 value) {
    if (declared(name, OptionSpec::Kind::color) != nullptr) {
      parameters[name] = glm::clamp(value, 0.0F, 1.0F);
    }
  };
  const auto map = [&](const char* name, const char* keyword) {
    const OptionSpec* spec = declared(name, OptionSpec::Kind::choice);
    const auto found = material.maps.find(keyword);
    if (spec == nullptr || spec->map_role == MapRole::none || found == material.maps.end()) {
      return false;
    }
    const std::string where = object.obj_path.string() + ": material '" + material.name +
                              "': " + keyword + " " + found->second.string();
    std::error_code status;
    if (!fs::is_regular_file(found->second, status)) {
      warnings.push_back(where + " not found; the material's colour is used instead");
      return false;
    }
    if (!is_image_file_name(found->second.string())) {
      warnings.push_back(where + " is not a PNG, JPEG, TGA or BMP file; the material's colour " +
                         "is used instead");
      return false;
    }
    parameters[name] = MapFile{found->second, spec->map_role == MapRole::color};
    return true;
  };
  const glm::vec3 ks = material.specular;
  number("specular", static_cast<double>(ks.r + ks.g + ks.b) / 3.0);
  if (ks != glm::vec3(0.0F)) number("shininess", static_cast<double>(material.shininess));
  color("emission", material.emission);
  number("opacity", static_cast<double>(material.opacity));
  if (material.roughness) number("roughness", static_cast<double>(*material.roughness));
  if (material.metallic) number("metallic", static_cast<double>(*material.metallic));
  map("albedo_map", "map_Kd");
  map("specular_map", "map_Ks");
  map("emissive_map", "map_Ke");
  // Kept on the material for chapter 13's normal map; no chapter declares one yet.
  map("normal_map", "norm");
  // In the PBR extension a map_Pr or map_Pm is the value itself, where Pr and Pm are the value
  // without a map; the chapter's number is the map's factor, so it is 1.
  if (map("roughness_map", "map_Pr")) number("roughness", 1.0);
  if (map("metallic_map", "map_Pm")) number("metallic", 1.0);
}

ObjectSpec read_object(ObjectReader& reader, const fs::path& file, const OptionSet& declared) {
  ObjectSpec object;
  object.mesh = reader.string("mesh", object.mesh);
  if (!is_primitive(object.mesh)) {
    if (fs::path(object.mesh).extension() != ".obj") {
      reader.fail(reader.key_path("mesh"),
                  "must be sphere, cube, plane, torus or a .obj file, "
                  "got \"" +
                      object.mesh + "\"");
    }
    object.obj_path = fs::path(object.mesh).is_absolute() ? fs::path(object.mesh)
                                                          : file.parent_path() / object.mesh;
  }
  if (reader.has("segments") && (!is_primitive(object.mesh) || object.mesh == "cube")) {
    reader.fail(reader.key_path("segments"), "only sphere, plane and torus have segments");
  }
  object.segments = is_primitive(object.mesh) ? default_segments(object.mesh) : 0;
  if (const Json* segments = reader.get("segments"); segments != nullptr) {
    const double count =
        reader.check_number(*segments, reader.key_path("segments"), kMinSegments, kMaxSegments);
    if (std::floor(count) != count) {
      reader.fail(reader.key_path("segments"), "must be a whole number");
    }
    object.segments = static_cast<int>(count);
  }
  Transform& t = object.transform;
  t.position = reader.vec3("position", t.position, -kMaxCoordinate, kMaxCoordinate);
  t.rotation_degrees = reader.vec3("rotation", t.rotation_degrees, -36000.0, 36000.0);
  if (const Json* scale = reader.get("scale"); scale != nullptr) {
    if (scale->is_number()) {
      t.scale = glm::vec3(static_cast<float>(
          reader.check_number(*scale, reader.key_path("scale"), -kMaxCoordinate, kMaxCoordinate)));
    } else {
      t.scale =
          reader.check_vec3(*scale, reader.key_path("scale"), -kMaxCoordinate, kMaxCoordinate);
    }
  }
  object.color = reader.vec3("color", object.color, 0.0, 1.0);
  object.parameters = read_parameters(reader, declared);
  if (!object.obj_path.empty()) object.material = reader.string("material", "");
  reader.finish();
  return object;
}

// An OBJ object becomes one object per material of its .mtl, sharing its transform, each with
// the material's values where the view sets none; "material" picks one of them. Anything else
// is the object as the view gives it. A file that cannot be read is left for load_scene to
// report, as before materials.
std::vector<ObjectSpec> expand_materials(const ObjectSpec& object, const ObjectReader& reader,
                                         std::vector<std::string>& warnings) {
  std::error_code status;
  if (object.obj_path.empty() || !fs::is_regular_file(object.obj_path, status)) return {object};
  std::vector<ObjMaterial> materials;
  try {
    materials = load_obj_materials(object.obj_path, warnings);
  } catch (const Error&) {
    return {object};
  }
  std::vector<ObjectSpec> objects;
  for (const ObjMaterial& material : materials) {
    if (!object.material.empty() && material.name != object.material) continue;
    ObjectSpec part = object;
    part.material = material.name;
    // The faces without a material wear the view's values and the chapter's defaults.
    if (material.given) apply_material(material, reader, part, warnings);
    objects.push_back(std::move(part));
  }
  if (!object.material.empty() && objects.empty()) {
    reader.fail(reader.key_path("material"), "the file's faces use no material '" +
                                                 object.material + "'");
  }
  if (objects.empty()) objects.push_back(object);
  return objects;
}

LightSpec read_light(ObjectReader& reader, const OptionSet& declared) {
  LightSpec light;
  const std::string type = reader.string("type", "");
  if (type == "directional") {
    light.type = LightType::directional;
  } else if (type == "point") {
    light.type = LightType::point;
  } else if (type == "spot") {
    light.type = LightType::spot;
  } else {
    reader.fail(reader.key_path("type"),
                type.empty() ? "every light needs a type"
                             : "must be directional, point or spot, got \"" + type + "\"");
  }
  // Only the keys that mean something for this type are read; finish() rejects the others,
  // so "position" on a directional light is reported instead of silently ignored.
  light.color = reader.vec3("color", light.color, 0.0, 1.0);
  light.intensity = static_cast<float>(reader.number("intensity", 1.0, 0.0, 1000.0));
  if (light.type != LightType::point) light.direction = reader.direction("direction", {0, -1, 0});
  if (light.type != LightType::directional) {
    light.position = reader.vec3("position", light.position, -kMaxCoordinate, kMaxCoordinate);
  }
  light.parameters = read_parameters(reader, declared, type);
  reader.finish();
  return light;
}

void read_options(const Json& json, const fs::path& file, const OptionSet& set, View& view) {
  ObjectReader reader(json, "options", file);
  for (const auto& [name, value] : json.items()) {
    const OptionSpec* spec = set.find(name);
    const std::string where = "options." + name;
    if (spec == nullptr) {
      std::string allowed;
      for (const OptionSpec& known : set.specs()) allowed += " " + known.name;
      reader.fail(where, "this chapter has no such option (it has:" +
                             (allowed.empty() ? std::string(" none") : allowed) + ")");
    }
    if (value.is_array()) {
      // Two values: a side-by-side comparison, first value on the left.
      if (value.size() != 2) reader.fail(where, "a comparison needs exactly two values");
      if (view.split) reader.fail(where, "only one option may be compared side by side");
      view.split = Split{name, read_option_value(reader, *spec, value[0], where + "[0]"),
                         read_option_value(reader, *spec, value[1], where + "[1]")};
      view.options[name] = view.split->left;
    } else {
      view.options[name] = read_option_value(reader, *spec, value, where);
    }
  }
}

}  // namespace

View parse_view(const std::string& text, const fs::path& file, const ViewSchema& schema) {
  Json json;
  try {
    json = parse_json(text);
  } catch (const Json::parse_error& error) {
    // Turn the byte offset into line:column, which is what an editor can jump to.
    const std::size_t byte = std::min<std::size_t>(error.byte, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i + 1 < byte; ++i) {
      column = text[i] == '\n' ? 1U : column + 1U;
      line += text[i] == '\n' ? 1U : 0U;
    }
    throw Error(file.string() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                ": invalid JSON (" + error.what() + ")");
  } catch (const Json::exception& error) {  // e.g. a number too large for a double
    throw Error(file.string() + ": invalid JSON (" + error.what() + ")");
  }

  View view;
  view.file = file;
  view.options = Options(schema.options);
  ObjectReader top(json, "", file);
  top.string("description", "");  // free text for people; not rendered
  if (const Json* camera = top.get("camera"); camera != nullptr) {
    ObjectReader reader(*camera, "camera", file);
    view.camera = read_camera(reader);
  }
  view.background = top.vec3("background", view.background, 0.0, 1.0);
  view.ambient = top.vec3("ambient", view.ambient, 0.0, 1.0);
  const Json& objects = top.array("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    ObjectReader reader(objects[i], "objects[" + std::to_string(i) + "]", file);
    for (ObjectSpec& part : expand_materials(read_object(reader, file, schema.object), reader,
                                             view.warnings)) {
      view.objects.push_back(std::move(part));
    }
  }
  const Json& lights = top.array("lights");
  for (std::size_t i = 0; i < lights.size(); ++i) {
    ObjectReader reader(lights[i], "lights[" + std::to_string(i) + "]", file);
    view.lights.push_back(read_light(reader, schema.light));
  }
  if (const Json* options = top.get("options"); options != nullptr) {
    read_options(*options, file, schema.options, view);
  }
  top.finish();
  return view;
}

View with_model(View view, const fs::path& file, const ViewSchema& schema) {
  if (file.extension() != ".obj") {
    throw Error(file.string() + ": a model must be an OBJ file (.obj)");
  }
  nlohmann::json json;
  json["objects"] = {{{"mesh", fs::absolute(file).string()}}};
  const View model = parse_view(json_text(json), fs::absolute(file), schema);
  view.objects = model.objects;
  view.warnings.insert(view.warnings.end(), model.warnings.begin(), model.warnings.end());
  view.camera.fit = true;
  return view;
}

bool is_image_file_name(const std::string& name) {
  std::string extension = fs::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(kImageExtensions.begin(), kImageExtensions.end(), extension) !=
         kImageExtensions.end();
}

std::vector<MapFile> map_files(const View& view) {
  std::vector<MapFile> files;
  for (const ObjectSpec& object : view.objects) {
    for (const auto& [name, value] : object.parameters.values()) {
      const auto* file = std::get_if<MapFile>(&value);
      if (file != nullptr && std::find(files.begin(), files.end(), *file) == files.end()) {
        files.push_back(*file);
      }
    }
  }
  return files;
}

View load_view(const fs::path& file, const ViewSchema& schema) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open the view file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_view(text.str(), file, schema);
}

}  // namespace shadelab

namespace shadelab {
namespace {

nlohmann::json to_json(const glm::vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json to_json(const OptionValue& value) {
  if (const auto* map = std::get_if<MapFile>(&value)) {
    return {{"file", map->path.string()}, {"encoding", map->srgb ? "srgb" : "linear"}};
  }
  if (const auto* color = std::get_if<glm::vec3>(&value)) return to_json(*color);
  if (const auto* flag = std::get_if<bool>(&value)) return *flag;
  if (const auto* number = std::get_if<double>(&value)) return *number;
  return std::get<std::string>(value);
}

}  // namespace

std::string view_to_json(const View& view) {
  using OrderedJson = nlohmann::ordered_json;  // the keys in the order they are written
  OrderedJson json;
  const Camera& camera = view.camera;
  json["camera"] = {{"position", to_json(camera.position)}, {"target", to_json(camera.target)},
                    {"up", to_json(camera.up)}, {"fov_y", camera.fov_y_degrees},
                    {"near", camera.near_plane}, {"far", camera.far_plane}};
  json["background"] = to_json(view.background);
  json["ambient"] = to_json(view.ambient);
  json["objects"] = OrderedJson::array();
  for (const ObjectSpec& object : view.objects) {
    OrderedJson item = {{"mesh", object.obj_path.empty() ? object.mesh : object.obj_path.string()},
                 {"position", to_json(object.transform.position)},
                 {"rotation", to_json(object.transform.rotation_degrees)},
                 {"scale", to_json(object.transform.scale)},
                 {"color", to_json(object.color)}};
    if (!object.material.empty()) item["material"] = object.material;
    for (const auto& [name, value] : object.parameters.values()) item[name] = to_json(value);
    if (object.obj_path.empty() && object.mesh != "cube") item["segments"] = object.segments;
    json["objects"].push_back(item);
  }
  json["lights"] = OrderedJson::array();
  static const char* const kTypes[] = {"directional", "point", "spot"};
  for (const LightSpec& light : view.lights) {
    OrderedJson item = {{"type", kTypes[static_cast<int>(light.type)]},
                 {"color", to_json(light.color)},
                 {"intensity", light.intensity}};
    if (light.type != LightType::point) item["direction"] = to_json(light.direction);
    if (light.type != LightType::directional) {
      item["position"] = to_json(light.position);
    }
    for (const auto& [name, value] : light.parameters.values()) {
      // A parameter only some types take has its default on the others; the file leaves it out.
      const OptionSpec* spec = light.parameters.spec(name);
      const std::string type = kTypes[static_cast<int>(light.type)];
      if (spec != nullptr && !spec->only_for.empty() &&
          std::find(spec->only_for.begin(), spec->only_for.end(), type) == spec->only_for.end()) {
        continue;
      }
      item[name] = to_json(value);
    }
    json["lights"].push_back(item);
  }
  json["options"] = OrderedJson::object();
  for (const auto& [name, value] : view.options.values()) json["options"][name] = to_json(value);
  if (view.split) {
    json["options"][view.split->option] = {to_json(view.split->left), to_json(view.split->right)};
  }
  return json_text(json) + "\n";
}

}  // namespace shadelab
