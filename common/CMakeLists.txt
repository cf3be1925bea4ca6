# The shared framework: one concept per file (see the file list below, in teaching order).
add_library(shadelab_common STATIC
  error.hpp
  gl.cpp gl_loader.hpp
  context.cpp context_osmesa.cpp context_egl.cpp
  window.cpp
  render_target.cpp
  image.cpp image_compare.cpp
  shader_source.cpp shader_program.cpp shader_library.cpp
  mesh_data.cpp primitives.cpp obj_loader.cpp gpu_mesh.cpp
  transform.cpp camera.cpp
  options.cpp view.cpp scene.cpp
  draw_objects.cpp
  subprocess.cpp
  command_line.cpp control_panel.cpp solution_compare.cpp app.cpp lesson_driver.cpp
  ${IMGUI_OPENGL3_BACKEND})
target_include_directories(shadelab_common PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(shadelab_common SYSTEM PRIVATE ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(shadelab_common
  PUBLIC glad glm::glm nlohmann_json::nlohmann_json
  PRIVATE shadelab_warnings imgui_core glfw PkgConfig::OSMesa OpenGL::EGL PkgConfig::Stb
          tinyobjloader::tinyobjloader CLI11::CLI11)
target_compile_definitions(shadelab_common PUBLIC
  SHADELAB_COMMON_SHADERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
# The ImGui OpenGL3 backend is Debian's source, compiled against glad instead of its own loader.
set_source_files_properties(${IMGUI_OPENGL3_BACKEND} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h;-w")
add_subdirectory(reference)

# The main() that chapter executables link (cmake/Exercise.cmake).
add_library(shadelab_lesson_main STATIC lesson_main.cpp)
target_link_libraries(shadelab_lesson_main PRIVATE shadelab_common shadelab_warnings)

# Command-line parsing is CLI11, header-only and slow to optimise: compiled without optimisation
# it builds several times faster, and parsing a command line takes microseconds either way.
set_source_files_properties(command_line.cpp PROPERTIES COMPILE_OPTIONS -O0)
