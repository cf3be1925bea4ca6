shadelab_add_chapter(
  DESCRIPTION "Flat normals: one normal per face from the cross product of two edges"
  LESSON face_normals.cpp normal_view.cpp
  SOURCES main.cpp
  EXERCISE face_normals.cpp
  PROBES formula_probe.cpp)
