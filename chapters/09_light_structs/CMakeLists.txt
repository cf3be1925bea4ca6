shadelab_add_chapter(
  DESCRIPTION "Light structs: one Light for every type, all lights in a std140 uniform buffer"
  LESSON light_buffer.cpp light_culling.cpp
  SOURCES main.cpp
  USES 08_point_and_spot_lights
  EXERCISE light_buffer.cpp
  PROBES pack_probe.cpp)
