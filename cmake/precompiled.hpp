// The headers precompiled once for every C++ target of ours (cmake/CompileTime.cmake): the C++20
// standard library and GLM, which most units include and which cost a unit about a second to
// parse each time. Only third-party headers belong here, never one of ours (a change to it would
// rebuild everything), and nothing that depends on a macro a target defines.
//
// A unit must still include what it uses: the clang build compiles without this header and
// catches a missing include.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>
