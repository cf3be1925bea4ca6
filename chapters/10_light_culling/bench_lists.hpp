// The many-lights bench's light lists (bench.cpp): lessons on chapter 10's shader and buffers
// with lists the bench builds itself, and what each method's lists cost a pixel.
#pragma once

#include <glm/vec2.hpp>

#include <memory>
#include <string>

#include "10_light_culling/light_culling.hpp"
#include "10_light_culling/light_lists.hpp"
#include "10_light_culling/tile_bounds.hpp"
#include "common/app/lesson.hpp"
#include "common/scene/scene.hpp"
#include "reference/reference_render.hpp"

// The bench's files share SHADELAB_BENCH_NAMESPACE (bench_NN_name, cmake/Chapter.cmake): a
// chapter copied under a new number links beside this one.
namespace SHADELAB_BENCH_NAMESPACE {

// The oracle: each pixel's list holds exactly the lights that reach the reference's hit point
// of that pixel (`hits`, rendered at the bench's size).
std::unique_ptr<shadelab::Lesson> oracle_lesson(shadelab::reference::ReferenceImage hits);

// Per-object lists under `rule` (the classic cut-off rows).
std::unique_ptr<shadelab::Lesson> object_lists_lesson(const lesson::CullRule& rule);

// What the chapter builds for `method` (its defaults: 16-pixel tiles, 16 slices) at `size`.
struct MethodLists {
  lesson::TileGrid grid;
  lesson::DepthSlices depth;
  lesson::LightLists lists;
};

MethodLists method_lists(const shadelab::Scene& scene, const std::string& method, glm::ivec2 size);

// The lights a method's shader evaluates per pixel, averaged over the pixels the reference's
// rays hit: per_object the list of the object hit (the reference's part / 64), tiled the
// pixel's tile, clustered its tile and the slice of its hit point's depth, oracle the lights
// that reach the hit point (as the oracle's own lists).
double lights_per_pixel(const shadelab::Scene& scene, const std::string& method,
                        const shadelab::reference::ReferenceImage& hits);

}  // namespace SHADELAB_BENCH_NAMESPACE
