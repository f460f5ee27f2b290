// What a host takes from the core besides the contact law itself: the constants and cutoffs of the type
// pairs (type_pairs.hpp), the advised time step (timestep_advice.hpp, physics.md 12.5), the unit words of
// its messages (units.hpp), the inputs of compute_contact for sphere pairs and walls and the history of a
// pair seen from its partner (contact_inputs.hpp), and the divergence guards (guards.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
#include "core/guards.hpp"
#include "core/reduced_stiffness.hpp"
#include "core/settings.hpp"
#include "core/timescales.hpp"
#include "core/timestep_advice.hpp"
#include "core/type_pairs.hpp"
#include "core/units.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

using All = Effects<true, true, true, true, true>;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// printf into a string, for the expected parts of messages (the tests' own, not the core's).
template <class... Args>
std::string fmt(const char* pattern, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

void expect_same(const PairParameters& a, const PairParameters& b, const std::string& what) {
  EXPECT_EQ(a.E_eff, b.E_eff) << what;
  EXPECT_EQ(a.G_eff, b.G_eff) << what;
  EXPECT_EQ(a.w, b.w) << what;
  EXPECT_EQ(a.e, b.e) << what;
  EXPECT_EQ(a.alpha, b.alpha) << what;
  EXPECT_EQ(a.mu, b.mu) << what;
  EXPECT_EQ(a.theta, b.theta) << what;
}

void expect_near(const Vec3& a, const Vec3& b, double tolerance, const std::string& what) {
  EXPECT_LE(norm(a - b), tolerance) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                    << b.y << ", " << b.z << ")";
}

// Three materials of three types, and an explicit material of the pair 1 3.
const Material material_1{1e9, 0.3, 0.03, 0.7, 0.3, 0.01};
const Material material_2{4e10, 0.2, 0.01, 0.4, 0.1, 0.0025};
const Material material_3{7e10, 0.25, 0.05, 0.9, 0.5, 0.02};
const Material material_13{2e10, 0.35, 0.02, 0.5, 0.2, 0.005};

TypePairTable three_types(const ModelSettings& settings) {
  TypePairTable t(3);
  t.set_explicit(1, 1, material_1);
  t.set_explicit(2, 2, material_2);
  t.set_explicit(3, 3, material_3);
  t.set_explicit(3, 1, material_13);  // either order
  t.build(settings);
  return t;
}

// (1.3)
double reduced_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }

}  // namespace

// ---- type pairs ------------------------------------------------------------------------------------

TEST(TypePairs, ExplicitPairsUseTheirOwnMaterialAndUnlikePairsMix) {
  for (DampingRule rule : {DampingRule::exact, DampingRule::marshall}) {
    ModelSettings settings;
    settings.damping_rule = rule;
    const TypePairTable t = three_types(settings);
    EXPECT_EQ(t.ntypes(), 3);
    EXPECT_TRUE(t.is_explicit(1, 3));
    EXPECT_TRUE(t.is_explicit(3, 1));
    EXPECT_FALSE(t.is_explicit(1, 2));
    EXPECT_FALSE(t.is_explicit(2, 3));
    EXPECT_EQ(t.given(1, 3).E, material_13.E);
    // Like pairs: the type's own material.
    expect_same(t.parameters(1, 1), same_material(material_1, rule), "1 1");
    expect_same(t.parameters(2, 2), same_material(material_2, rule), "2 2");
    expect_same(t.parameters(3, 3), same_material(material_3, rule), "3 3");
    // The explicit unlike pair: its own material, not the mix of 1 and 3.
    expect_same(t.parameters(1, 3), same_material(material_13, rule), "1 3");
    expect_same(t.parameters(3, 1), same_material(material_13, rule), "3 1");
    EXPECT_NE(t.parameters(1, 3).E_eff, mix(material_1, material_3, rule).E_eff);
    // Unlike pairs without pair_coeff: D9 mixing of the two like materials, the same both ways.
    expect_same(t.parameters(1, 2), mix(material_1, material_2, rule), "1 2");
    expect_same(t.parameters(2, 1), mix(material_1, material_2, rule), "2 1");
    expect_same(t.parameters(2, 3), mix(material_2, material_3, rule), "2 3");
    expect_same(t.parameters(3, 2), mix(material_2, material_3, rule), "3 2");
    EXPECT_EQ(t.parameters(1, 2).alpha, damping_ratio(std::sqrt(material_1.e * material_2.e), rule));
  }
}

TEST(TypePairs, PerTypeModuliWithPairConstantsMixOnlyTheModuli) {
  // LIGGGHTS's way: E and nu per type, w, e, mu, theta per pair. Pair 1 2 has constants of its own (not the
  // geometric means of the types'); its E and G mix the two types' moduli by (1.4) and (1.5).
  const Material pair_12{0.0, 0.0, 0.017, 0.55, 0.22, 0.004};  // E, nu unused
  for (double lambda : {1.0, 0.01}) {
    ModelSettings settings;
    settings.stiffness_scale = lambda;
    TypePairTable t(2);
    t.set_explicit(1, 1, material_1);
    t.set_explicit(2, 2, material_2);
    t.set_pair_constants(2, 1, pair_12);
    t.build(settings);
    EXPECT_TRUE(t.has_pair_constants(1, 2));
    EXPECT_FALSE(t.is_explicit(1, 2));
    const auto model = [lambda](const Material& m) { return reduced_stiffness_material(m, lambda); };
    Material side_1 = material_1, side_2 = material_2;
    for (Material* m : {&side_1, &side_2})
      m->w = pair_12.w, m->e = pair_12.e, m->mu = pair_12.mu, m->theta = pair_12.theta;
    const PairParameters expected = mix(model(side_1), model(side_2), DampingRule::exact);
    expect_same(t.parameters(1, 2), expected, "1 2");
    expect_same(t.parameters(2, 1), expected, "2 1");
    // the pair's own constants, exactly (D9's mean of a value with itself)
    EXPECT_EQ(t.parameters(1, 2).e, pair_12.e);
    EXPECT_EQ(t.parameters(1, 2).theta, pair_12.theta);
    EXPECT_EQ(t.parameters(1, 2).w, model(pair_12).w);
    EXPECT_NE(t.parameters(1, 2).w, mix(model(material_1), model(material_2), DampingRule::exact).w);
    // and the moduli of the two types, not one type's
    EXPECT_NE(t.parameters(1, 2).E_eff, same_material(model(side_1), DampingRule::exact).E_eff);
    expect_same(t.parameters(1, 1), same_material(model(material_1), DampingRule::exact), "1 1");
    // set_explicit afterwards wins over the pair constants
    t.set_explicit(1, 2, material_13);
    t.build(settings);
    EXPECT_FALSE(t.has_pair_constants(1, 2));
    expect_same(t.parameters(1, 2), same_material(model(material_13), DampingRule::exact), "explicit 1 2");
  }
}

