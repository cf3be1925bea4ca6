// The many-lights comparison (issue 12): three layouts at 16 to 4096 lights, drawn by chapter
// 10's methods (naive, per_object, tiled, clustered) and by two bench-only variants on chapter
// 10's shader and buffers:
//   oracle       each pixel's list holds exactly the lights that reach the reference's hit point
//                of that pixel (lists built on the CPU, one per pixel): the bound a list method
//                can approach, not beat;
//   classic cut-off  per-object lists under the classic curve, which never reaches 0, leaving
//                out lights whose contribution stays below an epsilon (an approximation whose
//                error the bench measures).
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "10_light_culling/light_culling.hpp"
#include "common/app/lesson.hpp"
#include "reference/reference_render.hpp"

namespace bench {

// (a) a grid of small spheres with lights just above them, (b) one large plane (scale 20) with
// lights 0.3 above it, (c) a room (floor, walls, three objects) with lights of all three types.
enum class Layout { objects, plane, room };
const char* layout_name(Layout layout);

// The scene of `lights` lights in `layout`, each light with a range and classic coefficients,
// so one scene serves both attenuation modes.
nlohmann::json many_lights_view(Layout layout, int lights, const std::string& attenuation);

// Per-pixel exact lists from `reference` (its hit points), for the oracle.
std::unique_ptr<shadelab::Lesson> make_oracle_lesson(shadelab::reference::ReferenceImage reference);
// Per-object lists with `rule` (classic cut-off rows).
std::unique_ptr<shadelab::Lesson> make_object_list_lesson(const lesson::CullRule& rule);

}  // namespace bench
