# Every dependency comes from a Debian package (see README.md); nothing is downloaded at build time.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
# tinyobjloader's version string ("2rc10") never satisfies a version request: ask for none.
find_package(tinyobjloader REQUIRED)
find_package(doctest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(Stb REQUIRED IMPORTED_TARGET stb)

# Debian's libimgui.a carries an OpenGL3 backend with its own GLX-only loader, which aborts under
# OSMesa and EGL. We compile the backend's source ourselves against glad instead (common/).
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_file(IMGUI_OPENGL3_BACKEND imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
add_library(imgui_core STATIC IMPORTED)
set_target_properties(imgui_core PROPERTIES IMPORTED_LOCATION ${IMGUI_LIBRARY})
target_include_directories(imgui_core SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR})
target_link_libraries(imgui_core INTERFACE PkgConfig::Stb glfw)
