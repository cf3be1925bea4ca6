# One-step-wrong shaders that the golden comparison must catch. Each replaces one exact piece of a
# shader (it must occur exactly once, so a mutation cannot silently stop applying) and expects
# the render to FAIL against the golden. If one of these passes, the metric is too loose.

# 01: the normal flipped, as when a face's corners are taken clockwise.
shadelab_expect_mismatch(flipped_normal 01_flat_normals default flat.frag
  "o_color = shade(normalize(v_normal));" "o_color = shade(-normalize(v_normal));")
# 02: the interpolated normal not re-normalised.
shadelab_expect_mismatch(not_renormalized 02_smooth_normals default smooth.frag
  "vec3 normal = normalize(v_normal);" "vec3 normal = v_normal;")
shadelab_expect_mismatch(not_renormalized_debug 02_smooth_normals normals_debug smooth.frag
  "vec3 normal = normalize(v_normal);" "vec3 normal = v_normal;")
# 03: mat3(model) instead of the inverse-transpose under a non-uniform scale.
shadelab_expect_mismatch(model_matrix_for_normals 03_inverse_transpose normals_nonuniform
  world_normals.vert "v_normal = u_normal_matrix * a_normal;" "v_normal = mat3(u_model) * a_normal;")
# 04: the ambient light added to the surface colour instead of multiplying it.
shadelab_expect_mismatch(ambient_added 04_ambient default ambient.glsl
  "return ambient_color * surface_color;" "return ambient_color + surface_color;")
# 04: the lamp's light not multiplied by the surface (every object lit as if white).
shadelab_expect_mismatch(light_not_multiplied 04_ambient multiply ambient.frag
  "vec3 lit = light * u_surface_color;" "vec3 lit = light;")
# 05: the cosine not clamped, so surfaces facing away subtract light (below the ambient floor).
shadelab_expect_mismatch(diffuse_not_saturated 05_lambert default diffuse.glsl
  "return saturate(dot(normal, to_light)) * radiance" "return dot(normal, to_light) * radiance")
# 05: the light's travel direction used as the direction TO the light (lit from the wrong side).
shadelab_expect_mismatch(light_direction_not_negated 05_lambert two_lights lambert.glsl
  "vec3 to_light = -u_lights[i].direction;" "vec3 to_light = u_lights[i].direction;")
# 05: the per-pixel normal not re-normalised (too dark between the vertices of a coarse sphere).
shadelab_expect_mismatch(per_pixel_not_renormalized 05_lambert per_vertex_vs_per_pixel lambert.frag
  "lambert_shading(normalize(v_normal))" "lambert_shading(v_normal)")
# 06: the light reflected as if L were the incoming direction (the highlight on the wrong side).
shadelab_expect_mismatch(reflect_wrong_sign 06_phong default specular.glsl
  "vec3 reflected = reflect(-to_light, normal);" "vec3 reflected = reflect(to_light, normal);")
# 06: N.V instead of R.V (a highlight that ignores where the light is).
shadelab_expect_mismatch(n_dot_v_instead_of_r_dot_v 06_phong default specular.glsl
  "specular_power(dot(reflected, to_camera), shininess)"
  "specular_power(dot(normal, to_camera), shininess)")
# 06: the half vector not normalised (N.H too large: a huge, blown-out highlight).
shadelab_expect_mismatch(half_vector_not_normalized 06_phong phong_vs_blinn specular.glsl
  "vec3 halfway = safe_normalize(to_light + to_camera);" "vec3 halfway = to_light + to_camera;")
# 06: Blinn-Phong without the 4x exponent (a highlight twice as wide as Phong's).
shadelab_expect_mismatch(blinn_exponent_not_scaled 06_phong blinn_same_exponent specular.glsl
  "u_shininess * u_blinn_exponent_scale" "u_shininess")
# 07: the range curve not clamped, so past the range it grows again (never stays at zero).
shadelab_expect_mismatch(range_not_saturated 07_attenuation range_vs_classic attenuation.glsl
  "saturate(1.0 - (d * d) / (range * range))" "(1.0 - (d * d) / (range * range))")
# 07: the range curve in d instead of d^2 (a linear-looking, too early falloff).
shadelab_expect_mismatch(range_not_squared_distance 07_attenuation range_vs_classic attenuation.glsl
  "(d * d) / (range * range)" "d / range")
# 07: the classic curve's quadratic term in d, not d^2.
shadelab_expect_mismatch(classic_quadratic_linear 07_attenuation range_vs_classic attenuation.glsl
  "quadratic * d * d" "quadratic * d")
# 07: a directional light handled like a positioned one (it has no position: here the origin).
shadelab_expect_mismatch(directional_as_point 07_attenuation default attenuation.glsl
  "light.type == LIGHT_TYPE_DIRECTIONAL) {" "light.type == -1) {")
# 08: the spot's axis compared with L instead of -L (the cone points back at the light).
shadelab_expect_mismatch(spot_axis_reversed 08_point_and_spot_lights spot_cone_edge spot.glsl
  "saturate(dot(-to_light, spot_direction))" "saturate(dot(to_light, spot_direction))")
# 08: the cone's cosine without its falloff exponent (every spot as wide as falloff 1).
shadelab_expect_mismatch(spot_falloff_ignored 08_point_and_spot_lights spot_falloffs spot.glsl
  "return specular_power(cos_angle, spot_falloff);" "return cos_angle;")
# 09: a field in the GLSL struct that C++ does not write: the fields after it and every light
# after the first (the stride grows to 80 bytes) are read from the wrong bytes. (Dropping the
# trailing pad changes no std140 offset, so no image shows it; light_layout_check catches it.)
shadelab_expect_mismatch(extra_glsl_field 09_light_structs many_lights light_block.glsl
  "float linear" "float extra, linear")
# 09: "no range" read as range 0 (light_has_range wrong), so the classic lights go dark.
shadelab_expect_mismatch(range_sign_ignored 09_light_structs many_lights light_block.glsl
  "return light.range >= 0.0;" "return true;")
# 09: the loop stopping one light short (the last light of the buffer never drawn).
shadelab_expect_mismatch(loop_one_short 09_light_structs many_lights
  07_attenuation/attenuation.glsl "i < u_light_count;" "i < u_light_count - 1;")
# 09: the wrong type constant: spots tested as LIGHT_TYPE_POINT, so the cone shapes point lights.
shadelab_expect_mismatch(wrong_type_constant 09_light_structs many_lights
  08_point_and_spot_lights/spot.glsl "light.type == LIGHT_TYPE_SPOT" "light.type == LIGHT_TYPE_POINT")
