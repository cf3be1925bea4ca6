// The light types, defined once for C++ and GLSL alike: this file is valid in both languages
// (C++ includes it as "common/shaders/light_type.h", shaders as "light_type.h").
#ifndef SHADELAB_LIGHT_TYPE_H
#define SHADELAB_LIGHT_TYPE_H

#define LIGHT_TYPE_DIRECTIONAL 0
#define LIGHT_TYPE_POINT 1
#define LIGHT_TYPE_SPOT 2

// A shader variant may be compiled for the light types a scene really has, one bit per type:
// a branch on a type that is absent then folds away at compile time. By default every type may
// occur.
#ifndef LIGHT_TYPES_PRESENT
#define LIGHT_TYPES_PRESENT 7
#endif
#define LIGHT_TYPE_MAY_OCCUR(type) ((LIGHT_TYPES_PRESENT & (1 << (type))) != 0)

#endif