TEST(TypePairs, ReducedStiffnessUsesTheModelMaterialForBoth) {
  for (double lambda : {0.1, 0.001}) {
    ModelSettings settings;
    settings.stiffness_scale = lambda;
    const TypePairTable t = three_types(settings);
    const auto model = [lambda](const Material& m) { return reduced_stiffness_material(m, lambda); };
    expect_same(t.parameters(1, 1), same_material(model(material_1), DampingRule::exact), "1 1");
    expect_same(t.parameters(1, 3), same_material(model(material_13), DampingRule::exact), "explicit 1 3");
    expect_same(t.parameters(1, 2), mix(model(material_1), model(material_2), DampingRule::exact), "mixed 1 2");
    expect_same(t.parameters(2, 3), mix(model(material_2), model(material_3), DampingRule::exact), "mixed 2 3");
    // ... and that is not the physical material.
    EXPECT_NE(t.parameters(1, 2).E_eff, mix(material_1, material_2, DampingRule::exact).E_eff);
    // The table keeps what the user gave.
    EXPECT_EQ(t.given(1, 1).E, material_1.E);
  }
}

TEST(TypePairs, CutoffIsBothRadiiPlusTheBreakDistance) {
  for (BreakRule rule : {BreakRule::neck, BreakRule::pulloff}) {
    ModelSettings settings;
    settings.rules.break_rule = rule;
    const TypePairTable t = three_types(settings);
    const std::vector<double> r = {0.0, 1e-6, 3e-6, 0.5e-6};
    for (int i = 1; i <= 3; ++i)
      for (int j = 1; j <= 3; ++j) {
        const PairParameters& p = t.parameters(i, j);
        const double separation = max_separation(p.E_eff, p.w, reduced_radius(r[i], r[j]), rule);
        EXPECT_GT(separation, 0.0);
        EXPECT_NEAR(break_distance(p, r[i], r[j], settings), separation, 1e-15 * separation) << i << " " << j;
        const double expected = r[i] + r[j] + separation;
        EXPECT_NEAR(t.cutoff(i, j, r, settings), expected, 1e-15 * expected) << i << " " << j;
        EXPECT_GT(t.cutoff(i, j, r, settings), r[i] + r[j]);
        EXPECT_EQ(t.cutoff(i, j, r, settings), t.cutoff(j, i, r, settings));
      }
    // The neck rule breaks at -δ_C (§3, D1): the separation of the worked example, 1.8377 nm.
    if (rule == BreakRule::neck) {
      const std::vector<double> worked = {0.0, 1e-6, 1e-6, 1e-6};
      EXPECT_NEAR(t.cutoff(1, 1, worked, settings) - 2e-6, 1.8377e-9, 1e-13);
    }
  }
}

TEST(TypePairs, UnknownRadiusGivesTheWidestLikePairCutoff) {
  ModelSettings settings;
  const TypePairTable t = three_types(settings);
  const std::vector<double> r = {0.0, 1e-6, 0.0, 2e-6};  // no particle of type 2 known
  double widest = 0.0;
  for (int k : {1, 3}) {
    const PairParameters& p = t.parameters(k, k);
    widest = std::max(widest, 2.0 * r[k] + max_separation(p.E_eff, p.w, 0.5 * r[k], settings.rules.break_rule));
  }
  EXPECT_GT(widest, 4e-6);
  for (int k : {1, 2, 3}) {
    EXPECT_NEAR(t.cutoff(2, k, r, settings), widest, 1e-15 * widest) << k;
    EXPECT_NEAR(t.cutoff(k, 2, r, settings), widest, 1e-15 * widest) << k;
  }
  // The known pairs keep their own cutoff.
  const PairParameters& p13 = t.parameters(1, 3);
  const double own = 3e-6 + max_separation(p13.E_eff, p13.w, reduced_radius(1e-6, 2e-6), settings.rules.break_rule);
  EXPECT_NEAR(t.cutoff(1, 3, r, settings), own, 1e-15 * own);
  EXPECT_EQ(break_distance(p13, 0.0, 2e-6, settings), 0.0);
  EXPECT_EQ(break_distance(p13, 1e-6, -1.0, settings), 0.0);
  // No radius known at all: 0.
  EXPECT_EQ(t.cutoff(1, 2, std::vector<double>(4, 0.0), settings), 0.0);
}

TEST(TypePairs, NoBreakDistanceWithoutAdhesion) {
  ModelSettings settings;
  settings.effects.adhesion = false;
  const TypePairTable t = three_types(settings);
  const std::vector<double> r = {0.0, 1e-6, 3e-6, 0.5e-6};
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) {
      EXPECT_EQ(break_distance(t.parameters(i, j), r[i], r[j], settings), 0.0);
      EXPECT_EQ(t.cutoff(i, j, r, settings), r[i] + r[j]);
    }
  // w = 0 with adhesion on: the Hertz branch, no separation either (D7).
  ModelSettings on;
  TypePairTable dry(1);
  Material m = material_1;
  m.w = 0.0;
  dry.set_explicit(1, 1, m);
  dry.build(on);
  EXPECT_EQ(dry.cutoff(1, 1, {0.0, 1e-6}, on), 2e-6);
}

// ---- timestep advice -------------------------------------------------------------------------------

