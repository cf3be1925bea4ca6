// Chapter 12: physically based shading. A surface is a field of tiny mirrors (microfacets) whose
// spread is the roughness; Cook and Torrance 1982's BRDF counts the facets that reflect the light
// towards the eye (D), the share each reflects (F) and the facets the others hide (G). Each light
// is turned into the irradiance it gives a surface facing it, pi times the course's light unit
// (book/05_lambert.md), the sum is HDR, and a tone map brings it to the display.
#include <map>
#include <string>
#include <utility>

#include "04_ambient/light_uniforms.hpp"
#include "08_point_and_spot_lights/spot.hpp"
#include "material_maps.hpp"
#include "common/app/lesson.hpp"
#include "common/gpu/texture.hpp"

namespace {

// The texture units of chapter 11's samplers (11_textures_and_gamma/surface_maps.glsl).
constexpr int kAlbedoUnit = 0;
constexpr int kMaterialUnit = 1;  // u_specular_texture: the tiles' specular map, linear data
// The data maps of material_maps.glsl: an image file's red channel each, linear.
constexpr int kRoughnessUnit = 2;
constexpr int kMetallicUnit = 3;

class CookTorrance final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("brdf", {"cook_torrance", "blinn_phong"},
                       "cook_torrance: GGX D, Smith G, Schlick F and a Lambert diffuse; "
                       "blinn_phong: chapter 06's lobe at the same highlight size");
    options.add_choice("tone_map", {"reinhard", "clamp"},
                       "reinhard: colour / (1 + luminance); clamp: no tone map, values above 1 "
                       "clip");
    options.add_number("exposure", 1.0, 0.0, 64.0, "scales the radiance before the tone map");
  }

  // Materials are the chapter's, not the framework's: a view file's objects take these keys.
  void declare_object(shadelab::OptionSet& parameters) override {
    parameters.add_number("roughness", 0.5, 0.0, 1.0,
                          "microfacet spread: 0 a mirror (alpha clamped at 0.002), 1 fully matte");
    parameters.add_number("metallic", 0.0, 0.0, 1.0,
                          "0 a dielectric (F0 = 4%, a diffuse albedo), 1 a metal (F0 = albedo)");
    // Chapter 11's maps and the uv scale its vertex shader reads (material_maps.glsl).
    // Either may name an image file instead: the albedo is sRGB colour, the material map data.
    parameters.add_map("albedo_map", lesson::kMaterialAlbedoMaps, shadelab::MapRole::color,
                       "the albedo's texture (times color)");
    parameters.add_map("material_map", lesson::kMaterialMaps, shadelab::MapRole::data,
                       "roughness x (1 - s), metallic x s^2, s from the tiles' specular "
                       "map (or the red channel of a file)");
    // The PBR extension of .mtl files (map_Pr, map_Pm) and glTF 2.0 keep the two numbers in maps
    // of their own: an image file's red channel, linear data, times the object's number.
    parameters.add_map("roughness_map", lesson::kFileOnlyMaps, shadelab::MapRole::data,
                       "an image file: roughness x its red channel");
    parameters.add_map("metallic_map", lesson::kFileOnlyMaps, shadelab::MapRole::data,
                       "an image file: metallic x its red channel");
    parameters.add_number("uv_scale", 1.0, 0.0, 1e4, "how many times the textures repeat");
  }

  // Chapter 08's lights: range or classic attenuation, and the spot cone.
  void declare_light(shadelab::OptionSet& parameters) override {
    lesson::declare_spot_light(parameters);
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ =
        &shaders.program({"11_textures_and_gamma/textured.vert", "cook_torrance.frag", {}});
    objects_.load(scene);
    albedo_ = shadelab::Texture(
        shadelab::read_texture_image(shadelab::texture_path(lesson::kMaterialAlbedoFiles[1]), true),
        shadelab::ColorSpace::srgb);
    material_ = shadelab::Texture(
        shadelab::read_texture_image(shadelab::texture_path(lesson::kMaterialFiles[1]), true),
        shadelab::ColorSpace::linear);
    files_.clear();
    for (const shadelab::MapFile& file : shadelab::map_files(scene.view)) {
      files_.emplace(file, shadelab::map_texture(file));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();  // the setters below act on the program in use
    program_->set("u_brdf", frame.options.is("brdf", "blinn_phong") ? 1 : 0);
    program_->set("u_tone_map", frame.options.is("tone_map", "clamp") ? 1 : 0);
    program_->set("u_exposure", frame.options.number("exposure"));
    // Chapter 07's ATTENUATION_RANGE: a light with a range fades to 0 there, others classically.
    program_->set("u_attenuation_mode", 0);
    program_->set("u_albedo_texture", kAlbedoUnit);
    program_->set("u_specular_texture", kMaterialUnit);
    program_->set("u_roughness_texture", kRoughnessUnit);
    program_->set("u_metallic_texture", kMetallicUnit);
    lesson::set_lights(*program_, frame.scene.view.lights);
    // u_roughness and u_metallic per object, as declared; a view's own map files per object.
    objects_.draw_without_lights(*program_, frame, [&](std::size_t object) {
      const shadelab::Options& parameters = frame.scene.view.objects[object].parameters;
      const auto bind = [&](const char* map, const shadelab::Texture& builtin, int unit) {
        const shadelab::MapFile* file = parameters.map_file(map);
        (file != nullptr ? files_.at(*file) : builtin)
            .bind(unit, shadelab::TextureFilter::trilinear);
      };
      bind("albedo_map", albedo_, kAlbedoUnit);
      bind("material_map", material_, kMaterialUnit);
      // No built-in texture: without a file the shader does not sample the unit.
      for (const auto& [map, unit] :
           {std::pair("roughness_map", kRoughnessUnit), std::pair("metallic_map", kMetallicUnit)}) {
        if (const shadelab::MapFile* file = parameters.map_file(map)) {
          files_.at(*file).bind(unit, shadelab::TextureFilter::trilinear);
        }
      }
    });
  }

  std::string frame_note(const shadelab::Frame& frame) const override {
    return "brdf: " + frame.options.choice("brdf") + ", tone map: " +
           frame.options.choice("tone_map");
  }

 private:
  const shadelab::ShaderProgram* program_ = nullptr;
  lesson::LitObjects objects_;
  shadelab::Texture albedo_;
  shadelab::Texture material_;
  // The views' own image files, each uploaded once however many objects wear it.
  std::map<shadelab::MapFile, shadelab::Texture> files_;
};

}  // namespace

SHADELAB_LESSON(CookTorrance)
