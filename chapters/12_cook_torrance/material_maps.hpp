// Chapter 12's map parameters: each one's built-in choices, "none" first, and the texture file
// (assets/textures/) of each other choice, chapter 11's tiles. One table for the lesson, which
// uploads the files, and for its reference model, which samples them. The roughness and metallic
// maps have no built-in texture: only a view's image file (or an .mtl's map_Pr, map_Pm).
#pragma once

#include <string>
#include <vector>

namespace lesson {

inline const std::vector<std::string> kMaterialAlbedoMaps = {"none", "tiles"};
inline const std::vector<std::string> kMaterialAlbedoFiles = {"", "tiles_albedo.png"};
inline const std::vector<std::string> kMaterialMaps = {"none", "tiles"};
inline const std::vector<std::string> kMaterialFiles = {"", "tiles_specular.png"};
inline const std::vector<std::string> kFileOnlyMaps = {"none"};
inline const std::vector<std::string> kFileOnlyFiles = {""};

}  // namespace lesson