namespace {

struct Expected {
  double t_c = HUGE_VAL, T0 = HUGE_VAL, T_R = HUGE_VAL, advised = HUGE_VAL;
  int hertz[2] = {0, 0}, oscillation[2] = {0, 0}, rayleigh = 0;
};

// physics.md 12.5 from timescales.hpp directly, for types 1..n whose unlike pairs are all mixed (D9);
// radius <= 0: no particle of that type.
Expected expected_advice(const std::vector<Material>& materials, const std::vector<double>& r,
                         const std::vector<double>& m, double V, const ModelSettings& s) {
  Expected x;
  const int n = static_cast<int>(materials.size()) - 1;
  for (int i = 1; i <= n; ++i) {
    if (!(r[i] > 0.0)) continue;
    const Material mi = reduced_stiffness_material(materials[i], s.stiffness_scale);
    const double rho = m[i] / (4.0 / 3.0 * pi * std::pow(r[i], 3));
    const double T_R = rayleigh_time(r[i], rho, mi.E / (2.0 * (1.0 + mi.nu)), mi.nu);
    if (T_R < x.T_R) x.T_R = T_R, x.rayleigh = i;
    for (int j = i; j <= n; ++j) {
      if (!(r[j] > 0.0)) continue;
      const PairParameters p = mix(mi, reduced_stiffness_material(materials[j], s.stiffness_scale), s.damping_rule);
      const double R = reduced_radius(r[i], r[j]), m_eff = m[i] * m[j] / (m[i] + m[j]);  // (1.3), (1.6)
      const double t_c = hertz_contact_time(p.E_eff, R, m_eff, V);
      if (t_c < x.t_c) x.t_c = t_c, x.hertz[0] = i, x.hertz[1] = j;
      if (s.effects.adhesion && p.w > 0.0) {
        const double T0 = jkr_oscillation_period(p.E_eff, p.w, R, m_eff);
        if (T0 < x.T0) x.T0 = T0, x.oscillation[0] = i, x.oscillation[1] = j;
      }
    }
  }
  x.advised = std::min({x.t_c / 50.0, x.T0 / 50.0, x.T_R / 5.0});
  return x;
}

// Types 1 (the §9.3 worked example) and 2 (stiffer, larger, denser), all pairs mixed.
struct Sample {
  std::vector<Material> materials{Material{}, material_1, material_2};
  std::vector<double> radius{0.0, 1e-6, 5e-6};
  std::vector<double> mass{0.0, sphere_mass(1e-6, 2500.0), sphere_mass(5e-6, 7800.0)};
  TypePairTable table(const ModelSettings& s) const {
    TypePairTable t(static_cast<int>(materials.size()) - 1);
    for (int k = 1; k <= t.ntypes(); ++k) t.set_explicit(k, k, materials[k]);
    t.build(s);
    return t;
  }
  TypeSizes sizes() const {
    TypeSizes z;
    for (std::size_t k = 0; k < radius.size(); ++k) {
      const bool present = k > 0 && radius[k] > 0.0;
      z.min_radius.push_back(present ? radius[k] : HUGE_VAL);
      z.min_mass.push_back(present ? mass[k] : HUGE_VAL);
    }
    return z;
  }
};

void expect_advice(const TimestepAdvice& a, const Expected& x, const std::string& what) {
  ASSERT_TRUE(a.available) << what;
  EXPECT_NEAR(a.hertz_time / x.t_c, 1.0, 1e-14) << what;
  EXPECT_NEAR(a.rayleigh_time / x.T_R, 1.0, 1e-14) << what;
  if (std::isfinite(x.T0)) {
    EXPECT_NEAR(a.oscillation_period / x.T0, 1.0, 1e-14) << what;
  } else {
    EXPECT_EQ(a.oscillation_period, HUGE_VAL) << what;
  }
  EXPECT_NEAR(a.advised / x.advised, 1.0, 1e-14) << what;
  EXPECT_EQ(a.hertz_types[0], x.hertz[0]) << what;
  EXPECT_EQ(a.hertz_types[1], x.hertz[1]) << what;
  EXPECT_EQ(a.oscillation_types[0], x.oscillation[0]) << what;
  EXPECT_EQ(a.oscillation_types[1], x.oscillation[1]) << what;
  EXPECT_EQ(a.rayleigh_type, x.rayleigh) << what;
}

}  // namespace

TEST(TimestepAdvice, FractionsOfTheRule) {
  EXPECT_EQ(contact_time_fraction, 1.0 / 50.0);
  EXPECT_EQ(rayleigh_time_fraction, 1.0 / 5.0);
  EXPECT_EQ(advice_rounding_allowance, 1e-3);
}

TEST(TimestepAdvice, MinimumOfTheThreeTimesForTwoTypes) {
  const Sample sample;
  // Fast impacts: the Hertz time binds; slow ones: T0 (adhesion on) or the Rayleigh time (off).
  struct Case {
    double V;
    bool adhesion;
    double lambda;
    const char* binding;
  };
  const Case cases[] = {{1.0, true, 1.0, "hertz"},         {1e-3, true, 1.0, "oscillation"},
                        {1e-3, false, 1.0, "rayleigh"},    {10.0, false, 1.0, "hertz"},
                        {1e-3, true, 0.01, "oscillation"}, {1e-4, true, 1.0, "oscillation"}};
  for (const Case& c : cases) {
    ModelSettings s;
    s.effects.adhesion = c.adhesion;
    s.stiffness_scale = c.lambda;
    const std::string what = fmt("V = %g, adhesion %d, lambda %g", c.V, int(c.adhesion), c.lambda);
    const TimestepAdvice a = advise_timestep(sample.table(s), s, c.V, sample.sizes());
    const Expected x = expected_advice(sample.materials, sample.radius, sample.mass, c.V, s);
    expect_advice(a, x, what);
    const std::string binding = x.advised == x.t_c / 50.0  ? "hertz"
                                : x.advised == x.T0 / 50.0 ? "oscillation"
                                                           : "rayleigh";
    EXPECT_EQ(binding, c.binding) << what << " (the case is meant to test that term)";
    if (!c.adhesion) {
      EXPECT_EQ(a.oscillation_period, HUGE_VAL) << what;  // T0 absent with adhesion off
      EXPECT_EQ(a.oscillation_types[0], 0);
    }
  }
}

TEST(TimestepAdvice, PicksTheTypesOfTheSmallestTimes) {
  // Type 1 is small and soft, type 2 large and stiff: with the sizes swapped around the other type wins.
  Sample sample;
  ModelSettings s;
  for (int variant = 0; variant < 3; ++variant) {
    if (variant == 1) sample.radius = {0.0, 5e-6, 0.3e-6};
    if (variant == 2) sample.radius = {0.0, 0.2e-6, 20e-6};
    for (int k = 1; k <= 2; ++k) sample.mass[k] = sphere_mass(sample.radius[k], k == 1 ? 2500.0 : 7800.0);
    const TimestepAdvice a = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
    expect_advice(a, expected_advice(sample.materials, sample.radius, sample.mass, 1.0, s), fmt("variant %d", variant));
  }
  // Variant 1 makes type 2 the small one: every time is of type 2 (or its pair with itself).
  sample.radius = {0.0, 5e-6, 0.3e-6};
  for (int k = 1; k <= 2; ++k) sample.mass[k] = sphere_mass(sample.radius[k], k == 1 ? 2500.0 : 7800.0);
  const TimestepAdvice a = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
  EXPECT_EQ(a.rayleigh_type, 2);
  EXPECT_EQ(a.hertz_types[0], 2);
  EXPECT_EQ(a.hertz_types[1], 2);
}

TEST(TimestepAdvice, TypesWithoutParticlesAreLeftOut) {
  Sample sample;
  sample.materials.push_back(Material{1e6, 0.3, 0.3, 0.5, 0.3, 0.01});  // type 3: very soft, none present
  sample.radius.push_back(0.0);
  sample.mass.push_back(0.0);
  ModelSettings s;
  const TimestepAdvice a = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
  expect_advice(a, expected_advice(sample.materials, sample.radius, sample.mass, 1.0, s), "type 3 absent");
  EXPECT_NE(a.rayleigh_type, 3);
  // Only type 2 present.
  sample.radius[1] = 0.0;
  const TimestepAdvice b = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
  expect_advice(b, expected_advice(sample.materials, sample.radius, sample.mass, 1.0, s), "only type 2");
  EXPECT_EQ(b.hertz_types[0], 2);
  EXPECT_EQ(b.hertz_types[1], 2);
  EXPECT_EQ(b.oscillation_types[0], 2);
  EXPECT_EQ(b.rayleigh_type, 2);
}

