// Chapter 10's lists on the CPU, on cases worked out by hand: the type order the shader's runs
// rely on (light_lists.glsl's add_run), and the depth slices. The lists' effect on the image is
// tested on the GPU: tests/culling_check.cpp (every method equals naive to the bit) and the
// chapter's mismatch cases.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "10_light_culling/light_lists.hpp"

namespace {

using shadelab::LightType;

std::vector<shadelab::LightSpec> lights_of(const std::vector<LightType>& types) {
  std::vector<shadelab::LightSpec> lights(types.size());
  for (std::size_t i = 0; i < types.size(); ++i) lights[i].type = types[i];
  return lights;
}

}  // namespace

TEST_SUITE("10_light_culling") {
  TEST_CASE("sort_by_type: directional, then point, then spot lights, the view's order within") {
    const auto lights = lights_of({LightType::spot, LightType::directional, LightType::point,
                                   LightType::spot, LightType::directional});
    lesson::LightLists lists = lesson::single_list(lights.size());
    lesson::sort_by_type(lights, lists);
    CHECK(lists.order == std::vector<std::int32_t>{1, 4, 2, 0, 3});
    // Naive's one list is every light, so after renumbering it simply counts up.
    CHECK(lists.indices == std::vector<std::int32_t>{0, 1, 2, 3, 4});
    REQUIRE(lists.cells.size() == 1);
    CHECK(lists.cells[0] == glm::ivec2(0, 5));
  }

  TEST_CASE("sort_by_type renumbers each list in place and groups it type by type") {
    // View order: 0 spot, 1 point, 2 directional, 3 point. Sorted: 2, 1, 3, 0.
    const auto lights =
        lights_of({LightType::spot, LightType::point, LightType::directional, LightType::point});
    lesson::LightLists lists;
    lists.cells = {{0, 3}, {3, 0}, {3, 2}};
    lists.indices = {0, 1, 2, /* empty cell */ 3, 0};
    lesson::sort_by_type(lights, lists);
    CHECK(lists.order == std::vector<std::int32_t>{2, 1, 3, 0});
    // Cell 0 held spot 0, point 1, directional 2: now directional (new 0), point (1), spot (3).
    // Cell 2 held point 3 and spot 0: now point (2), spot (3). Offsets and counts do not move.
    CHECK(lists.indices == std::vector<std::int32_t>{0, 1, 3, 2, 3});
    CHECK(lists.cells == std::vector<glm::ivec2>{{0, 3}, {3, 0}, {3, 2}});
  }

  TEST_CASE("sort_by_type keeps each type's run in the view's order, also for one type alone") {
    const auto lights = lights_of({LightType::point, LightType::point, LightType::point});
    lesson::LightLists lists;
    lists.cells = {{0, 2}};
    lists.indices = {0, 2};
    lesson::sort_by_type(lights, lists);
    CHECK(lists.order == std::vector<std::int32_t>{0, 1, 2});
    CHECK(lists.indices == std::vector<std::int32_t>{0, 2});
  }

  TEST_CASE("depth slices: each slice the same ratio deeper; near and beyond far are clamped") {
    // 4 slices from 1 to 16: boundaries at 2, 4, 8.
    const lesson::DepthSlices slices = lesson::make_depth_slices(4, 1.0F, 16.0F);
    CHECK(lesson::slice_of(0.5F, slices) == 0);
    CHECK(lesson::slice_of(1.9F, slices) == 0);
    CHECK(lesson::slice_of(2.1F, slices) == 1);
    CHECK(lesson::slice_of(7.9F, slices) == 2);
    CHECK(lesson::slice_of(8.1F, slices) == 3);
    CHECK(lesson::slice_of(1e30F, slices) == 3);
  }
}
