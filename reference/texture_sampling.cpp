#include "reference/texture_sampling.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab::reference {
namespace {

// The texel at integer coordinates (i, j), j counted from the bottom row, wrapped (GL_REPEAT).
Vec3 texel(const TextureImage& image, long i, long j, Decode decode) {
  const long x = ((i % image.width) + image.width) % image.width;
  const long y = ((j % image.height) + image.height) % image.height;
  const std::uint8_t* t = image.at(static_cast<int>(x), image.height - 1 - static_cast<int>(y));
  Vec3 value(t[0] / 255.0, t[1] / 255.0, t[2] / 255.0);
  if (decode == Decode::before_filter) {
    value = Vec3(srgb_decode(value.x), srgb_decode(value.y), srgb_decode(value.z));
  }
  return value;
}

}  // namespace

Vec3 sample_texture(const TextureImage& image, glm::dvec2 uv, bool bilinear, Decode decode) {
  const double s = uv.x * image.width;
  const double t = uv.y * image.height;
  Vec3 value;
  if (!bilinear) {
    value = texel(image, static_cast<long>(std::floor(s)), static_cast<long>(std::floor(t)), decode);
  } else {
    // Bilinear: the four texels around (s - 1/2, t - 1/2), weighted by the fractions.
    const double x = s - 0.5;
    const double y = t - 0.5;
    const auto i = static_cast<long>(std::floor(x));
    const auto j = static_cast<long>(std::floor(y));
    const double a = x - std::floor(x);
    const double b = y - std::floor(y);
    value = (1 - a) * (1 - b) * texel(image, i, j, decode) + a * (1 - b) * texel(image, i + 1, j, decode) +
            (1 - a) * b * texel(image, i, j + 1, decode) + a * b * texel(image, i + 1, j + 1, decode);
  }
  if (decode == Decode::after_filter) {
    value = Vec3(srgb_decode(value.x), srgb_decode(value.y), srgb_decode(value.z));
  }
  return value;
}

std::optional<glm::dvec2> surface_uv(Shape shape, const Vec3& p) {
  switch (shape) {
    case Shape::plane:
      return glm::dvec2((p.x + 1.0) / 2.0, (1.0 - p.z) / 2.0);
    case Shape::sphere: {
      // u: the angle around +Y from +Z towards +X; v: 1 at the north pole, 0 at the south.
      const Vec3 n = glm::normalize(p);
      double phi = std::atan2(n.x, n.z);
      if (phi < 0.0) phi += 2.0 * std::numbers::pi;
      return glm::dvec2(phi / (2.0 * std::numbers::pi),
                        1.0 - std::acos(std::clamp(n.y, -1.0, 1.0)) / std::numbers::pi);
    }
    case Shape::cube: {
      // The face is the largest coordinate's; on it u runs along the face's "right" axis and v
      // along its "up" axis (primitives.cpp's face table).
      const Vec3 a = glm::abs(p);
      Vec3 right;
      Vec3 up(0.0, 1.0, 0.0);
      if (a.x >= a.y && a.x >= a.z) {
        right = p.x > 0 ? Vec3(0, 0, -1) : Vec3(0, 0, 1);
      } else if (a.y >= a.z) {
        right = Vec3(1, 0, 0);
        up = p.y > 0 ? Vec3(0, 0, -1) : Vec3(0, 0, 1);
      } else {
        right = p.z > 0 ? Vec3(1, 0, 0) : Vec3(-1, 0, 0);
      }
      return glm::dvec2((glm::dot(p, right) + 1.0) / 2.0, (glm::dot(p, up) + 1.0) / 2.0);
    }
    default:
      return std::nullopt;
  }
}

MapSource map_source(const Options& parameters, const std::string& name,
                     const std::vector<std::string>& files) {
  if (const MapFile* file = parameters.map_file(name)) return {file, nullptr};
  return {nullptr, &files.at(static_cast<std::size_t>(parameters.choice_index(name)))};
}

const TextureImage& TextureCache::get(const std::string& file) {
  auto found = images_.find(file);
  if (found == images_.end()) {
    found = images_.emplace(file, read_texture_image(texture_path(file), true)).first;
  }
  return found->second;
}

const TextureImage& TextureCache::get(const MapFile& file) {
  auto found = files_.find(file.path);
  if (found == files_.end()) found = files_.emplace(file.path, read_map_image(file)).first;
  return found->second;
}

}  // namespace shadelab::reference