TEST(TimestepAdvice, NotAvailableWithoutParticles) {
  Sample sample;
  sample.radius = {0.0, 0.0, 0.0};
  ModelSettings s;
  const TimestepAdvice a = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
  EXPECT_FALSE(a.available);
  EXPECT_EQ(a.advised, HUGE_VAL);
  EXPECT_FALSE(a.exceeded_by(1.0));
  EXPECT_FALSE(a.exceeded_by(HUGE_VAL));
  const UnitNames u = unit_names("si");
  EXPECT_EQ(describe(a, 1.0, 1e-9, "jkr/marshall", u),
            "jkr/marshall: no particles yet, characteristic times not reported\n");
  EXPECT_EQ(timestep_warning(a, 1.0, "jkr/marshall", u), "");
}

TEST(TimestepAdvice, ExceededOnlyBeyondTheRoundingAllowance) {
  const Sample sample;
  ModelSettings s;
  const TimestepAdvice a = advise_timestep(sample.table(s), s, 1.0, sample.sizes());
  ASSERT_TRUE(a.available);
  const double edge = a.advised * (1.0 + advice_rounding_allowance);
  EXPECT_FALSE(a.exceeded_by(0.5 * a.advised));
  EXPECT_FALSE(a.exceeded_by(a.advised));
  EXPECT_FALSE(a.exceeded_by(a.advised * (1.0 + 0.999e-3)));
  EXPECT_FALSE(a.exceeded_by(edge));
  EXPECT_TRUE(a.exceeded_by(std::nextafter(edge, HUGE_VAL)));
  EXPECT_TRUE(a.exceeded_by(a.advised * (1.0 + 1.001e-3)));
  EXPECT_TRUE(a.exceeded_by(2.0 * a.advised));
  // The warning says so, with the numbers and the unit.
  const UnitNames u = unit_names("si");
  EXPECT_EQ(timestep_warning(a, a.advised, "jkr/marshall", u), "");
  EXPECT_EQ(timestep_warning(a, edge, "jkr/marshall", u), "");
  const double dt = 2.0 * a.advised;
  const std::string w = timestep_warning(a, dt, "jkr/marshall", u);
  EXPECT_TRUE(contains(w, "jkr/marshall: ")) << w;
  EXPECT_TRUE(contains(w, fmt("timestep %.6g s ", dt))) << w;
  EXPECT_TRUE(contains(w, fmt("use timestep <= %.6g", a.advised))) << w;
  EXPECT_TRUE(contains(w, "physics.md 12.5")) << w;
}

TEST(TimestepAdvice, DescribeReportsTheNumbersInTheRunsUnits) {
  const Sample sample;
  ModelSettings s;
  const double V = 0.25, dt = 1.3e-10;
  const TimestepAdvice a = advise_timestep(sample.table(s), s, V, sample.sizes());
  ASSERT_TRUE(std::isfinite(a.oscillation_period));
  for (const char* style : {"si", "lj"}) {
    const UnitNames u = unit_names(style);
    const std::string text = describe(a, V, dt, "jkr/marshall", u);
    const std::string time = std::string(" ") + u.time;
    EXPECT_EQ(text.rfind("jkr/marshall: characteristic times", 0), 0u) << text;
    EXPECT_TRUE(contains(text, fmt("impact speed %g %s", V, u.speed))) << text;
    EXPECT_TRUE(
        contains(text, fmt("(types %d %d): %.6g%s\n", a.hertz_types[0], a.hertz_types[1], a.hertz_time, time.c_str())))
        << text;
    EXPECT_TRUE(contains(
        text, fmt("JKR oscillation period 6.313 t* (types %d %d):", a.oscillation_types[0], a.oscillation_types[1])))
        << text;
    EXPECT_TRUE(contains(text, fmt("%.6g%s\n", a.oscillation_period, time.c_str()))) << text;
    EXPECT_TRUE(contains(text, fmt("Rayleigh time (type %d):", a.rayleigh_type))) << text;
    EXPECT_TRUE(contains(text, fmt("%.6g%s\n", a.rayleigh_time, time.c_str()))) << text;
    EXPECT_TRUE(contains(text, fmt("min(t_c/50, T0/50, T_R/5) (physics.md 12.5): %.6g%s\n", a.advised, time.c_str())))
        << text;
    EXPECT_TRUE(contains(text, fmt("timestep %.6g%s = %.4g of the advised", dt, time.c_str(), dt / a.advised))) << text;
    if (std::string(style) == "lj") {
      EXPECT_TRUE(contains(text, " tau\n")) << text;
      EXPECT_TRUE(contains(text, "sigma/tau")) << text;
      EXPECT_FALSE(contains(text, " s\n")) << text;
      EXPECT_FALSE(contains(text, "m/s")) << text;
    } else {
      EXPECT_TRUE(contains(text, " s\n")) << text;
      EXPECT_TRUE(contains(text, " m/s ")) << text;
      EXPECT_FALSE(contains(text, "tau")) << text;
    }
  }
  // Without adhesion there is no T0 line.
  s.effects.adhesion = false;
  const TimestepAdvice dry = advise_timestep(sample.table(s), s, V, sample.sizes());
  const std::string text = describe(dry, V, dt, "jkr/marshall", unit_names("si"));
  EXPECT_FALSE(contains(text, "JKR oscillation period")) << text;
  EXPECT_TRUE(contains(text, "Rayleigh time")) << text;
}

// ---- unit names ------------------------------------------------------------------------------------

TEST(Units, WordsOfEachStyleAndReducedUnitsOtherwise) {
  const UnitNames si = unit_names("si");
  EXPECT_STREQ(si.time, "s");
  EXPECT_STREQ(si.length, "m");
  EXPECT_STREQ(si.speed, "m/s");
  EXPECT_STREQ(si.force, "N");
  EXPECT_STREQ(si.torque, "N m");
  EXPECT_STREQ(si.pressure, "Pa");
  EXPECT_STREQ(unit_names("cgs").force, "dyne");
  EXPECT_STREQ(unit_names("micro").time, "us");
  EXPECT_STREQ(unit_names("nano").length, "nm");
  EXPECT_STREQ(unit_names("metal").time, "ps");
  EXPECT_STREQ(unit_names("real").time, "fs");
  for (const char* style : {"lj", "unknown", "", static_cast<const char*>(nullptr)}) {
    const UnitNames u = unit_names(style);
    EXPECT_STREQ(u.time, "tau");
    EXPECT_STREQ(u.length, "sigma");
    EXPECT_STREQ(u.speed, "sigma/tau");
    EXPECT_STREQ(u.force, "epsilon/sigma");
    EXPECT_STREQ(u.torque, "epsilon");
  }
}

TEST(Units, MicroAndNanoForcesAreNamedByTheirBaseUnits) {
  // picogram micrometre / microsecond^2 = 1e-9 N and attogram nanometre / nanosecond^2 = 1e-12 N: not the
  // pN and nN the names once said
  EXPECT_STREQ(unit_names("micro").force, "pg um/us^2");
  EXPECT_STREQ(unit_names("nano").force, "ag nm/ns^2");
}

