// OBJ files with materials: the .mtl as files in the wild write it (texture paths with spaces
// and Windows' backslashes, a texture that is missing), and a view's OBJ object becoming one
// object per material with the chapter's own parameters (no GL context needed).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/core/error.hpp"
#include "common/core/image.hpp"
#include "common/scene/obj_loader.hpp"
#include "common/scene/view.hpp"

namespace {

namespace fs = std::filesystem;

// Two triangles, one per material, and the .mtl beside them; "Left" wears a photo in a folder
// with a space, named with backslashes; "Right" names a texture that is not there.
struct MaterialFolder {
  // One folder per process: CTest runs each test case as a process of its own, side by side,
  // and a folder they shared would be removed under another's feet.
  fs::path path =
      fs::temp_directory_path() / ("shadelab_obj_materials_test_" + std::to_string(::getpid()));
  MaterialFolder() {
    fs::create_directories(path / "sub dir");
    shadelab::write_png(shadelab::Image(4, 4, glm::vec4(0.5F)), path / "sub dir" / "my photo.png");
    std::ofstream(path / "quad.obj") << "mtllib quad.mtl\n"
                                        "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\n"
                                        "usemtl Left\nf 1/1/1 4/4/1 3/3/1\n"
                                        "usemtl Right\nf 1/1/1 3/3/1 2/2/1\n";
    std::ofstream(path / "quad.mtl") << "newmtl Left\nKd 1 0.5 0.25\nKs 0.5 0.5 0.5\nNs 40\n"
                                        "map_Kd .\\sub dir\\my photo.png\n\n"
                                        "newmtl Right\nKd 0.2 0.4 0.9\nmap_Kd missing.png\n"
                                        "Pr 0.3\nPm 1\n";
  }
  ~MaterialFolder() { fs::remove_all(path); }
  MaterialFolder(const MaterialFolder&) = delete;
  MaterialFolder& operator=(const MaterialFolder&) = delete;
};

shadelab::ViewSchema textured_schema() {
  shadelab::ViewSchema schema;
  schema.object.add_number("specular", 0.5, 0.0, 1.0, "");
  schema.object.add_number("shininess", 32.0, 0.0, 1e5, "");
  schema.object.add_number("roughness", 0.5, 0.0, 1.0, "");
  schema.object.add_map("albedo_map", {"none", "tiles"}, shadelab::MapRole::color, "");
  return schema;
}

}  // namespace

