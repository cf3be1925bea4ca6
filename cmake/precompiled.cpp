// The unit that builds cmake/precompiled.hpp (see cmake/Precompiled.cmake); it has no code.
