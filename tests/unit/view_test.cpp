// View files: what they accept, and how they say no.
#include "common/scene/view.hpp"

#include <doctest/doctest.h>

#include <string>

#include "common/core/error.hpp"

using shadelab::parse_view;
using shadelab::ViewSchema;

namespace {

// What a chapter could declare: options, and parameters for its objects and lights.
ViewSchema chapter_options() {
  ViewSchema schema;
  schema.options.add_choice("normals", {"smooth", "flat"}, "");
  schema.options.add_flag("wireframe", false, "");
  schema.options.add_number("exponent", 4.0, 1.0, 16.0, "");
  schema.object.add_number("shininess", 32.0, 0.0, 1e5, "");
  schema.object.add_color("emission", glm::vec3(0.0F), "");
  schema.object.add_choice("albedo_map", {"none", "checker"}, "");
  schema.light.add_optional_number("range", 0.0, 1e7, "");
  schema.light.only_for({"point", "spot"});
  schema.light.add_number("linear", 0.0, 0.0, 1e6, "");
  schema.light.only_for({"point", "spot"});
  schema.light.add_number("spot_falloff", 8.0, 0.0, 1e5, "");
  schema.light.only_for({"spot"});
  return schema;
}

std::string error_of(const std::string& json) {
  try {
    parse_view(json, "test.json", chapter_options());
  } catch (const shadelab::Error& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_SUITE("framework") {
  TEST_CASE("an empty view is valid and uses the documented defaults") {
    const shadelab::View view = parse_view("{}", "test.json", chapter_options());
    CHECK(view.objects.empty());
    CHECK(view.lights.empty());
    CHECK(view.camera.fov_y_degrees == 45.0F);
    CHECK(view.options.is("normals", "smooth"));
    CHECK_FALSE(view.split.has_value());
  }

  TEST_CASE("every documented key is read") {
    const shadelab::View view = parse_view(R"({
      "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "up": [0, 2, 0], "fov_y": 60},
      "background": [0.1, 0.2, 0.3], "ambient": [0.05, 0.05, 0.05],
      "objects": [{"mesh": "cube", "position": [1, 0, 0], "rotation": [0, 90, 0],
                   "scale": [1, 2, 3], "color": [1, 0, 0], "shininess": 64}],
      "lights": [{"type": "spot", "color": [1, 1, 0], "intensity": 2, "direction": [0, 0, -2],
                  "position": [0, 3, 0], "range": 10, "spot_falloff": 20}],
      "options": {"normals": "flat", "wireframe": true, "exponent": 8}
    })",
                                           "views/test.json", chapter_options());
    CHECK(view.camera.position == glm::vec3(1, 2, 3));
    CHECK(view.camera.up == glm::vec3(0, 1, 0));  // directions are normalised
    CHECK(view.objects.at(0).transform.scale == glm::vec3(1, 2, 3));
    CHECK(view.objects.at(0).parameters.number("shininess") == 64.0F);
    CHECK(view.lights.at(0).type == shadelab::LightType::spot);
    CHECK(view.lights.at(0).direction == glm::vec3(0, 0, -1));
    CHECK(view.lights.at(0).parameters.number("range") == 10.0F);
    CHECK(view.lights.at(0).parameters.number("spot_falloff") == 20.0F);
    CHECK(view.options.flag("wireframe"));
    CHECK(view.options.number("exponent") == 8.0F);
  }

  TEST_CASE("a uniform scale may be one number; OBJ paths resolve against the view's folder") {
    const shadelab::View view =
        parse_view(R"({"objects": [{"mesh": "cube", "scale": 2}, {"mesh": "meshes/a.obj"}]})",
                   "/data/views/v.json", chapter_options());
    CHECK(view.objects[0].transform.scale == glm::vec3(2.0F));
    CHECK(view.objects[1].obj_path == "/data/views/meshes/a.obj");
  }

  TEST_CASE("two values for an option ask for a side-by-side comparison") {
    const shadelab::View view =
        parse_view(R"({"options": {"normals": ["flat", "smooth"]}})", "t.json", chapter_options());
    REQUIRE(view.split.has_value());
    CHECK(view.split->option == "normals");
    CHECK(std::get<std::string>(view.split->left) == "flat");
    CHECK(std::get<std::string>(view.split->right) == "smooth");
  }

  TEST_CASE("mistakes are reported with the file and the key") {
    CHECK(error_of(R"({"objects": [{"mesh": "sphere", "colour": [1, 0, 0]}]})") ==
          "test.json: objects[0].colour: unknown key (allowed here: albedo_map, color, emission, "
          "mesh, position, rotation, scale, segments, shininess)");
    CHECK(error_of(R"({"camera": {"fov_y": "wide"}})") ==
          "test.json: camera.fov_y: expected a number, got a string");
    CHECK(error_of(R"({"ambient": [0.1, 0.2]})") ==
          "test.json: ambient: expected an array of 3 numbers, got an array");
    CHECK(error_of(R"({"objects": [{"color": [0, 2, 0]}]})") ==
          "test.json: objects[0].color[1]: must be between 0 and 1, got 2");
    CHECK(error_of(R"({"objects": [{"mesh": "teapot"}]})").find("objects[0].mesh: must be") !=
          std::string::npos);
    CHECK(error_of(R"({"objects": [{"mesh": "cube", "segments": 8}]})") ==
          "test.json: objects[0].segments: only sphere, plane and torus have segments");
    CHECK(error_of(R"({"objects": [{"segments": 8.5}]})") ==
          "test.json: objects[0].segments: must be a whole number");
    CHECK(error_of(R"({"lights": [{"color": [1, 1, 1]}]})") ==
          "test.json: lights[0].type: every light needs a type");
    CHECK(error_of(R"({"lights": [{"type": "directional", "position": [0, 1, 0]}]})")
              .find("lights[0].position: unknown key") != std::string::npos);
    CHECK(error_of(R"({"lights": [{"type": "point", "direction": [0, 1, 0]}]})")
              .find("lights[0].direction: unknown key") != std::string::npos);
    CHECK(error_of(R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}]})") ==
          "test.json: lights[0].direction: a direction must not be zero");
    CHECK(error_of(R"({"camera": {"position": [0, 0, 0]}})") ==
          "test.json: camera.target: the camera's target must differ from its position");
    CHECK(error_of(R"({"camera": {"position": [0, 5, 0]}})") ==
          "test.json: camera.up: must not be parallel to the viewing direction");
    CHECK(error_of(R"({"options": {"shading": "phong"}})") ==
          "test.json: options.shading: this chapter has no such option (it has: normals "
          "wireframe exponent)");
    CHECK(error_of(R"({"options": {"normals": "bumpy"}})") ==
          "test.json: options.normals: expected one of: smooth flat; got \"bumpy\"");
    CHECK(error_of(R"({"options": {"exponent": 99}})") ==
          "test.json: options.exponent: must be between 1 and 16, got 99");
    CHECK(error_of(R"({"colour": 1})") ==
          "test.json: colour: unknown key (allowed here: ambient, background, camera, "
          "description, lights, objects, options)");
  }

  TEST_CASE("a chapter's parameters are read with their declarations, and only where they apply") {
    const shadelab::View view = parse_view(R"({
      "objects": [{"emission": [1, 0.5, 0], "albedo_map": "checker"}, {}],
      "lights": [{"type": "point"}, {"type": "spot", "direction": [0, -1, 0], "range": 0}]
    })",
                                           "t.json", chapter_options());
    const shadelab::Options& first = view.objects.at(0).parameters;
    CHECK(first.color("emission") == glm::vec3(1.0F, 0.5F, 0.0F));
    CHECK(first.choice_index("albedo_map") == 1);
    CHECK(view.objects.at(1).parameters.number("shininess") == 32.0F);  // the default
    CHECK_FALSE(view.lights.at(0).parameters.has("range"));  // optional: absent unless given
    CHECK(view.lights.at(1).parameters.has("range"));
    CHECK(view.lights.at(1).parameters.number("range") == 0.0F);
    CHECK(error_of(R"({"lights": [{"type": "directional", "range": 3}]})")
              .find("lights[0].range: unknown key") != std::string::npos);
    CHECK(error_of(R"({"lights": [{"type": "point", "spot_falloff": 3}]})")
              .find("lights[0].spot_falloff: unknown key") != std::string::npos);
    CHECK(error_of(R"({"objects": [{"emission": [0, 2, 0]}]})") ==
          "test.json: objects[0].emission[1]: must be between 0 and 1, got 2");
    CHECK(error_of(R"({"objects": [{"albedo_map": "bricks"}]})") ==
          "test.json: objects[0].albedo_map: expected one of: none checker; got \"bricks\"");
    CHECK(error_of(R"({"objects": [{"roughness": 0.5}]})")
              .find("objects[0].roughness: unknown key") != std::string::npos);
  }

  TEST_CASE("invalid JSON is reported with line and column") {
    const std::string error = error_of("{\n  \"objects\": [,]\n}");
    CHECK(error.rfind("test.json:2:", 0) == 0);
    CHECK(error.find("invalid JSON") != std::string::npos);
  }

  TEST_CASE("numbers too large for a float are refused") {
    const std::string error = error_of(R"({"objects": [{"position": [1e400, 0, 0]}]})");
    CHECK(error.rfind("test.json: invalid JSON", 0) == 0);
    CHECK(error.find("1e400") != std::string::npos);
  }
}

