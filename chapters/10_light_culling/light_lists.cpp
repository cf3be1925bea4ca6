#include "10_light_culling/light_lists.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "common/core/error.hpp"

namespace lesson {

ListMethod list_method(const std::string& name) {
  if (name == "naive") return ListMethod::naive;
  if (name == "per_object") return ListMethod::per_object;
  if (name == "clustered") return ListMethod::clustered;
  return ListMethod::tiled;
}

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

DepthSlices make_depth_slices(int count, float near_plane, float far_plane) {
  return {count, near_plane, static_cast<float>(count) / std::log(far_plane / near_plane)};
}

// [slice-of]
int slice_of(float depth, const DepthSlices& slices) {
  if (slices.count <= 1 || depth <= slices.near_plane) return 0;
  const float slice = std::floor(std::log(depth / slices.near_plane) * slices.scale);
  return std::clamp(static_cast<int>(std::min(slice, 1e6F)), 0, slices.count - 1);
}
// [slice-of]

LightLists single_list(std::size_t light_count) {
  LightLists lists;
  lists.cells = {{0, static_cast<int>(light_count)}};
  lists.indices.resize(light_count);
  for (std::size_t i = 0; i < light_count; ++i) lists.indices[i] = static_cast<std::int32_t>(i);
  lists.mean_length = static_cast<double>(light_count);
  return lists;
}

LightLists object_lists(const std::vector<shadelab::LightSpec>& lights,
                        const std::vector<shadelab::BoundingSphere>& objects,
                        const CullRule& rule) {
  LightLists lists;
  for (const shadelab::BoundingSphere& bounds : objects) {
    const std::vector<std::uint32_t> reaching = lights_reaching(lights, bounds, rule);
    lists.cells.emplace_back(static_cast<int>(lists.indices.size()),
                             static_cast<int>(reaching.size()));
    lists.indices.insert(lists.indices.end(), reaching.begin(), reaching.end());
  }
  if (!objects.empty()) {
    lists.mean_length =
        static_cast<double>(lists.indices.size()) / static_cast<double>(objects.size());
  }
  return lists;
}

namespace {

// The cells one light may reach: a rectangle of tiles and a range of slices.
struct CellRange {
  TileRange tiles;
  int first_slice = 0;
  int last_slice = 0;
};

bool has_cut_off(const shadelab::LightSpec& light, const CullRule& rule) {
  return light.type != shadelab::LightType::directional && light.parameters.has("range") &&
         rule.range_attenuation;
}

// The cells a sphere may cover (centre in view space): its tiles, and the slices of its depths,
// widened by a relative margin for the GPU's float depth and log.
CellRange sphere_cells(const glm::vec3& center, float radius, const TileGrid& grid,
                       const DepthSlices& slices) {
  const float depth = -center.z;
  return {sphere_tiles(center, radius, grid), slice_of((depth - radius) * 0.999F, slices),
          slice_of((depth + radius) * 1.001F, slices)};
}

}  // namespace

// [grid-lists]
LightLists grid_lists(const std::vector<shadelab::LightSpec>& lights, const glm::mat4& view,
                      const TileGrid& grid, const DepthSlices& slices, const CullRule& rule,
                      const std::vector<shadelab::BoundingSphere>& objects) {
  const int tiles = grid.count.x * grid.count.y;
  const int cell_count = tiles * slices.count;
  const CellRange everywhere{{{0, 0}, grid.count - 1}, 0, slices.count - 1};
  std::vector<CellRange> ranges(lights.size(), everywhere);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (!has_cut_off(lights[i], rule)) continue;  // reaches every pixel
    const glm::vec3 center = glm::vec3(view * glm::vec4(lights[i].position, 1.0F));
    const float radius = lights[i].parameters.number("range");  // chapter 07's parameter
    ranges[i] = sphere_cells(center, radius, grid, slices);
  }
  const auto for_each_cell = [&](const CellRange& range, auto&& visit) {
    if (range.tiles.empty()) return;
    for (int s = range.first_slice; s <= range.last_slice; ++s) {
      for (int y = range.tiles.first.y; y <= range.tiles.last.y; ++y) {
        for (int x = range.tiles.first.x; x <= range.tiles.last.x; ++x) {
          visit(static_cast<std::size_t>((s * grid.count.y + y) * grid.count.x + x));
        }
      }
    }
  };
  // The geometry in each cell: the objects whose bounding spheres may cover it, and which
  // objects each light reaches (chapter 10's per-object test, with the exact cut-off only).
  std::vector<std::vector<std::uint32_t>> cell_objects(
      objects.empty() ? 0U : static_cast<std::size_t>(cell_count));
  std::vector<char> reaches(lights.size() * objects.size());
  const CullRule exact{rule.range_attenuation};
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const glm::vec3 center = glm::vec3(view * glm::vec4(objects[o].center, 1.0F));
    for_each_cell(sphere_cells(center, objects[o].radius, grid, slices),
                  [&](std::size_t c) { cell_objects[c].push_back(static_cast<std::uint32_t>(o)); });
    for (std::size_t i = 0; i < lights.size(); ++i) {
      reaches[i * objects.size() + o] = light_reaches(lights[i], objects[o], exact) ? 1 : 0;
    }
  }
  const auto lists_light = [&](std::size_t light, std::size_t cell) {
    if (objects.empty()) return true;
    const char* reached = reaches.data() + light * objects.size();
    return std::any_of(cell_objects[cell].begin(), cell_objects[cell].end(),
                       [&](std::uint32_t o) { return reached[o] != 0; });
  };
  // Two passes, counting then filling, in light order: each cell's list stays sorted.
  std::vector<int> counts(static_cast<std::size_t>(cell_count), 0);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    for_each_cell(ranges[i], [&](std::size_t c) { counts[c] += lists_light(i, c) ? 1 : 0; });
  }
  LightLists lists;
  lists.cells.resize(static_cast<std::size_t>(cell_count));
  std::size_t total = 0;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    lists.cells[c] = {static_cast<int>(total), 0};
    total += static_cast<std::size_t>(counts[c]);
  }
  GLint limit = 1 << 27;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limit);
  if (total > static_cast<std::size_t>(limit)) {
    throw shadelab::Error("the light lists hold " + std::to_string(total) +
                          " entries, more than a texture buffer holds on this driver (" +
                          std::to_string(limit) +
                          "): give lights a range, or use a larger tile_size or fewer slices");
  }
  lists.indices.resize(total);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    for_each_cell(ranges[i], [&](std::size_t c) {
      if (!lists_light(i, c)) return;
      glm::ivec2& cell = lists.cells[c];
      lists.indices[static_cast<std::size_t>(cell.x + cell.y++)] = static_cast<std::int32_t>(i);
    });
  }
  // [grid-lists]
  double weighted = 0.0;
  for (int c = 0; c < cell_count; ++c) {
    const int tile = c % tiles;
    const int tx = tile % grid.count.x;
    const int ty = tile / grid.count.x;
    const int w = std::min(grid.tile_size, grid.image.x - tx * grid.tile_size);
    const int h = std::min(grid.tile_size, grid.image.y - ty * grid.tile_size);
    weighted += static_cast<double>(lists.cells[static_cast<std::size_t>(c)].y) * w * h;
  }
  lists.mean_length = weighted / (static_cast<double>(grid.image.x) * grid.image.y * slices.count);
  return lists;
}

}  // namespace lesson
