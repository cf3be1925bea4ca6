shadelab_add_chapter(
  DESCRIPTION "Light culling: thousands of lights in a texture buffer; each pixel loops over its tile's or cluster's list"
  LESSON light_culling.cpp light_lists.cpp light_list_buffers.cpp tile_bounds.cpp
  SOURCES main.cpp
  USES 09_light_structs
  EXERCISE tile_bounds.cpp)
