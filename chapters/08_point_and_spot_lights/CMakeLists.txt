shadelab_add_chapter(
  DESCRIPTION "Point and spot lights: several lights of every type, summed, spots shaped by a cone"
  LESSON spot.cpp
  SOURCES main.cpp
  USES 07_attenuation)
