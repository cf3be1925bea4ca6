#include "reference/microfacet.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// GGX's Lambda for a direction at cos(theta) from the normal; tan^2 = (1 - cos^2) / cos^2.
double ggx_lambda(double cosine, double alpha) {
  const double c2 = cosine * cosine;
  const double tan2 = (1.0 - c2) / c2;
  return 0.5 * (std::sqrt(1.0 + alpha * alpha * tan2) - 1.0);
}

// A tangent frame around n (Duff et al. 2017's branchless orthonormal basis).
void tangent_frame(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = Vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = Vec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace

double ggx_alpha(double roughness) {
  return std::max(roughness * roughness, kMinAlpha);
}

double ggx_distribution(double n_dot_h, double alpha) {
  if (n_dot_h <= 0.0) return 0.0;
  const double a2 = alpha * alpha;
  const double d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

double smith_g2_height_correlated(double n_dot_v, double n_dot_l, double alpha) {
  if (n_dot_v <= 0.0 || n_dot_l <= 0.0) return 0.0;
  return 1.0 / (1.0 + ggx_lambda(n_dot_v, alpha) + ggx_lambda(n_dot_l, alpha));
}

Vec3 schlick_fresnel(const Vec3& f0, double cosine) {
  const double c = std::clamp(cosine, 0.0, 1.0);
  return f0 + (Vec3(1.0) - f0) * std::pow(1.0 - c, 5.0);
}

Vec3 base_reflectance(const Material& m) {
  return glm::mix(Vec3(0.04), m.albedo, m.metallic);
}

BrdfValue cook_torrance_brdf(const Material& m, const Vec3& n, const Vec3& l, const Vec3& v) {
  const double n_dot_l = glm::dot(n, l);
  if (n_dot_l <= 0.0) return {Vec3(0.0), Vec3(0.0)};
  const double n_dot_v = std::max(glm::dot(n, v), kMinNdotV);
  const Vec3 sum = l + v;
  const double length = glm::length(sum);
  // L = -V has no half vector; it only happens with N.L <= 0 or N.V <= 0 (handled above).
  const Vec3 h = length > 1e-150 ? sum / length : n;
  const double alpha = ggx_alpha(m.roughness);
  const Vec3 f = schlick_fresnel(base_reflectance(m), glm::dot(v, h));
  const double d = ggx_distribution(glm::dot(n, h), alpha);
  const double g = smith_g2_height_correlated(n_dot_v, n_dot_l, alpha);
  BrdfValue out;
  out.specular = f * (d * g / (4.0 * n_dot_l * n_dot_v));
  // The diffuse base belongs to the dielectric part (1 - metallic), behind a 4% interface.
  const Vec3 dielectric(0.04);
  const Vec3 transmitted =
      m.diffuse_weight == DiffuseWeight::half_vector
          ? Vec3(1.0) - f
          : (Vec3(1.0) - schlick_fresnel(dielectric, n_dot_l)) *
                (Vec3(1.0) - schlick_fresnel(dielectric, n_dot_v));
  out.diffuse = transmitted * (1.0 - m.metallic) * m.albedo / kPi;
  return out;
}

Albedo directional_albedo(const Material& m, double n_dot_v, int samples) {
  const Vec3 n(0.0, 0.0, 1.0);
  const Vec3 v(std::sqrt(std::max(0.0, 1.0 - n_dot_v * n_dot_v)), 0.0, n_dot_v);
  Vec3 t;
  Vec3 b;
  tangent_frame(n, t, b);
  const double alpha = ggx_alpha(m.roughness);
  Albedo sum{Vec3(0.0), Vec3(0.0)};
  for (int i = 0; i < samples; ++i) {
    for (int j = 0; j < samples; ++j) {
      const double u1 = (i + 0.5) / samples;
      const double u2 = (j + 0.5) / samples;
      const double phi = 2.0 * kPi * u2;
      // Specular: h drawn with density D(h) (N.H) (Walter et al. 2007's sampling of GGX:
      // tan^2(theta_h) = alpha^2 u1 / (1 - u1)), l = the mirror of v about h, whose density
      // is D (N.H) / (4 V.H). f_s (N.L) / pdf(l) = F G2 (V.H) / ((N.V)(N.H)).
      const double cos_h = 1.0 / std::sqrt(1.0 + alpha * alpha * u1 / (1.0 - u1));
      const double sin_h = std::sqrt(std::max(0.0, 1.0 - cos_h * cos_h));
      const Vec3 h = t * (sin_h * std::cos(phi)) + b * (sin_h * std::sin(phi)) + n * cos_h;
      const double v_dot_h = glm::dot(v, h);
      const Vec3 l = 2.0 * v_dot_h * h - v;
      if (v_dot_h > 0.0 && l.z > 0.0) {
        const Vec3 f = schlick_fresnel(base_reflectance(m), v_dot_h);
        const double g = smith_g2_height_correlated(std::max(n_dot_v, kMinNdotV), l.z, alpha);
        sum.specular += f * (g * v_dot_h / (std::max(n_dot_v, kMinNdotV) * cos_h));
      }
      // Diffuse: cosine-weighted l (pdf (N.L) / pi), so f_d (N.L) / pdf = pi f_d.
      const double r = std::sqrt(u1);
      const Vec3 ld = t * (r * std::cos(phi)) + b * (r * std::sin(phi)) +
                      n * std::sqrt(std::max(0.0, 1.0 - u1));
      sum.diffuse += cook_torrance_brdf(m, n, ld, v).diffuse * kPi;
    }
  }
  const double count = static_cast<double>(samples) * samples;
  return {sum.diffuse / count, sum.specular / count};
}

Vec3 reinhard(const Vec3& color) {
  const double luminance = 0.2126 * color.r + 0.7152 * color.g + 0.0722 * color.b;
  return color / (1.0 + luminance);
}

}  // namespace shadelab::reference
