shadelab_add_chapter(
  DESCRIPTION "Cook-Torrance: microfacets (GGX, Smith, Schlick), HDR, a tone map and sRGB"
  SOURCES main.cpp
  USES 08_point_and_spot_lights 11_textures_and_gamma)
