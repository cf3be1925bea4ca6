// Chapter 10's lists on the CPU, on cases worked out by hand: the naive list and the depth
// slices. The lists' effect on the image is tested on the GPU: tests/culling_check.cpp (every
// method equals naive to the bit) and the chapter's mismatch cases.
#include "10_light_culling/light_lists.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

TEST_SUITE("10_light_culling") {
  TEST_CASE("the naive list is every light, in the view's order, for every pixel") {
    const lesson::LightLists lists = lesson::single_list(4);
    CHECK(lists.cells == std::vector<glm::ivec2>{{0, 4}});
    CHECK(lists.indices == std::vector<std::int32_t>{0, 1, 2, 3});
    CHECK(lists.mean_length == 4.0);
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
