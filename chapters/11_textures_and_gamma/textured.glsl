// Chapter 11: chapter 08's lights (attenuation and spot cone) on a textured surface. The program
// declares the lights first (04_ambient/lights.glsl); output.glsl adds the emitted light and
// encodes the sum.
#include "08_point_and_spot_lights/spot.glsl"
#include "surface_maps.glsl"

// [textured-lighting]
// Phong 1975's sum with the surface read per pixel: the albedo scales ambient and diffuse light,
// the specular map scales a white Blinn-Phong highlight (a dielectric's highlight has the
// light's colour, not the surface's), the shininess stays the object's.
vec3 textured_lighting(vec3 normal, vec3 position, vec2 uv) {
  vec3 albedo = surface_albedo(uv);
  vec3 highlight = vec3(surface_specular(uv));
  vec3 to_camera = safe_normalize(u_camera_position - position);
  vec3 total = ambient_term(u_ambient_color, albedo);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 to_light;
    float arrival = spot_arrival(u_lights[i], position, to_light);
    vec3 incoming = light_radiance(u_lights[i].color, u_lights[i].intensity);
    total += arrival * (lambert_diffuse(normal, to_light, incoming, albedo) +
                        blinn_phong_specular(normal, to_light, to_camera, u_shininess, incoming,
                                             highlight));
  }
  return total;
}
// [textured-lighting]
