// Chapter 11: chapter 08's lights (attenuation and spot cone) on a textured surface. The program
// declares the lights first (04_ambient/lights.glsl); output.glsl adds the emitted light and
// encodes the sum.
#include "08_point_and_spot_lights/spot.glsl"
#include "surface_maps.glsl"

// [textured-lighting]
// Phong 1975's sum with the surface read per pixel. The light that arrives does not depend on the
// maps, so it is summed first, split into what diffuse reflection and what the highlight make of
// it, and the maps scale each sum once: the albedo the ambient and diffuse light, the specular
// strength a white Blinn-Phong highlight (a dielectric's highlight has the light's colour, not
// the surface's; chapter 06 tinted it). The same terms as chapter 08's, factored.
vec3 textured_lighting(vec3 normal, vec3 position, vec2 uv) {
  vec3 to_camera = safe_normalize(u_camera_position - position);
  vec3 diffuse_light = u_ambient_color;
  vec3 highlight_light = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 to_light;
    vec3 incoming = spot_arrival(u_lights[i], position, to_light) *
                    light_radiance(u_lights[i].color, u_lights[i].intensity);
    diffuse_light += lambert_diffuse(normal, to_light, incoming, vec3(1.0));
    highlight_light +=
        blinn_phong_specular(normal, to_light, to_camera, u_shininess, incoming, vec3(1.0));
  }
  return surface_albedo(uv) * diffuse_light + surface_specular(uv) * highlight_light;
}
// [textured-lighting]
