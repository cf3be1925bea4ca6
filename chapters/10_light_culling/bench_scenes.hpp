// The many-lights bench's scenes (bench.cpp): the three layouts, as view JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

// The bench's files share SHADELAB_BENCH_NAMESPACE (bench_NN_name, cmake/Chapter.cmake): a
// chapter copied under a new number links beside this one.
namespace SHADELAB_BENCH_NAMESPACE {

// (a) a grid of small spheres with lights just above them, (b) one large plane (scale 20) with
// lights 0.3 above it, (c) a room (floor, walls, three objects) with lights of all three types.
enum class Layout { objects, plane, room };

// The layout's name in the rows ("a_objects", ...), so that the CSV sorts them in order.
const char* layout_name(Layout layout);

// The scene of `lights` lights in `layout`, each light with a range and classic coefficients,
// so one scene serves both attenuation modes ("range" or "classic").
nlohmann::json many_lights_view(Layout layout, int lights, const std::string& attenuation);

}  // namespace SHADELAB_BENCH_NAMESPACE
