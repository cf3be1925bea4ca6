#include "07_attenuation/attenuation.hpp"

#include "05_lambert/lambert.hpp"

namespace lesson {

float classic_attenuation(float d, float linear, float quadratic) {
  return 1.0F / (1.0F + linear * d + quadratic * d * d);
}

float range_attenuation(float d, float range) {
  if (range <= 0.0F) return 0.0F;
  const float falloff = saturate(1.0F - (d * d) / (range * range));
  return falloff * falloff;
}

}  // namespace lesson
