// Chapter 12: energy. The directional albedo E(v), the integral of f(l, v) (N.L) over the
// hemisphere, is the share of light from every direction that the surface sends towards v: a
// passive surface can never send out more than arrives, so E <= 1 (the white furnace test,
// Heitz 2014). The BRDF is the reference's (reference/microfacet.hpp), in double precision.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "reference/microfacet.hpp"

namespace {

using shadelab::reference::Albedo;
using shadelab::reference::DiffuseWeight;
using shadelab::reference::Material;
using shadelab::reference::Vec3;
using shadelab::reference::directional_albedo;

// 128 x 128 stratified samples per lobe: against 512 x 512 the estimate moved by at most 3e-3
// at N.V = 0.01 and 4e-4 from N.V = 0.1 on, and always downwards (the grazing samples that leave
// the hemisphere are lost, never counted twice), so a bound of 1 needs no slack beyond rounding.
constexpr int kSamples = 128;
constexpr double kRounding = 1e-9;

// The largest E over roughness 0..1, metallic {0, 0.5, 1} and N.V from 0.001 to 1, with a white
// albedo (the worst case: every lobe at its largest).
double largest_albedo(DiffuseWeight weight, Material* where, double* at) {
  double largest = 0.0;
  for (int r = 0; r <= 10; ++r) {
    for (const double metallic : {0.0, 0.5, 1.0}) {
      for (int k = 0; k <= 10; ++k) {
        const double n_dot_v = k == 0 ? 0.001 : k / 10.0;
        const Material m{Vec3(1.0), r / 10.0, metallic, weight};
        const double e = directional_albedo(m, n_dot_v, kSamples).total().x;
        if (e > largest) {
          largest = e;
          *where = m;
          *at = n_dot_v;
        }
      }
    }
  }
  return largest;
}

}  // namespace

TEST_SUITE("12_cook_torrance") {
  TEST_CASE("the directional albedo never exceeds 1") {
    Material where;
    double at = 0.0;
    const double largest = largest_albedo(DiffuseWeight::through_view_and_light, &where, &at);
    std::printf("energy: largest E = %.6f (roughness %.1f, metallic %.1f, N.V %.3f)\n", largest,
                where.roughness, where.metallic, at);
    CHECK(largest <= 1.0 + kRounding);
  }

  TEST_CASE("the one-Fresnel shortcut 1 - F(V.H) breaks energy (so the test can fail)") {
    Material where;
    double at = 0.0;
    const double largest = largest_albedo(DiffuseWeight::half_vector, &where, &at);
    std::printf("energy: with 1 - F(V.H) the largest E = %.6f (roughness %.1f, metallic %.1f, "
                "N.V %.3f)\n",
                largest, where.roughness, where.metallic, at);
    CHECK(largest > 1.5);
  }

  TEST_CASE("a mirror reflects exactly Fresnel's share") {
    // Roughness 0 (alpha at its floor) is a mirror: E_s = F(N.V) with F0 = 0.04.
    for (const double n_dot_v : {1.0, 0.5, 0.2}) {
      const Albedo a = directional_albedo(Material{Vec3(1.0), 0.0, 0.0}, n_dot_v, kSamples);
      const double fresnel = 0.04 + 0.96 * std::pow(1.0 - n_dot_v, 5.0);
      CHECK(a.specular.x == doctest::Approx(fresnel).epsilon(1e-3));
    }
  }

  TEST_CASE("single scattering loses energy at high roughness (white furnace, F0 = 1)") {
    // A white metal (F0 = 1) absorbs nothing, so all that E falls short of 1 is light that
    // single-scattering GGX drops: rays that hit a second microfacet (Kulla and Conty 2017,
    // Filament's energy compensation). The table goes into book/12_cook_torrance.md.
    std::printf("| roughness | 1 - E at N.V = 1 | at N.V = 0.5 | at N.V = 0.1 | average |\n");
    std::printf("|---|---|---|---|---|\n");
    double loss_at_1 = 0.0;
    for (const double roughness : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Material metal{Vec3(1.0), roughness, 1.0};
      // The cosine-weighted average over view directions, 2 * integral of E(mu) mu dmu.
      double average = 0.0;
      const int steps = 32;
      for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        average += 2.0 * directional_albedo(metal, mu, 64).total().x * mu / steps;
      }
      const auto loss = [&](double mu) {
        return 1.0 - directional_albedo(metal, mu, kSamples).total().x;
      };
      std::printf("| %.2f | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", roughness, 100 * loss(1.0),
                  100 * loss(0.5), 100 * loss(0.1), 100 * (1.0 - average));
      if (roughness == 1.0) loss_at_1 = loss(1.0);
      if (roughness == 0.0) CHECK(loss(1.0) < 1e-6);
    }
    CHECK(loss_at_1 > 0.3);
  }
}