TEST_SUITE("framework") {
  TEST_CASE("an .mtl's materials: values, texture paths with spaces and backslashes, a missing one") {
    const MaterialFolder folder;
    std::vector<std::string> warnings;
    const std::vector<shadelab::ObjMaterial> materials =
        shadelab::load_obj_materials(folder.path / "quad.obj", warnings);
    REQUIRE(materials.size() == 2);
    CHECK(materials[0].name == "Left");
    CHECK(materials[0].diffuse == glm::vec3(1.0F, 0.5F, 0.25F));
    CHECK(materials[0].shininess == 40.0F);
    CHECK(materials[0].maps.at("map_Kd") == folder.path / "sub dir" / "my photo.png");
    CHECK_FALSE(materials[0].roughness.has_value());
    CHECK(materials[1].maps.at("map_Kd") == folder.path / "missing.png");
    CHECK(materials[1].roughness == 0.3F);
    CHECK(materials[1].metallic == 1.0F);
    CHECK(warnings.empty());  // a missing texture is a warning where a chapter would use it
    // Each material's faces alone.
    CHECK(shadelab::load_obj(folder.path / "quad.obj", "Left").triangle_count() == 1);
    CHECK(shadelab::load_obj(folder.path / "quad.obj").triangle_count() == 2);
  }

  TEST_CASE("an OBJ object is one object per material, on the chapter's parameters") {
    const MaterialFolder folder;
    const shadelab::View view = shadelab::parse_view(
        R"({"objects": [{"mesh": "quad.obj", "position": [1, 2, 3]},
                        {"mesh": "quad.obj", "material": "Right", "color": [0, 1, 0]}]})",
        folder.path / "view.json", textured_schema());
    REQUIRE(view.objects.size() == 3);
    const shadelab::ObjectSpec& left = view.objects[0];
    CHECK(left.material == "Left");
    CHECK(left.transform.position == glm::vec3(1, 2, 3));
    CHECK(view.objects[1].transform.position == glm::vec3(1, 2, 3));  // the model's transform
    CHECK(left.color == glm::vec3(1.0F, 0.5F, 0.25F));
    CHECK(left.parameters.number("specular") == 0.5F);
    CHECK(left.parameters.number("shininess") == 40.0F);
    REQUIRE(left.parameters.map_file("albedo_map") != nullptr);
    CHECK(left.parameters.map_file("albedo_map")->srgb);
    const shadelab::ObjectSpec& right = view.objects[1];
    CHECK(right.parameters.map_file("albedo_map") == nullptr);  // missing: the colour stays
    CHECK(right.color == glm::vec3(0.2F, 0.4F, 0.9F));
    CHECK(right.parameters.number("roughness") == doctest::Approx(0.3));
    CHECK(right.parameters.number("shininess") == 32.0F);  // black Ks: Ns means nothing
    // The view's own values win; "material" picks one.
    CHECK(view.objects[2].material == "Right");
    CHECK(view.objects[2].color == glm::vec3(0, 1, 0));
    REQUIRE(view.warnings.size() == 2);  // for each object that would wear it
    CHECK(view.warnings[0].find("material 'Right': map_Kd ") != std::string::npos);
    CHECK(view.warnings[0].find("missing.png not found; the material's colour is used") !=
          std::string::npos);
    // A chapter without maps has nothing to miss.
    shadelab::ViewSchema plain;
    CHECK(shadelab::parse_view(R"({"objects": [{"mesh": "quad.obj"}]})", folder.path / "v.json",
                               plain)
              .warnings.empty());
    CHECK_THROWS_AS(shadelab::parse_view(R"({"objects": [{"mesh": "quad.obj", "material": "X"}]})",
                                         folder.path / "view.json", textured_schema()),
                    shadelab::Error);
  }

  TEST_CASE("faces without a material, and a usemtl the .mtl lacks, are kept, warned of once") {
    const MaterialFolder folder;
    // Two faces before any usemtl, one of "Left", two of a name quad.mtl does not declare
    // (twice), one of "Right".
    std::ofstream(folder.path / "mixed.obj") << "mtllib quad.mtl\n"
                                                "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                                                "f 1 4 3\nf 1 3 2\n"
                                                "usemtl Left\nf 1 4 3\n"
                                                "usemtl Nowhere\nf 1 3 2\n"
                                                "usemtl Right\nf 1 3 2\n"
                                                "usemtl Nowhere\nf 1 4 3\n";
    std::vector<std::string> warnings;
    const std::vector<shadelab::ObjMaterial> materials =
        shadelab::load_obj_materials(folder.path / "mixed.obj", warnings);
    REQUIRE(materials.size() == 3);
    CHECK(materials[0].name == shadelab::kFacesWithoutMaterial);
    CHECK_FALSE(materials[0].given);
    CHECK(materials[1].name == "Left");
    CHECK(materials[2].name == "Right");
    REQUIRE(warnings.size() == 1);  // once, though two usemtl lines name it
    CHECK(warnings[0].find("usemtl Nowhere names no material") != std::string::npos);
    const fs::path obj = folder.path / "mixed.obj";
    CHECK(shadelab::load_obj(obj, shadelab::kFacesWithoutMaterial).triangle_count() == 4);
    CHECK(shadelab::load_obj(obj, "Left").triangle_count() == 1);
    CHECK(shadelab::load_obj(obj, "Right").triangle_count() == 1);
    // In a view: an object with the view's colour and the chapter's defaults, beside the two.
    const shadelab::View view = shadelab::parse_view(
        R"({"objects": [{"mesh": "mixed.obj", "color": [0.1, 0.2, 0.3]}]})",
        folder.path / "view.json", textured_schema());
    REQUIRE(view.objects.size() == 3);
    CHECK(view.objects[0].material == shadelab::kFacesWithoutMaterial);
    CHECK(view.objects[0].color == glm::vec3(0.1F, 0.2F, 0.3F));
    CHECK(view.objects[0].parameters.number("shininess") == 32.0F);
    CHECK(view.objects[0].parameters.map_file("albedo_map") == nullptr);
    // What view_to_json writes back picks those faces again.
    const shadelab::View picked = shadelab::parse_view(
        R"json({"objects": [{"mesh": "mixed.obj", "material": "(no material)"}]})json",
        folder.path / "view.json", textured_schema());
    REQUIRE(picked.objects.size() == 1);
    CHECK(picked.objects[0].material == shadelab::kFacesWithoutMaterial);
    // A file whose faces all use no material stays one object.
    std::ofstream(folder.path / "bare.obj") << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                               "f 1 2 3\n";
    warnings.clear();
    CHECK(shadelab::load_obj_materials(folder.path / "bare.obj", warnings).empty());
  }

  TEST_CASE("an .mtl's texture lines as tinyobjloader reads them") {
    const auto statement =
        shadelab::mtl_texture_statement("  map_Kd -s 2 2 1 -o 0 0 0 .\\my photo.png \r");
    REQUIRE(statement.has_value());
    CHECK(statement->keyword == "map_Kd");
    CHECK(statement->read);
    // LoadMtl trims blanks before the line's end, so the blank before \r stays in the name.
    CHECK(statement->name == ".\\my photo.png ");
    CHECK(statement->name_at == std::string("  map_Kd -s 2 2 1 -o 0 0 0 ").size());
    CHECK(shadelab::mtl_texture_name(statement->name) == fs::path("./my photo.png"));
    const auto unused = shadelab::mtl_texture_statement("map_Ka\tambient.png");
    REQUIRE(unused.has_value());
    CHECK_FALSE(unused->read);
    CHECK(unused->name == "ambient.png");
    CHECK(shadelab::mtl_texture_statement("map_Pr rough.png")->read);
    CHECK(shadelab::mtl_texture_statement("bump -bm 0.5 b.png")->name == "b.png");
    CHECK_FALSE(shadelab::mtl_texture_statement("Kd 1 1 1").has_value());
    CHECK_FALSE(shadelab::mtl_texture_statement("map_Kdx a.png").has_value());
    CHECK_FALSE(shadelab::mtl_texture_statement("newmtl map_Kd a.png").has_value());
    CHECK(shadelab::mtl_texture_statement("map_Kd -clamp on")->name.empty());
  }

  TEST_CASE("the PBR extension's map_Pr and map_Pm reach chapter 12's data maps; norm is kept") {
    const MaterialFolder folder;
    shadelab::write_png(shadelab::Image(2, 2, glm::vec4(0.5F)), folder.path / "rough.png");
    shadelab::write_png(shadelab::Image(2, 2, glm::vec4(0.5F)), folder.path / "metal.png");
    shadelab::write_png(shadelab::Image(2, 2, glm::vec4(0.5F)), folder.path / "normal.png");
    std::ofstream(folder.path / "pbr.obj") << "mtllib pbr.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                              "usemtl Metal\nf 1 2 3\n";
    std::ofstream(folder.path / "pbr.mtl") << "newmtl Metal\nKd 1 1 1\nPr 0.4\nmap_Pr rough.png\n"
                                              "map_Pm metal.png\nmap_Bump -bm 2 normal.png\n";
    std::vector<std::string> warnings;
    const auto materials = shadelab::load_obj_materials(folder.path / "pbr.obj", warnings);
    REQUIRE(materials.size() == 1);
    CHECK(materials[0].maps.at("norm") == folder.path / "normal.png");  // for chapter 13
    shadelab::ViewSchema schema;  // chapter 12's material parameters
    schema.object.add_number("roughness", 0.5, 0.0, 1.0, "");
    schema.object.add_number("metallic", 0.0, 0.0, 1.0, "");
    schema.object.add_map("roughness_map", {"none"}, shadelab::MapRole::data, "");
    schema.object.add_map("metallic_map", {"none"}, shadelab::MapRole::data, "");
    const shadelab::View view = shadelab::parse_view(R"({"objects": [{"mesh": "pbr.obj"}]})",
                                                     folder.path / "view.json", schema);
    REQUIRE(view.objects.size() == 1);
    const shadelab::Options& parameters = view.objects[0].parameters;
    REQUIRE(parameters.map_file("roughness_map") != nullptr);
    CHECK_FALSE(parameters.map_file("roughness_map")->srgb);  // data: decoded linear
    CHECK(parameters.map_file("roughness_map")->path == folder.path / "rough.png");
    REQUIRE(parameters.map_file("metallic_map") != nullptr);
    CHECK_FALSE(parameters.map_file("metallic_map")->srgb);
    // The map is the value; the chapter's number is its factor.
    CHECK(parameters.number("roughness") == 1.0F);
    CHECK(parameters.number("metallic") == 1.0F);
    CHECK(view.warnings.empty());
  }
}
