// Material input checks, D9 mixing (1.4)/(1.5) and the damping ratios of D2 ((4.3), (4.4)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/material.hpp"
#include "core/settings.hpp"

using namespace adpack::core;

namespace {
Material good() { return Material{1e9, 0.3, 0.03, 0.7, 0.3, 0.01}; }

std::string bad_keyword(Material m) {
  const char* k = validate(m);
  return k ? std::string(k) : std::string("(accepted)");
}
}  // namespace

TEST(Validate, AcceptsTheSeedDefaultsAndTheBoundaries) {
  EXPECT_EQ(validate(good()), nullptr);
  Material m = good();
  m.w = 0.0;
  m.mu = 0.0;
  m.theta = 0.0;
  m.e = 1.0;
  m.nu = -0.99;
  EXPECT_EQ(validate(m), nullptr);
}

TEST(Validate, NamesTheOffendingKeyword) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    double Material::*member;
    double value;
    const char* keyword;
  } cases[] = {{&Material::E, 0.0, "E"},    {&Material::E, -1e9, "E"},         {&Material::E, nan, "E"},
               {&Material::nu, 0.5, "nu"},  {&Material::nu, -1.0, "nu"},       {&Material::nu, nan, "nu"},
               {&Material::w, -1e-6, "w"},  {&Material::e, 0.0, "e"},          {&Material::e, 1.0001, "e"},
               {&Material::mu, -0.1, "mu"}, {&Material::theta, -0.01, "theta"}};
  for (const auto& c : cases) {
    Material m = good();
    m.*c.member = c.value;
    EXPECT_EQ(bad_keyword(m), c.keyword) << c.keyword << " = " << c.value;
  }
}

TEST(Mix, IdenticalMaterialsGiveTheHalvedPlaneStrainModulus) {
  const Material m = good();
  const PairParameters p = mix(m, m, DampingRule::exact);
  EXPECT_NEAR(p.E_eff, m.E / (2.0 * (1.0 - m.nu * m.nu)), 1e-15 * m.E);  // (1.4)
  EXPECT_NEAR(p.E_eff, 5.4945e8, 1e4);                                   // §9.3 worked example
  const double G = m.E / (2.0 * (1.0 + m.nu));
  EXPECT_NEAR(p.G_eff, G / (2.0 * (2.0 - m.nu)), 1e-15 * m.E);  // (1.5)
  EXPECT_DOUBLE_EQ(p.w, m.w);
  EXPECT_DOUBLE_EQ(p.e, m.e);
  EXPECT_DOUBLE_EQ(p.mu, m.mu);
  EXPECT_DOUBLE_EQ(p.theta, m.theta);
  EXPECT_DOUBLE_EQ(p.alpha, alpha_exact(m.e));
  const PairParameters q = same_material(m, DampingRule::marshall);
  EXPECT_EQ(q.E_eff, p.E_eff);
  EXPECT_DOUBLE_EQ(q.alpha, alpha_marshall(m.e));
}

TEST(Mix, UnlikeMaterialsFollowD9) {
  const Material a{1e9, 0.3, 0.04, 0.9, 0.4, 0.01};
  const Material b{4e10, 0.2, 0.01, 0.4, 0.1, 0.0025};
  const PairParameters p = mix(a, b, DampingRule::exact);
  const double E = 1.0 / ((1 - 0.09) / 1e9 + (1 - 0.04) / 4e10);
  const double Ga = 1e9 / 2.6, Gb = 4e10 / 2.4;
  const double G = 1.0 / ((2 - 0.3) / Ga + (2 - 0.2) / Gb);
  EXPECT_NEAR(p.E_eff / E, 1.0, 1e-14);
  EXPECT_NEAR(p.G_eff / G, 1.0, 1e-14);
  EXPECT_NEAR(p.w, 0.02, 1e-16);
  EXPECT_NEAR(p.e, 0.6, 1e-15);
  EXPECT_NEAR(p.mu, 0.2, 1e-15);
  EXPECT_NEAR(p.theta, 0.005, 1e-17);
  EXPECT_DOUBLE_EQ(p.alpha, alpha_exact(0.6));
  // Symmetric in i, j.
  const PairParameters q = mix(b, a, DampingRule::exact);
  EXPECT_DOUBLE_EQ(q.E_eff, p.E_eff);
  EXPECT_DOUBLE_EQ(q.G_eff, p.G_eff);
}

TEST(DampingRatio, ExactIsZeroAtUnitRestitution) {
  EXPECT_EQ(alpha_exact(1.0), 0.0);
  EXPECT_FALSE(std::signbit(alpha_exact(1.0)));
  EXPECT_EQ(alpha_marshall(1.0), 0.0);
}

TEST(DampingRatio, MatchesTheTableOfSection4) {
  // physics.md §4 table: α_exact and the Tsuji polynomial.
  const double e[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  const double exact[] = {1.3219, 0.8002, 0.4818, 0.2522, 0.0749};
  const double poly[] = {0.9361, 0.5659, 0.3407, 0.1784, 0.0529};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(alpha_exact(e[k]), exact[k], 1e-4) << "e = " << e[k];
    EXPECT_NEAR(alpha_marshall(e[k]), poly[k], 1e-4) << "e = " << e[k];
  }
  // (4.4) in closed form at e = 1/2.
  const double l = std::log(0.5);
  EXPECT_DOUBLE_EQ(alpha_exact(0.5), -std::sqrt(5.0) * l / std::sqrt(l * l + pi * pi));
}
