shadelab_add_chapter(
  DESCRIPTION "Textures and gamma: albedo, specular and emissive maps, mipmaps, sRGB in and out"
  SOURCES main.cpp
  USES 08_point_and_spot_lights)
