// Chapter 07's curves on the CPU, the same arithmetic as attenuation.glsl (for the unit tests and
// the window's plot).
#pragma once

namespace lesson {

// Lecture: 1 / (1 + a d + b d^2); 1 at d = 0, never 0.
float classic_attenuation(float d, float linear, float quadratic);

// Lecture: saturate(1 - d^2 / r^2)^2; 0 from d = r on, and 0 everywhere for r <= 0.
float range_attenuation(float d, float range);

}  // namespace lesson
