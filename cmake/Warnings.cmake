# Warnings every target of ours compiles with; third-party headers come in as SYSTEM includes.
add_library(shadelab_warnings INTERFACE)
target_compile_options(shadelab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(SHADELAB_WERROR)
  target_compile_options(shadelab_warnings INTERFACE -Werror)
endif()

if(SHADELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