TEST(Units, OnlyTheElectronStyleIsRefused) {
  for (const char* style : {"si", "cgs", "micro", "nano", "lj", "metal", "real"})
    EXPECT_EQ(unit_style_refusal(style), nullptr) << style;
  ASSERT_NE(unit_style_refusal("electron"), nullptr);
  EXPECT_TRUE(contains(unit_style_refusal("electron"), "Bohr per atomic time unit"));
}

// The same physical pair in SI and in LAMMPS's metal units (length 1e-10 m, time 1e-12 s, mass 1 g/mol,
// energy 1 g/mol A^2/ps^2 / mvv2e, pressure nktv2p energy/volume; update.cpp's factors): the advised time
// step and the pair's constants are the same physical numbers. With the conversion left out, the moduli
// would be taken in bar as if they were eV/A^3 and the masses in g/mol as if they were eV ps^2/A^2.
TEST(Units, MetalUnitsGiveTheSamePhysicsAsSi) {
  const double mvv2e = 1.0364269e-4, nktv2p = 1.6021765e6, ftm2v = 1.0 / mvv2e;
  const double L = 1e-10, T = 1e-12, M = 1e-3 / 6.02214076e23;
  const double energy = M * L * L / (T * T) / mvv2e, force = energy / L, pressure = energy / (L * L * L) / nktv2p;
  const Material si{1e9, 0.3, 0.03, 0.7, 0.3, 0.01};
  const Material metal{si.E / pressure, si.nu, si.w / (energy / (L * L)), si.e, si.mu, si.theta};
  const double radius = 1e-6, mass = 4.0 / 3.0 * pi * radius * radius * radius * 2500.0, V = 0.5;
  ModelSettings s;
  TypeSizes si_sizes{{HUGE_VAL, radius}, {HUGE_VAL, mass}}, metal_sizes{{HUGE_VAL, radius / L}, {HUGE_VAL, mass / M}};
  TypePairTable si_table(1), metal_table(1);
  si_table.set_explicit(1, 1, si);
  metal_table.set_explicit(1, 1, metal);
  metal_table.set_units(unit_conversion(ftm2v, nktv2p));
  si_table.build(s);
  metal_table.build(s);
  EXPECT_NEAR(metal_table.parameters(1, 1).E_eff * force / (L * L) / si_table.parameters(1, 1).E_eff, 1.0, 1e-12);
  const TimestepAdvice a_si = advise_timestep(si_table, s, V, si_sizes);
  const TimestepAdvice a_metal = advise_timestep(metal_table, s, V / (L / T), metal_sizes);
  EXPECT_NEAR(a_metal.hertz_time * T / a_si.hertz_time, 1.0, 1e-12);
  EXPECT_NEAR(a_metal.oscillation_period * T / a_si.oscillation_period, 1.0, 1e-12);
  EXPECT_NEAR(a_metal.rayleigh_time * T / a_si.rayleigh_time, 1.0, 1e-12);
  // the damping of one contact: force at the same physical state, in newtons
  const SphereState si_i{{0, 0, 0}, {0.1, 0, 0}, {0, 0, 0}, radius, mass};
  const SphereState si_j{{2 * radius - 1e-9, 0, 0}, {-0.1, 0, 0}, {0, 0, 0}, radius, mass};
  const UnitConversion u = metal_table.units();
  const SphereState metal_i{si_i.position / L, si_i.velocity / (L / T), {0, 0, 0}, radius / L, u.mass(mass / M)};
  const SphereState metal_j{si_j.position / L, si_j.velocity / (L / T), {0, 0, 0}, radius / L, u.mass(mass / M)};
  double h_si[All::history_size] = {0}, h_metal[All::history_size] = {0};
  const ContactOutput f_si = compute_contact<All>(sphere_pair_input(si_i, si_j, true, 1e-10), si_table.parameters(1, 1),
                                                  s.contact_rules(), h_si, true);
  const ContactOutput f_metal = compute_contact<All>(sphere_pair_input(metal_i, metal_j, true, 1e-10 / T),
                                                     metal_table.parameters(1, 1), s.contact_rules(), h_metal, true);
  EXPECT_NEAR(f_metal.normal_force * force / f_si.normal_force, 1.0, 1e-12);
  EXPECT_GT(std::fabs(f_si.normal_force - compute_contact<Effects<true, false, false, false, false>>(
                                              sphere_pair_input(si_i, si_j, true, 1e-10), si_table.parameters(1, 1),
                                              s.contact_rules(), h_si, false)
                                              .normal_force),
            0.01 * std::fabs(f_si.normal_force));  // damping is a real part of that force
}

// ---- contact inputs --------------------------------------------------------------------------------

TEST(ContactInputs, SpherePairFollowsSection1) {
  std::mt19937_64 rng(101);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    SphereState i, j;
    i.radius = log_uniform(rng, 1e-7, 1e-4);
    j.radius = log_uniform(rng, 1e-7, 1e-4);
    i.mass = sphere_mass(i.radius, 500.0 + 9500.0 * u01(rng));
    j.mass = sphere_mass(j.radius, 500.0 + 9500.0 * u01(rng));
    const Vec3 n = random_unit_vector(rng);
    const double delta = (u01(rng) - 0.3) * std::min(i.radius, j.radius);
    i.position = random_vector(rng, 10.0 * (i.radius + j.radius));
    j.position = i.position + n * (i.radius + j.radius - delta);
    i.velocity = random_vector(rng, 1.0);
    j.velocity = random_vector(rng, 1.0);
    i.omega = random_vector(rng, 1e4);
    j.omega = random_vector(rng, 1e4);
    const bool touching = k % 2 == 0;
    const double dt = 1e-9 * (1.0 + k);
    const ContactInput in = sphere_pair_input(i, j, touching, dt);
    const double scale = i.radius + j.radius;
    // (1.1): unit, from i to j.
    EXPECT_NEAR(norm(in.normal), 1.0, 1e-15) << k;
    EXPECT_LE(norm(in.normal - n), 1e-9) << k;  // up to the rounding of the positions
    const Vec3 d = j.position - i.position;
    const double distance = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    expect_near(in.normal, d / distance, 1e-15, "normal");
    EXPECT_GT(dot(in.normal, j.position - i.position), 0.0);
    // (1.2): δ = r_i + r_j - |x_j - x_i|, > 0 compressed.
    EXPECT_NEAR(in.overlap, i.radius + j.radius - distance, 1e-15 * scale) << k;
    EXPECT_NEAR(in.overlap, delta, 1e-12 * scale) << k;
    // (1.3) and (1.6), in their reciprocal forms.
    EXPECT_NEAR(in.effective_radius * (1.0 / i.radius + 1.0 / j.radius), 1.0, 1e-15) << k;
    EXPECT_NEAR(in.effective_mass * (1.0 / i.mass + 1.0 / j.mass), 1.0, 1e-15) << k;
    EXPECT_EQ(in.radius_i, i.radius);
    EXPECT_EQ(in.radius_j, j.radius);
    EXPECT_EQ(in.relative_velocity.x, i.velocity.x - j.velocity.x);
    EXPECT_EQ(in.relative_velocity.y, i.velocity.y - j.velocity.y);
    EXPECT_EQ(in.relative_velocity.z, i.velocity.z - j.velocity.z);
    EXPECT_EQ(in.omega_i.x, i.omega.x);
    EXPECT_EQ(in.omega_j.z, j.omega.z);
    EXPECT_EQ(in.was_touching, touching);
    EXPECT_EQ(in.dt, dt);
  }
}

