// Texture files: what the loader reads, and how it says no (no GL context needed for either).
#include "common/gpu/texture.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/core/error.hpp"
#include "common/core/image.hpp"

namespace {

std::string error_of(const std::filesystem::path& path, bool mipmapped) {
  try {
    shadelab::read_texture_image(path, mipmapped);
  } catch (const shadelab::Error& error) {
    return error.what();
  }
  return "no error";
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("shadelab_texture_test_" + name);
}

}  // namespace

TEST_SUITE("framework") {
  TEST_CASE("a project texture loads by name with its size and texels, top row first") {
    const shadelab::TextureImage ramp =
        shadelab::read_texture_image(shadelab::texture_path("gray_ramp.png"), true);
    CHECK(ramp.width == 256);
    CHECK(ramp.height == 16);
    CHECK(ramp.at(0, 0)[0] == 0);
    CHECK(ramp.at(16, 0)[0] == 17);
    CHECK(ramp.at(255, 15)[1] == 255);
    CHECK(ramp.at(255, 15)[3] == 255);
  }

  TEST_CASE("a missing texture file is named, with where the textures are") {
    const std::string message = error_of(scratch("no_such.png"), false);
    CHECK(message.find("shadelab_texture_test_no_such.png': no such file") != std::string::npos);
    CHECK(message.find("assets/textures") != std::string::npos);
  }

  TEST_CASE("a file that is not an image is named and refused") {
    const std::filesystem::path path = scratch("not_an_image.png");
    std::ofstream(path) << "this is text, not a PNG\n";
    const std::string message = error_of(path, false);
    CHECK(message.find("not_an_image.png': not an image stb_image can read") != std::string::npos);
    std::filesystem::remove(path);
  }

  TEST_CASE("a mipmapped texture must have power-of-two sides; an unmipmapped one need not") {
    const std::filesystem::path path = scratch("48x40.png");
    shadelab::write_png(shadelab::Image(48, 40, glm::vec4(0.5F)), path);
    const std::string message = error_of(path, true);
    CHECK(message.find("48x40.png' is 48x40 texels") != std::string::npos);
    CHECK(message.find("resize it to 64x64") != std::string::npos);
    CHECK(error_of(path, false) == "no error");
    std::filesystem::remove(path);
  }

  TEST_CASE("the filters are named as the options name them") {
    CHECK(shadelab::texture_filter("trilinear") == shadelab::TextureFilter::trilinear);
    CHECK_THROWS_AS(shadelab::texture_filter("anisotropic"), shadelab::Error);
  }
}
