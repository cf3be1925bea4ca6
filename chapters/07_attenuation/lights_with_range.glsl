// Chapter 07's lights as plain uniforms: chapter 04's struct, whose LIGHT_PARAMETERS now hold the
// range and attenuation this chapter's lesson declares (declare_attenuation_light), and the
// answer to the question attenuation.glsl asks of every light.
#include "04_ambient/lights.glsl"

// Whether the view gave the light a range: the optional parameter's has_range field.
bool light_has_range(Light light) { return light.has_range; }