TEST(ContactInputs, WallIsASphereOfInfiniteRadiusAndMass) {
  SphereState i;
  i.position = {1.0, 2.0, 3.0};
  i.velocity = {0.1, -0.2, 0.3};
  i.omega = {10.0, 20.0, -30.0};
  i.radius = 1e-6;
  i.mass = 1e-14;
  const Vec3 n{0.0, 0.0, -1.0};
  const Vec3 wall_velocity{0.05, 0.5, -0.01};
  for (bool touching : {false, true}) {
    const ContactInput in = wall_input(i, n, 2e-9, wall_velocity, touching, 1e-10);
    EXPECT_EQ(in.normal.z, -1.0);
    EXPECT_EQ(in.overlap, 2e-9);
    EXPECT_EQ(in.radius_i, i.radius);
    EXPECT_TRUE(std::isfinite(in.radius_j));
    EXPECT_EQ(in.effective_radius, i.radius);  // R = r_i (1.3 with r_j -> inf)
    EXPECT_EQ(in.effective_mass, i.mass);      // m* = m_i (1.6 with m_j -> inf)
    EXPECT_EQ(in.relative_velocity.x, 0.1 - 0.05);
    EXPECT_EQ(in.relative_velocity.y, -0.2 - 0.5);
    EXPECT_EQ(in.relative_velocity.z, 0.3 + 0.01);
    EXPECT_EQ(in.omega_i.y, 20.0);
    EXPECT_EQ(norm2(in.omega_j), 0.0);
    EXPECT_EQ(in.was_touching, touching);
    EXPECT_EQ(in.dt, 1e-10);
  }
  // The limit of sphere_pair_input for a partner ever larger and heavier at rest.
  SphereState big;
  big.radius = 1e6;
  big.mass = 1e30;
  big.position = i.position + n * (i.radius + big.radius - 2e-9);  // n points from the sphere into the wall
  big.velocity = wall_velocity;
  big.omega = {0.0, 0.0, 0.0};
  const ContactInput pair = sphere_pair_input(i, big, true, 1e-10);
  const ContactInput wall = wall_input(i, n, 2e-9, wall_velocity, true, 1e-10);
  EXPECT_NEAR(pair.effective_radius / wall.effective_radius, 1.0, 1e-11);
  EXPECT_NEAR(pair.effective_mass / wall.effective_mass, 1.0, 1e-15);
  expect_near(pair.relative_velocity, wall.relative_velocity, 1e-15, "relative velocity");
}

TEST(ContactInputs, PartnerHistoryFlipsOnlyTheSlidingSpring) {
  for (int bits = 0; bits < 32; ++bits) {
    const EffectFlags f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0};
    dispatch_effects(f, [bits](auto fx) {
      using Fx = decltype(fx);
      HistoryBuffer<Fx> source{}, target{}, expected{};
      for (int k = 0; k <= Fx::history_size; ++k) {
        source[k] = 1.5 + k;
        const bool sliding = Fx::sliding && k >= Fx::sliding_slot && k < Fx::sliding_slot + 3;
        expected[k] = sliding ? -source[k] : source[k];
      }
      target.fill(-99.0);
      history_seen_from_partner<Fx>(source.data(), target.data());
      for (int k = 0; k < Fx::history_size; ++k)
        EXPECT_EQ(target[k], expected[k]) << "effects " << bits << " slot " << k;
      EXPECT_EQ(target[Fx::history_size], -99.0) << "wrote past the history, effects " << bits;
      // Seen from the partner twice: the original.
      HistoryBuffer<Fx> back{};
      history_seen_from_partner<Fx>(target.data(), back.data());
      for (int k = 0; k < Fx::history_size; ++k) EXPECT_EQ(back[k], source[k]) << bits << " " << k;
    });
  }
  // The slots for the full law: ξ_S at 0..2 flips, ξ_R at 3..5 and ξ_Q at 6 do not.
  const double source[All::history_size] = {1, 2, 3, 4, 5, 6, 7};
  double target[All::history_size];
  history_seen_from_partner<All>(source, target);
  const double expected[All::history_size] = {-1, -2, -3, 4, 5, 6, 7};
  for (int k = 0; k < All::history_size; ++k) EXPECT_EQ(target[k], expected[k]) << k;
}

TEST(ContactInputs, HistoryLayoutNamesEverySlotAndItsFlip) {
  // The table the hosts register their per-contact values from: Effects' slot order, names, flips.
  const HistoryLayout all = history_layout(effect_flags<All>());
  ASSERT_EQ(all.size, All::history_size);
  const char* names[] = {"slide_x", "slide_y", "slide_z", "roll_x", "roll_y", "roll_z", "twist", "root"};
  for (int k = 0; k < all.size; ++k) {
    EXPECT_STREQ(all.slots[k].name, names[k]) << k;
    EXPECT_EQ(all.slots[k].flips_for_partner, k < 3) << k;
  }
  EXPECT_EQ(All::rolling_slot, 3);
  EXPECT_EQ(All::twisting_slot, 6);
  EXPECT_EQ(All::root_slot, 7);
  // events exact with damping adds the rate of (4.5) last, a property of the pair (it does not flip)
  using AllExact = Effects<true, true, true, true, true, false, true>;
  const HistoryLayout exact = history_layout(effect_flags<AllExact>(), AllExact::events);
  ASSERT_EQ(exact.size, AllExact::history_size);
  EXPECT_EQ(AllExact::rate_slot, 8);
  EXPECT_STREQ(exact.slots[8].name, "rate");
  EXPECT_FALSE(exact.slots[8].flips_for_partner);
  for (int bits = 0; bits < 32; ++bits) {
    const EffectFlags f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0};
    dispatch_effects(f, [bits](auto fx) {
      using Fx = decltype(fx);
      const HistoryLayout layout = history_layout(effect_flags<Fx>());
      ASSERT_EQ(layout.size, Fx::history_size) << bits;
      for (int k = 0; k < layout.size; ++k) {
        const std::string name = layout.slots[k].name;
        const bool in_sliding = Fx::sliding && k >= Fx::sliding_slot && k < Fx::sliding_slot + 3;
        const bool in_rolling = Fx::rolling && k >= Fx::rolling_slot && k < Fx::rolling_slot + 3;
        EXPECT_EQ(name.rfind("slide_", 0) == 0, in_sliding) << bits << " " << k;
        EXPECT_EQ(name.rfind("roll_", 0) == 0, in_rolling) << bits << " " << k;
        EXPECT_EQ(name == "twist", Fx::twisting && k == Fx::twisting_slot) << bits << " " << k;
        EXPECT_EQ(name == "root", Fx::adhesion && k == Fx::root_slot) << bits << " " << k;
      }
    });
  }
}

