shadelab_add_chapter(
  DESCRIPTION "Phong and Blinn-Phong specular: the highlight that moves with the camera"
  LESSON material.cpp
  SOURCES main.cpp
  USES 05_lambert)