TEST_SUITE("framework") {
  TEST_CASE("view_to_json writes what parse_view reads back") {
    const std::string text = R"({
      "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "fov_y": 60},
      "background": [0.1, 0.2, 0.3], "ambient": [0.05, 0.05, 0.05],
      "objects": [{"mesh": "sphere", "segments": 12, "scale": [1, 2, 3], "color": [1, 0, 0]},
                  {"mesh": "cube", "rotation": [0, 90, 0], "shininess": 64}],
      "lights": [{"type": "spot", "direction": [0, 0, -1], "position": [0, 3, 0], "range": 10},
                 {"type": "point", "linear": 0.5}, {"type": "directional", "intensity": 2}],
      "options": {"normals": ["flat", "smooth"], "exponent": 8}
    })";
    const shadelab::View first = parse_view(text, "a.json", chapter_options());
    const shadelab::View second = parse_view(shadelab::view_to_json(first), "b.json",
                                             chapter_options());
    CHECK(shadelab::view_to_json(second) == shadelab::view_to_json(first));
    CHECK(second.objects.at(0).segments == 12);
    CHECK(second.lights.at(0).parameters.number("range") == 10.0F);
    CHECK_FALSE(second.lights.at(1).parameters.has("range"));
    CHECK(second.objects.at(1).parameters.number("shininess") == 64.0F);
    REQUIRE(second.split.has_value());
    CHECK(std::get<std::string>(second.split->left) == "flat");
  }
}