namespace {
// One random contact evaluated as (i, j) and as (j, i) with the partner's history, both built by
// sphere_pair_input from the same two spheres. Returns whether the contact was alive.
template <class Fx>
bool check_exchange(std::mt19937_64& rng, int k) {
  const RandomContact c = random_contact(rng);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  SphereState i, j;
  i.radius = c.input.radius_i;
  j.radius = c.input.radius_j;
  const double rho = 500.0 + 9500.0 * u01(rng);
  i.mass = sphere_mass(i.radius, rho);
  j.mass = sphere_mass(j.radius, rho * (0.5 + u01(rng)));
  i.position = random_vector(rng, 10.0 * i.radius);
  j.position = i.position + c.input.normal * (i.radius + j.radius - c.input.overlap);
  i.velocity = random_vector(rng, norm(c.input.relative_velocity));
  j.velocity = i.velocity - c.input.relative_velocity;
  i.omega = c.input.omega_i;
  j.omega = c.input.omega_j;

  const ContactInput in_ij = sphere_pair_input(i, j, c.history.touch, c.input.dt);
  const ContactInput in_ji = sphere_pair_input(j, i, c.history.touch, c.input.dt);
  HistoryBuffer<Fx> h_ij{}, h_ji{};
  to_layout<Fx>(c.history, h_ij.data());
  history_seen_from_partner<Fx>(h_ij.data(), h_ji.data());
  const ContactOutput a = compute_contact<Fx>(in_ij, c.pair, c.rules, h_ij.data());
  const ContactOutput b = compute_contact<Fx>(in_ji, c.pair, c.rules, h_ji.data());
  EXPECT_EQ(a.touching, b.touching) << k;
  if (!a.touching) return false;
  const double fs = std::fabs(a.normal_force) + a.tangential_force;
  const double ts = (i.radius + j.radius) * a.tangential_force + a.rolling_torque + a.twisting_torque;
  expect_near(b.force_i, -a.force_i, 1e-12 * fs, "force on j = -force on i, sample " + std::to_string(k));
  expect_near(b.torque_i, a.torque_j, 1e-12 * ts, "torque on j, sample " + std::to_string(k));
  expect_near(b.torque_j, a.torque_i, 1e-12 * ts, "torque on i, sample " + std::to_string(k));
  EXPECT_NEAR(b.normal_force, a.normal_force, 1e-12 * fs) << k;
  // And the updated history of (j, i), seen from i again, is that of (i, j).
  HistoryBuffer<Fx> back{};
  history_seen_from_partner<Fx>(h_ji.data(), back.data());
  const FullHistory x = from_layout<Fx>(h_ij.data(), true), y = from_layout<Fx>(back.data(), true);
  expect_near(y.sliding, x.sliding, 1e-12 * (norm(x.sliding) + norm(c.history.sliding)), "sliding spring");
  expect_near(y.rolling, x.rolling, 1e-12 * (norm(x.rolling) + norm(c.history.rolling)), "rolling spring");
  EXPECT_NEAR(y.twisting, x.twisting, 1e-12 * (std::fabs(x.twisting) + std::fabs(c.history.twisting))) << k;
  return true;
}
}  // namespace

TEST(ContactInputs, ExchangeOfIAndJGivesOppositeForceAndSwappedTorques) {
  // The physics behind history_seen_from_partner: a host that stores pair i-j as j-i computes the same
  // contact, Newton's third law and the torques of each sphere included.
  std::mt19937_64 rng(202);
  constexpr int samples = 20000;
  int alive = 0;
  for (int k = 0; k < samples; ++k) alive += check_exchange<All>(rng, k);
  EXPECT_GT(alive, samples / 2);
}

TEST(ContactInputs, ExchangeOfIAndJForEveryEffectSet) {
  std::mt19937_64 rng(303);
  for (int bits = 0; bits < 32; ++bits) {
    const EffectFlags f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0};
    const int alive = dispatch_effects(f, [&rng](auto fx) {
      int n = 0;
      for (int k = 0; k < 500; ++k) n += check_exchange<decltype(fx)>(rng, k);
      return n;
    });
    EXPECT_GT(alive, 100) << "effects " << bits;
  }
}

// ---- guards ----------------------------------------------------------------------------------------

TEST(Guards, OverlapBeyondTheSmallerRadius) {
  EXPECT_LT(overlap_beyond_smaller_radius(0.5, 1.0, 2.0), 0.0);
  EXPECT_LT(overlap_beyond_smaller_radius(0.5, 2.0, 1.0), 0.0);
  EXPECT_GT(overlap_beyond_smaller_radius(1.5, 1.0, 2.0), 0.0);
  EXPECT_GT(overlap_beyond_smaller_radius(1.5, 2.0, 1.0), 0.0);
  EXPECT_EQ(overlap_beyond_smaller_radius(1.0, 2.0, 1.0), 0.0);
  EXPECT_EQ(overlap_beyond_smaller_radius(1.5, 1.0, 2.0), 0.5);
  EXPECT_LT(overlap_beyond_smaller_radius(-1e-9, 1e-6, 1e-6), 0.0);  // separated
  EXPECT_TRUE(std::isnan(overlap_beyond_smaller_radius(std::nan(""), 1.0, 2.0)));
}

TEST(Guards, WallOverlapDivergedAtTheCentreAndOnNaN) {
  EXPECT_FALSE(wall_overlap_diverged(0.0, 1e-6));
  EXPECT_FALSE(wall_overlap_diverged(0.5e-6, 1e-6));
  EXPECT_FALSE(wall_overlap_diverged(-1e-3, 1e-6));
  EXPECT_FALSE(wall_overlap_diverged(std::nextafter(1e-6, 0.0), 1e-6));
  EXPECT_TRUE(wall_overlap_diverged(1e-6, 1e-6));  // the centre on the wall
  EXPECT_TRUE(wall_overlap_diverged(2e-6, 1e-6));
  EXPECT_TRUE(wall_overlap_diverged(std::numeric_limits<double>::quiet_NaN(), 1e-6));
  EXPECT_TRUE(wall_overlap_diverged(std::numeric_limits<double>::infinity(), 1e-6));
}

TEST(Guards, FiniteVectors) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(finite(Vec3{0.0, -1e300, 1e-320}));
  EXPECT_FALSE(finite(Vec3{nan, 0.0, 0.0}));
  EXPECT_FALSE(finite(Vec3{0.0, inf, 0.0}));
  EXPECT_FALSE(finite(Vec3{0.0, 0.0, -inf}));
}

