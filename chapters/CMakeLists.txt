# SHADELAB_CHAPTERS_DIR is set by the top-level CMakeLists.txt.
# Chapters are added in teaching order; each may build on the lessons before it.
file(GLOB chapter_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*)
list(SORT chapter_dirs)
foreach(dir IN LISTS chapter_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
