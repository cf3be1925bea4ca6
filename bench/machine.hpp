// Which machine the numbers came from: the GL renderer and the CPU, for the CSV and the book.
#pragma once

#include <string>

namespace bench {

// GL_RENDERER of the current context.
std::string gl_renderer();
// "model name" from /proc/cpuinfo and the number of online CPUs.
std::string cpu_model();

}  // namespace bench
