// Exercise 10: finish sphere_tiles(), the tiles a light's range sphere may cover on screen.
// make_tile_grid() below is complete.
#include "10_light_culling/tile_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lesson {

TileGrid make_tile_grid(glm::ivec2 image, int tile_size, const glm::mat4& projection,
                        float near_plane) {
  TileGrid grid;
  grid.image = image;
  grid.tile_size = tile_size;
  grid.count = (image + tile_size - 1) / tile_size;
  grid.scale_x = projection[0][0];
  grid.scale_y = projection[1][1];
  grid.near_plane = near_plane;
  return grid;
}

TileRange sphere_tiles(const glm::vec3& view_center, float radius, const TileGrid& grid) {
  // TODO(exercise 10): the rectangle of tiles that the sphere may cover.
  // Hint: the camera looks down -z, so the sphere's depth is -view_center.z. Take one axis at a
  // time: in the plane of x and depth the sphere is a circle, and the lines x = t * depth
  // through the eye that touch it give the extent t on the plane depth = 1 (a quadratic in t).
  // grid.scale_x * t is then the normalised device coordinate, from which come pixels and
  // tiles (pixel / grid.tile_size, clamped to the grid). Think about a sphere that reaches the
  // eye's plane (depth <= radius) and one wholly in front of the near plane. Leaving a tile out
  // that a lit pixel lies in drops the light there; every extra tile costs its pixels a light.
  // Until then no light with a range reaches any tile.
  (void)view_center;
  (void)radius;
  (void)grid;
  return {};
}

}  // namespace lesson
