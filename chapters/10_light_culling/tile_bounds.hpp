// Chapter 10: which screen tiles a light may touch. The CPU projects each light's range sphere
// to the screen; a tile whose pixels all lie outside that projection can never see the light
// (range-based attenuation is exactly 0 from the range on), so the light stays out of its list.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lesson {

// The screen cut into square tiles of `tile_size` pixels (the last row and column may be
// partial), and what the projection needs: its x and y scales (projection[0][0] and [1][1] of
// glm::perspective) and the near plane. Pixel coordinates are gl_FragCoord's: x to the right, y
// up, the pixel (i, j) covering [i, i + 1) x [j, j + 1).
struct TileGrid {
  glm::ivec2 image{0};
  int tile_size = 16;
  glm::ivec2 count{0};  // tiles across and up: ceil(image / tile_size)
  float scale_x = 1.0F;
  float scale_y = 1.0F;
  float near_plane = 0.1F;
};

// The grid for an image of `image` pixels under `projection` (a glm::perspective matrix);
// defined in light_lists.cpp, which builds the lists on it.
TileGrid make_tile_grid(glm::ivec2 image, int tile_size, const glm::mat4& projection,
                        float near_plane);

// A rectangle of tiles, both corners included; empty when first > last on either axis.
struct TileRange {
  glm::ivec2 first{0};
  glm::ivec2 last{-1};
  [[nodiscard]] bool empty() const { return first.x > last.x || first.y > last.y; }
};

// The tiles that the sphere (centre in view space: the camera at the origin looking down -z,
// and its radius) may cover on screen. It must be conservative (never leave out a tile that a
// pixel of the sphere falls in) and should be tight (each extra tile costs its pixels a light).
TileRange sphere_tiles(const glm::vec3& view_center, float radius, const TileGrid& grid);

}  // namespace lesson
