# The CPU reference renderer (double precision, exact shapes) that the accuracy tests measure the
# chapters against. It shares no code with the shaders; it reads views and OBJ files through the
# framework.
add_library(shadelab_reference STATIC
  lighting_model.cpp microfacet.cpp ray_cast.cpp reference_render.cpp error_metrics.cpp
  chapter_render.cpp texture_sampling.cpp)
target_link_libraries(shadelab_reference PUBLIC shadelab_common PRIVATE shadelab_warnings)
