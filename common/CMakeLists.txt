# The shared framework, in layers; each layer includes only the layers listed before it
# (tests/layers_check.cmake enforces it), one concept per file:
#   core/      errors, command lines, images and their comparison, JSON, patterns, child
#              processes (no OpenGL)
#   platform/  the GL loader, offscreen contexts, the window, render targets
#   scene/     what a view file describes: options, view, camera, transform, meshes, the scene
#   gpu/       shader sources and programs, the shader library, meshes on the GPU, the draw loop
#   app/       the Lesson interface, the one render pipeline, command line, panel, comparisons
set(SHADELAB_LAYERS core platform scene gpu app CACHE INTERNAL "common/ layers, in order")
add_library(shadelab_common STATIC
  core/arguments.cpp core/error.hpp core/image.cpp core/image_compare.cpp core/json.cpp
  core/pattern.cpp core/subprocess.cpp
  platform/gl.cpp platform/gl_loader.hpp
  platform/context.cpp platform/context_osmesa.cpp platform/context_egl.cpp
  platform/window.cpp platform/render_target.cpp
  scene/mesh_data.cpp scene/primitives.cpp scene/obj_loader.cpp
  scene/transform.cpp scene/camera.cpp
  scene/options.cpp scene/view.cpp scene/scene.cpp scene/frame.hpp
  gpu/shader_source.cpp gpu/shader_program.cpp gpu/shader_library.cpp gpu/gpu_mesh.cpp
  gpu/draw_objects.cpp gpu/parameter_uniforms.cpp gpu/texture.cpp
  app/chapter_description.cpp app/command_line.cpp app/control_panel.cpp
  app/solution_compare.cpp app/window_scene.cpp app/app.cpp
  app/lesson_registry.cpp app/pipeline.cpp app/formula_probe.cpp
  ${IMGUI_OPENGL3_BACKEND})
target_include_directories(shadelab_common PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(shadelab_common SYSTEM PRIVATE ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(shadelab_common
  PUBLIC glad glm::glm nlohmann_json::nlohmann_json
  PRIVATE shadelab_warnings imgui_core glfw PkgConfig::OSMesa OpenGL::EGL PkgConfig::Stb
          tinyobjloader::tinyobjloader CLI11::CLI11)
target_compile_definitions(shadelab_common PUBLIC
  SHADELAB_COMMON_SHADERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  SHADELAB_TEXTURES_DIR="${PROJECT_SOURCE_DIR}/assets/textures")
# The ImGui OpenGL3 backend is Debian's source, compiled against glad instead of its own loader.
set_source_files_properties(${IMGUI_OPENGL3_BACKEND} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h;-w")

# The main() that chapter executables link (cmake/Exercise.cmake).
add_library(shadelab_lesson_main STATIC app/lesson_main.cpp)
target_link_libraries(shadelab_lesson_main PRIVATE shadelab_common shadelab_warnings)

# Command-line parsing is CLI11, slow to compile and fast to run either way; every program's
# command line goes through core/arguments.cpp, compiled once (cmake/CompileTime.cmake).
shadelab_compile_unoptimised(core/arguments.cpp)

