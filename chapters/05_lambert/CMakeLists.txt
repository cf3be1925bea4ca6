shadelab_add_chapter(
  DESCRIPTION "Lambert diffuse: brightness follows the cosine between normal and light, per pixel or per vertex"
  SOURCES main.cpp
  USES 04_ambient)
