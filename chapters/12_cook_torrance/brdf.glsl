// Chapter 12: the three factors of the microfacet specular term, D, G (as the visibility V) and
// F. cook_torrance.glsl puts them together; the exercise writes this file.

#define PI 3.14159265358979

// GGX with alpha = 0 is a delta (a perfect mirror: D infinite at N.H = 1, zero elsewhere), which
// a float cannot hold. 0.002 is Filament's floor (Guy and Agopian 2018, roughness 0.045): D's peak
// 1 / (pi alpha^2) is then 8e4 and alpha^4 = 1.6e-11 is still a normal float.
const float kMinAlpha = 0.002;

// [ggx-alpha]
// The "perceptual" roughness of the view files is squared into GGX's alpha (Burley 2012): equal
// steps of roughness then look like equal steps of blur.
float ggx_alpha(float roughness) { return max(roughness * roughness, kMinAlpha); }
// [ggx-alpha]

// [distribution]
// D: how many microfacets face along H, per unit solid angle; the GGX (Trowbridge-Reitz 1975)
// distribution of Walter et al. 2007. At N.H = 1 the denominator is alpha^4, never zero after
// the clamp above.
float D_GGX(float NdotH, float alpha) {
  float a2 = alpha * alpha;
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}
// [distribution]

// [visibility]
// G / (4 (N.L)(N.V)) in one: Smith's masking-shadowing for GGX in Heitz 2014's height-correlated
// form (a facet hidden from the light is likely hidden from the eye too, at the same height),
// which the separable G1(L) G1(V) of Karis 2013 darkens twice. Written over a common denominator,
// the 1 / (N.L)(N.V) cancels: no division by a cosine that goes to 0 at grazing angles. The
// caller passes N.L > 0 and N.V >= kMinNdotV, so the denominator is positive.
float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha) {
  float alpha2 = alpha * alpha;
  float view_term = NdotL * sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2);
  float light_term = NdotV * sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2);
  return 0.5 / (view_term + light_term);
}
// [visibility]

// [fresnel]
// F: the share of light a facet reflects, rising from F0 head-on to 1 at grazing incidence;
// Schlick 1994's approximation. `cosine` is V.H for the specular (the facet's own normal is H).
vec3 F_Schlick(vec3 F0, float cosine) {
  float x = 1.0 - cosine;
  float x2 = x * x;
  return F0 + (1.0 - F0) * (x2 * x2 * x);
}
// [fresnel]