TEST(Guards, MessagesNameTheAtomsAndUseTheRunsUnits) {
  const long long tag_i = 12345678901LL, tag_j = 42, step = 9876543210LL;
  const Vec3 f{1.5, std::numeric_limits<double>::quiet_NaN(), -2.0};
  const Vec3 t{0.25, 0.5, 0.75};
  const double dt = 1.25e-9, advised = 3.5e-10;
  for (const char* style : {"si", "lj"}) {
    const UnitNames u = unit_names(style);
    const std::string time = std::string(" ") + u.time, tags = fmt("%lld and %lld", tag_i, tag_j);
    const std::string steps = fmt("step %lld", step);
    const std::string timestep = fmt("timestep %.6g%s", dt, time.c_str());
    const std::string advice = fmt("advised timestep <= %.6g%s", advised, time.c_str());

    std::string m = non_finite_atom_message("jkr/marshall", tag_i, "velocity", f, step, dt, advised, u);
    EXPECT_EQ(m.rfind("jkr/marshall: atom 12345678901 has a non-finite velocity (1.5, ", 0), 0u) << m;
    for (const std::string& part : {steps, timestep, advice}) EXPECT_TRUE(contains(m, part)) << m << " / " << part;

    m = non_finite_contact_message("jkr/marshall", tag_i, tag_j, "force", f, 1e-9, 1.999e-6, 1e-6, 1.5e-6, 0.3, step,
                                   dt, advised, u);
    EXPECT_TRUE(contains(m, "atoms " + tags)) << m;
    for (const std::string& part : {steps, timestep, advice, fmt(" -2) %s,", u.force),
                                    fmt("overlap 1e-09 %s,", u.length), fmt("centre distance 1.999e-06 %s,", u.length),
                                    fmt("radii 1e-06 1.5e-06 %s,", u.length), fmt("relative speed 0.3 %s;", u.speed)})
      EXPECT_TRUE(contains(m, part)) << m << " / " << part;

    m = non_finite_sum_message("jkr/marshall", tag_j, f, t, step, u);
    EXPECT_TRUE(contains(m, "atom 42 ")) << m;
    EXPECT_TRUE(contains(m, steps)) << m;
    EXPECT_TRUE(contains(m, fmt(" -2) %s,", u.force))) << m;
    EXPECT_TRUE(contains(m, fmt("torque (0.25, 0.5, 0.75) %s)", u.torque))) << m;

    m = diverged_overlap_message("jkr/marshall", tag_i, tag_j, 1.2e-6, 1e-6, 7.5, step, dt, advised,
                                 "cause: the test's", u);
    EXPECT_TRUE(contains(m, "atoms " + tags + " overlap by")) << m;
    EXPECT_TRUE(contains(m, "); cause: the test's")) << m;
    for (const std::string& part : {steps, timestep, advice, fmt("overlap by 1.2e-06 %s,", u.length),
                                    fmt("smaller radius 1e-06 %s,", u.length), fmt("speed 7.5 %s;", u.speed)})
      EXPECT_TRUE(contains(m, part)) << m << " / " << part;

    m = wall_non_finite_state_message("fix wall/jkr/marshall", tag_i, Vec3{1.0, 2.0, 3.0}, f, step, dt, u);
    EXPECT_EQ(m.rfind("fix wall/jkr/marshall: atom 12345678901 ", 0), 0u) << m;
    EXPECT_TRUE(contains(m, "x = (1, 2, 3)")) << m;
    EXPECT_TRUE(contains(m, steps)) << m;
    EXPECT_TRUE(contains(m, timestep)) << m;

    m = wall_overlap_message("fix wall/jkr/marshall", tag_j, "zlo", 1.5e-6, 1e-6, "z = -5e-07", step, dt, u);
    EXPECT_TRUE(contains(m, "atom 42 overlaps the zlo wall by")) << m;
    for (const std::string& part :
         {steps, timestep, fmt("by 1.5e-06 %s,", u.length), fmt("radius 1e-06 %s (z = -5e-07)", u.length)})
      EXPECT_TRUE(contains(m, part)) << m << " / " << part;

    m = wall_non_finite_result_message("fix wall/jkr/marshall", tag_j, "zhi", 1e-9, 1e-6, step, dt, u);
    EXPECT_TRUE(contains(m, "atom 42 with the zhi wall")) << m;
    for (const std::string& part :
         {steps, timestep, fmt("overlap 1e-09 %s,", u.length), fmt("radius 1e-06 %s;", u.length)})
      EXPECT_TRUE(contains(m, part)) << m << " / " << part;
  }
}

// The cause of an overlap beyond the smaller radius (issue: say whether the material is too soft for the
// impact or the timestep too large). Equal spheres r = 1 um, rho = 2500, E = 1 GPa, nu = 0.3: the Hertz
// estimate (15 m* v^2 / (16 E* sqrt(R)))^(2/5) reaches r at a few hundred m/s.
TEST(Guards, DeepOverlapCauseNamesTheSoftMaterialOrTheTimestep) {
  const PairParameters p = same_material(Material{1e9, 0.3, 0.03, 0.7, 0.3, 0.01}, DampingRule::exact);
  const double r = 1e-6, m = 4.0 / 3.0 * pi * r * r * r * 2500.0, R = r / 2, m_eff = m / 2;
  const UnitNames u = unit_names("si");
  // the estimate inverts the energy balance: at v it gives delta with (1/2) m* v^2 = (8/15) E sqrt(R) delta^(5/2)
  const double v = 3.0;
  const double d = hertz_max_overlap(p.E_eff, R, m_eff, v);
  EXPECT_NEAR(0.5 * m_eff * v * v, 8.0 / 15.0 * p.E_eff * std::sqrt(R) * std::pow(d, 2.5), 1e-12 * m_eff * v * v);

  const double soft_speed = 5e3;  // the estimate passes r
  ASSERT_GT(hertz_max_overlap(p.E_eff, R, m_eff, soft_speed), r);
  std::string cause = deep_overlap_cause(p, R, m_eff, r, soft_speed, 1e-10, 1e-9, u);
  EXPECT_TRUE(contains(cause, "too soft")) << cause;
  EXPECT_TRUE(contains(cause, "raise Young's modulus")) << cause;
  EXPECT_TRUE(contains(cause, " Pa")) << cause;

  // a slow pair but a timestep 30 times the advice
  cause = deep_overlap_cause(p, R, m_eff, r, 0.5, 3e-8, 1e-9, u);
  EXPECT_FALSE(contains(cause, "too soft")) << cause;
  EXPECT_TRUE(contains(cause, "the timestep 3e-08 s is 30 times the advised 1e-09 s")) << cause;

  // neither: placed that way (slow, and the timestep within the advice)
  cause = deep_overlap_cause(p, R, m_eff, r, 0.01, 1e-10, 1e-9, u);
  EXPECT_TRUE(contains(cause, "placed overlapping")) << cause;
  // both
  cause = deep_overlap_cause(p, R, m_eff, r, soft_speed, 3e-8, 1e-9, u);
  EXPECT_TRUE(contains(cause, "30 times the advised") && contains(cause, "too soft")) << cause;
  EXPECT_EQ(advised_words(HUGE_VAL, u), "no timestep advice yet: no particles when it was last made");
  EXPECT_EQ(advised_words(2e-9, u), "advised timestep <= 2e-09 s");
}
