// The numbers of one scene that the host command jkr/marshall/scales exports to a deck (scene_numerics.hpp):
// its keywords and messages, stiffness_scale auto with the critical sticking speeds of physics.md 9.3,
// dt_factor auto, the time step of 12.5 and the JKR scales, against the worked example of §9.3 and against
// the pair style's own advice (timestep_advice.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/scene_numerics.hpp"
#include "core/timestep_advice.hpp"
#include "core/type_pairs.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

using Words = std::vector<std::pair<const char*, const char*>>;

// The worked example of physics.md §9.3 as the collision deck would describe it: two 1 um spheres.
Words worked_example_words(const char* speed = "0.5") {
  static char radius[32], mass[32];
  std::snprintf(radius, sizeof radius, "%.17g", 0.5 * worked_example_radius);
  std::snprintf(mass, sizeof mass, "%.17g", 0.5 * sphere_mass(worked_example_radius, worked_example_density));
  return {{"E", "1e9"},
          {"nu", "0.3"},
          {"w", "0.03"},
          {"e", "0.7"},
          {"mu", "0.3"},
          {"theta", "0.01"},
          {"pair_radius", radius},
          {"pair_mass", mass},
          {"smallest_radius", "1e-6"},
          {"density", "2500"},
          {"impact_speed", speed}};
}

// Every word offered as the host command does; the first rejected word's message, or "" and the input.
std::string read(const Words& words, SceneInput& input) {
  for (const auto& [keyword, value] : words) {
    const KeywordResult r = parse_scene_keyword(keyword, value, input);
    if (r.used == 0) return std::string("unknown keyword ") + keyword;
    if (!r.ok()) return r.error;
  }
  return check_scene(input);
}

SceneNumerics evaluate(Words words, const Words& extra = {}) {
  for (const auto& w : extra) words.push_back(w);
  SceneInput input;
  const std::string problem = read(words, input);
  EXPECT_EQ(problem, "");
  return evaluate_scene(input, UnitConversion{});
}

std::string problem_of(Words words, const Words& extra) {
  for (const auto& w : extra) words.push_back(w);
  SceneInput input;
  return read(words, input);
}

double v_star_of_worked_example() {
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  return characteristic_velocity(p.E_eff, p.w, 0.5 * worked_example_radius,
                                 0.5 * sphere_mass(worked_example_radius, worked_example_density));
}

}  // namespace

// ---- physics.md 9.3 table ------------------------------------------------------------------------------

TEST(StickingSpeed, TablePointsAndLinearInterpolation) {
  EXPECT_EQ(critical_sticking_speed_ratio(0.7, DampingRule::exact), 3.3628);
  EXPECT_EQ(critical_sticking_speed_ratio(0.9, DampingRule::exact), 1.9040);
  EXPECT_EQ(critical_sticking_speed_ratio(1.0, DampingRule::exact), 1.3678);
  EXPECT_EQ(critical_sticking_speed_ratio(0.7, DampingRule::marshall), 2.7099);
  EXPECT_EQ(critical_sticking_speed_ratio(0.3, DampingRule::marshall), 7.4149);
  // halfway between 0.5 and 0.7, and between 0.95 and 0.99
  EXPECT_NEAR(critical_sticking_speed_ratio(0.6, DampingRule::exact), 0.5 * (6.0572 + 3.3628), 1e-12);
  EXPECT_NEAR(critical_sticking_speed_ratio(0.97, DampingRule::exact), 0.5 * (1.6264 + 1.4184), 1e-12);
  // below the table: its first point (a lower bound there)
  EXPECT_EQ(critical_sticking_speed_ratio(0.1, DampingRule::exact), 13.0107);
  // undamped: (9.4), 1.367847 v*, to the table's 4 decimals
  EXPECT_NEAR(critical_sticking_speed_ratio(1.0, DampingRule::exact), 1.367847, 1e-4);
  // the exact rule damps more than Tsuji's polynomial with m* (physics.md §4): it sticks at higher speeds
  for (double e : {0.3, 0.5, 0.8, 0.95, 0.99})
    EXPECT_GT(critical_sticking_speed_ratio(e, DampingRule::exact),
              critical_sticking_speed_ratio(e, DampingRule::marshall))
        << e;
}

// ---- keywords -------------------------------------------------------------------------------------------

TEST(SceneKeywords, TheWorkedExampleReadsAndDefaultsAreTheRule) {
  SceneInput input;
  ASSERT_EQ(read(worked_example_words(), input), "");
  EXPECT_EQ(input.material.values.E, 1e9);
  EXPECT_EQ(input.style.impact_speed, 0.5);
  EXPECT_EQ(input.dt_factor, 0.02);
  EXPECT_FALSE(input.dt_factor_auto);
  EXPECT_FALSE(input.stiffness_auto);
  EXPECT_EQ(input.style.model.stiffness_scale, 1.0);
  // the pair style's keywords pass through
  ASSERT_EQ(read({{"damping", "marshall"}, {"break", "pulloff"}, {"twist_limit", "0.5"}}, input), "");
  EXPECT_EQ(input.style.model.damping_rule, DampingRule::marshall);
  EXPECT_EQ(input.style.model.rules.twist_coeff, 0.5);
}

TEST(SceneKeywords, AutoIsAutoOrMinusOne) {
  for (const char* word : {"auto", "-1"}) {
    SceneInput input;
    ASSERT_EQ(read({{"stiffness_scale", word}, {"dt_factor", word}}, input),
              "missing material keyword E "
              "(needs E, nu, w, e, mu, theta)");
    EXPECT_TRUE(input.stiffness_auto) << word;
    EXPECT_TRUE(input.dt_factor_auto) << word;
    // a later number wins
    ASSERT_TRUE(parse_scene_keyword("stiffness_scale", "0.1", input).ok());
    ASSERT_TRUE(parse_scene_keyword("dt_factor", "0.01", input).ok());
    EXPECT_FALSE(input.stiffness_auto);
    EXPECT_FALSE(input.dt_factor_auto);
    EXPECT_EQ(input.style.model.stiffness_scale, 0.1);
    EXPECT_EQ(input.dt_factor, 0.01);
  }
}

TEST(SceneKeywords, BadValuesNameTheKeywordAndTheValue) {
  const struct {
    Words words;
    const char* message;
  } bad[] = {
      {{{"pair_radius", "-1e-6"}},
       "pair_radius = -1e-6 must be > 0 (the effective radius R of the stiffest pair, 1/R = 1/r_i + 1/r_j)"},
      {{{"pair_mass", "nan"}}, "pair_mass = nan must be > 0 (the reduced mass m* of the stiffest pair)"},
      {{{"density", "0"}}, "density = 0 must be > 0 (the particle density)"},
      {{{"smallest_radius", "inf"}},
       "smallest_radius = inf must be > 0 (the smallest particle radius, of the "
       "Rayleigh time)"},
      {{{"stick_mass", "1e-15x"}}, "keyword stick_mass expects a number, not '1e-15x'"},
      {{{"dt_factor", "0"}}, "dt_factor = 0 must be > 0 (the time step over min(t_c, T0, 10 T_R); or auto)"},
      {{{"dt_factor", "-0.5"}}, "dt_factor = -0.5 must be > 0 (the time step over min(t_c, T0, 10 T_R); or auto)"},
      {{{"stiffness_scale", "2"}}, "stiffness_scale = 2 must be in (0, 1] (1 = the physical material)"},
      {{{"impact_speed", "0"}}, "impact_speed = 0 must be > 0"},
      {{{"e", "1.5"}}, "e = 1.5 is out of range (needs 0 < e <= 1)"},
      {{{"pair_radius", nullptr}}, "keyword pair_radius needs a value"},
      {{{"dt_factor", nullptr}}, "keyword dt_factor needs a value"},
      {{{"radius", "1e-6"}}, "unknown keyword radius"},
  };
  for (const auto& b : bad) EXPECT_EQ(problem_of(worked_example_words(), b.words), b.message);
}

TEST(SceneKeywords, MissingAndInconsistentInputIsNamed) {
  Words without_speed = worked_example_words();
  without_speed.pop_back();
  EXPECT_EQ(problem_of(without_speed, {}),
            "missing keyword impact_speed (the relative normal speed of the scene's impacts, of the Hertz time)");
  Words without_density = worked_example_words();
  without_density.erase(without_density.begin() + 9);
  EXPECT_EQ(problem_of(without_density, {}),
            "missing keyword density (needs pair_radius, pair_mass, smallest_radius, density and impact_speed)");
  Words without_theta = worked_example_words();
  without_theta.erase(without_theta.begin() + 5);
  EXPECT_EQ(problem_of(without_theta, {}), "missing material keyword theta (needs E, nu, w, e, mu, theta)");
  EXPECT_EQ(problem_of(worked_example_words(), {{"stick_radius", "1e-6"}}),
            "stick_radius and stick_mass go together (the pair most prone to bounce; both, or neither for the "
            "stiffest pair)");
  EXPECT_EQ(problem_of(worked_example_words(), {{"stiffness_scale", "auto"}, {"break", "pulloff"}}),
            "stiffness_scale auto decides by the critical sticking speed of physics.md 9.3, which is known for "
            "break neck only; give stiffness_scale a number with break pulloff");
  // without adhesion auto has nothing to decide, and pulloff is fine
  EXPECT_EQ(problem_of(worked_example_words(), {{"stiffness_scale", "auto"}, {"break", "pulloff"}, {"w", "0"}}), "");
}

// ---- the numbers ----------------------------------------------------------------------------------------

TEST(SceneNumbers, TheWorkedExampleOfSection9) {
  const SceneNumerics n = evaluate(worked_example_words());
  // physics.md §9.3: E = 5.4945e8 Pa, F_C = 7.0686e-8 N, a0 = 5.7787e-8 m, delta_C = 1.8377e-9 m, v* = 0.15751 m/s
  EXPECT_NEAR(n.E_eff / 5.4945e8, 1.0, 1e-4);
  EXPECT_NEAR(n.F_C / 7.0686e-8, 1.0, 1e-4);
  EXPECT_NEAR(n.a0 / 5.7787e-8, 1.0, 1e-4);
  EXPECT_NEAR(n.delta_C / 1.8377e-9, 1.0, 1e-4);
  EXPECT_NEAR(n.v_star / 0.15751, 1.0, 1e-4);
  EXPECT_NEAR(n.v_star * n.t_star / n.delta_C, 1.0, 1e-14);
  // T0 = 6.313 t* (9.6); T_R = 8.7e-9 s (12.5); t_c(1 m/s) = 3.2e-8 s, so at 0.5 m/s 2^(1/5) longer (9.5)
  EXPECT_NEAR(n.oscillation_period / n.t_star, 6.31300, 1e-5);
  EXPECT_NEAR(n.rayleigh_time, 8.7e-9, 0.05e-9);
  EXPECT_NEAR(n.hertz_time / (3.2e-8 * std::pow(2.0, 0.2)), 1.0, 0.02);
  // the physical material is the model material at lambda = 1
  EXPECT_EQ(n.stiffness_scale, 1.0);
  EXPECT_EQ(n.model_material.E, 1e9);
  EXPECT_EQ(n.oscillation_period_physical, n.oscillation_period);
  EXPECT_EQ(n.hertz_time_physical, n.hertz_time);
  // the time step: 0.02 min(t_c, T0, 10 T_R) (t_c binds at 0.5 m/s: 3.7e-8 s against 7.4e-8 and 8.7e-8 s),
  // and V dt / delta_C
  EXPECT_NEAR(n.dt / (0.02 * n.hertz_time), 1.0, 1e-15);
  EXPECT_LT(n.hertz_time, n.oscillation_period);
  EXPECT_LT(n.hertz_time, 10.0 * n.rayleigh_time);
  EXPECT_EQ(n.dt_advised, n.dt);
  EXPECT_NEAR(n.jump_ratio, 0.5 * n.dt / n.delta_C, 1e-15);
  // V_cr of the physical material at e = 0.7: 3.3628 v* (9.3), 0.530 m/s
  EXPECT_NEAR(n.critical_sticking_speed, 3.3628 * v_star_of_worked_example(), 1e-15);
  EXPECT_NEAR(n.critical_sticking_speed, 0.5297, 1e-4);
}

TEST(SceneNumbers, TheTimeStepIsThePairStylesAdviceAtTheRulesFactor) {
  // The pair style's advice over the same spheres (one type, equal spheres): the command's dt_advised and its
  // dt at dt_factor 0.02 are that number, bit for bit up to the order of two multiplications.
  for (const char* speed : {"0.5", "5", "1e-4"}) {
    const SceneNumerics n = evaluate(worked_example_words(speed));
    ModelSettings s;
    TypePairTable t(1);
    t.set_explicit(1, 1, worked_example_material(0.7));
    t.build(s);
    const double mass = sphere_mass(worked_example_radius, worked_example_density);
    const TimestepAdvice a =
        advise_timestep(t, s, std::stod(speed), TypeSizes{{HUGE_VAL, worked_example_radius}, {HUGE_VAL, mass}});
    EXPECT_NEAR(n.dt_advised / a.advised, 1.0, 1e-14) << speed;
    EXPECT_NEAR(n.dt / a.advised, 1.0, 1e-14) << speed;
    EXPECT_NEAR(n.hertz_time / a.hertz_time, 1.0, 1e-14) << speed;
    EXPECT_NEAR(n.oscillation_period / a.oscillation_period, 1.0, 1e-14) << speed;
    EXPECT_NEAR(n.rayleigh_time / a.rayleigh_time, 1.0, 1e-14) << speed;
    // which one binds: fast impacts t_c, slow ones T0
    const double binding = std::fmin(std::fmin(n.hertz_time, n.oscillation_period), 10 * n.rayleigh_time);
    if (std::string(speed) == "5") { EXPECT_EQ(binding, n.hertz_time); }
    if (std::string(speed) == "1e-4") { EXPECT_EQ(binding, n.oscillation_period); }
  }
}

TEST(SceneNumbers, StiffnessAutoReducesWhereImpactsStick) {
  const double V_cr = 3.3628 * v_star_of_worked_example();  // 0.530 m/s
  const SceneNumerics sticks = evaluate(worked_example_words("0.5"), {{"stiffness_scale", "auto"}});
  EXPECT_TRUE(sticks.stiffness_auto);
  EXPECT_EQ(sticks.stiffness_scale, 0.01);
  EXPECT_NEAR(sticks.critical_sticking_speed / V_cr, 1.0, 1e-15);
  const SceneNumerics bounces = evaluate(worked_example_words("0.6"), {{"stiffness_scale", "auto"}});
  EXPECT_EQ(bounces.stiffness_scale, 1.0);
  // the model material of lambda = 0.01 and what it keeps: v*, and T0 of the physical material
  EXPECT_NEAR(sticks.model_material.E, 1e7, 1e-6);
  EXPECT_NEAR(sticks.model_material.w / (0.03 * std::pow(0.01, 0.4)), 1.0, 1e-15);
  EXPECT_NEAR(sticks.model_material.mu / (0.3 * std::pow(0.01, -0.4)), 1.0, 1e-15);
  EXPECT_NEAR(sticks.twist_limit_model / (3 * pi / 16 * std::pow(0.01, 0.2)), 1.0, 1e-15);
  const SceneNumerics physical = evaluate(worked_example_words("0.5"));
  EXPECT_NEAR(sticks.v_star / physical.v_star, 1.0, 1e-14);
  EXPECT_NEAR(sticks.t_star / physical.t_star, std::pow(0.01, -0.4), 1e-13);
  EXPECT_NEAR(sticks.oscillation_period_physical / physical.oscillation_period, 1.0, 1e-15);
  EXPECT_NEAR(sticks.hertz_time_physical / physical.hertz_time, 1.0, 1e-15);
  EXPECT_NEAR(sticks.oscillation_period * std::pow(0.01, 0.4) / physical.oscillation_period, 1.0, 1e-13);
  // the pair most prone to bounce decides: two 2 um spheres (V_cr ~ (R^4 / m*^3)^(1/6) ~ r^(-5/6)) bounce
  const double mass_2um = 0.5 * sphere_mass(2e-6, 2500.0);
  char mass[32];
  std::snprintf(mass, sizeof mass, "%.17g", mass_2um);
  const SceneNumerics large = evaluate(worked_example_words("0.5"),
                                       {{"stiffness_scale", "auto"}, {"stick_radius", "1e-6"}, {"stick_mass", mass}});
  EXPECT_EQ(large.stiffness_scale, 1.0);
  // the reach of that pair: delta_C ~ R^(1/3) (2.5)
  EXPECT_NEAR(large.delta_C_stick / large.delta_C, std::cbrt(2.0), 1e-14);
  EXPECT_EQ(sticks.delta_C_stick, sticks.delta_C);
  EXPECT_LT(large.critical_sticking_speed, 0.5);
  // the table's e is that of the damping in force: undamped, 1.3678 v* (0.215 m/s) and the impact bounces
  const SceneNumerics undamped =
      evaluate(worked_example_words("0.3"), {{"stiffness_scale", "auto"}, {"damping", "off"}});
  EXPECT_NEAR(undamped.critical_sticking_speed / (1.3678 * v_star_of_worked_example()), 1.0, 1e-15);
  EXPECT_EQ(undamped.stiffness_scale, 1.0);
  // no adhesion: nothing to reduce, and no V_cr
  for (const Words& off : {Words{{"w", "0"}}, Words{{"adhesion", "off"}}}) {
    Words extra = off;
    extra.push_back({"stiffness_scale", "auto"});
    const SceneNumerics n = evaluate(worked_example_words("0.1"), extra);
    EXPECT_EQ(n.stiffness_scale, 1.0);
    EXPECT_EQ(n.critical_sticking_speed, 0.0);
    EXPECT_FALSE(n.jkr);
    EXPECT_EQ(n.oscillation_period, HUGE_VAL);
    EXPECT_EQ(n.F_C, 0.0);
    EXPECT_EQ(n.jump_ratio, 0.0);
  }
}

TEST(SceneNumbers, DtFactorAutoIsTheRuleWithTheReducedModelAndCoarserWithout) {
  EXPECT_EQ(auto_dt_factor(0.01), 0.02);
  EXPECT_EQ(auto_dt_factor(0.999), 0.02);
  EXPECT_EQ(auto_dt_factor(1.0), 0.05);
  const SceneNumerics reduced =
      evaluate(worked_example_words("0.5"), {{"stiffness_scale", "auto"}, {"dt_factor", "auto"}});
  EXPECT_EQ(reduced.dt_factor, 0.02);
  EXPECT_TRUE(reduced.dt_factor_auto);
  EXPECT_EQ(reduced.dt, reduced.dt_advised);
  const SceneNumerics physical =
      evaluate(worked_example_words("0.6"), {{"stiffness_scale", "auto"}, {"dt_factor", "auto"}});
  EXPECT_EQ(physical.dt_factor, 0.05);
  EXPECT_NEAR(physical.dt / physical.dt_advised, 2.5, 1e-15);
  const SceneNumerics given = evaluate(worked_example_words("0.6"), {{"dt_factor", "0.003"}});
  EXPECT_FALSE(given.dt_factor_auto);
  EXPECT_NEAR(given.dt / given.dt_advised, 0.15, 1e-15);
}

TEST(SceneNumbers, EqualSpheresComeFromTheirRadii) {
  // without pair_radius and pair_mass the stiffest pair is two spheres of smallest_radius; largest_radius makes
  // the pair most prone to bounce two of the largest: a deck passes radii, not R and m* (1.3), (1.6)
  Words radii_only = worked_example_words();
  radii_only.erase(radii_only.begin() + 6, radii_only.begin() + 8);  // pair_radius, pair_mass
  const SceneNumerics given = evaluate(worked_example_words());
  const SceneNumerics from_radius = evaluate(radii_only);
  EXPECT_EQ(from_radius.pair.radius, 0.5 * worked_example_radius);
  EXPECT_NEAR(from_radius.pair.mass / (0.5 * sphere_mass(worked_example_radius, worked_example_density)), 1.0, 1e-15);
  EXPECT_NEAR(from_radius.dt / given.dt, 1.0, 1e-15);
  EXPECT_NEAR(from_radius.F_C / given.F_C, 1.0, 1e-15);
  EXPECT_EQ(from_radius.stick.radius, from_radius.pair.radius);  // one pair of both for equal spheres
  const SceneNumerics sized = evaluate(radii_only, {{"largest_radius", "2e-6"}, {"stiffness_scale", "auto"}});
  EXPECT_EQ(sized.stick.radius, 1e-6);
  EXPECT_NEAR(sized.stick.mass / (0.5 * sphere_mass(2e-6, 2500.0)), 1.0, 1e-15);
  EXPECT_EQ(sized.stiffness_scale, 1.0);  // two 2 um spheres bounce at 0.5 m/s (as with stick_radius above)
  EXPECT_NEAR(sized.delta_C_stick / sized.delta_C, std::cbrt(2.0), 1e-14);
  EXPECT_NEAR(sized.dt / given.dt, 1.0, 1e-15);  // the time step stays the smallest spheres'
  const std::vector<SceneVariable> vars = scene_variables(sized);
  const auto value = [&vars](const std::string& name) {
    for (const SceneVariable& v : vars)
      if (name == v.name) return v.value;
    ADD_FAILURE() << "no variable " << name;
    return 0.0;
  };
  EXPECT_EQ(value("R_eff"), sized.pair.radius);
  EXPECT_EQ(value("m_eff"), sized.pair.mass);
  EXPECT_EQ(value("R_stick"), 1e-6);
  EXPECT_EQ(value("m_stick"), sized.stick.mass);
  EXPECT_EQ(problem_of(radii_only, {{"pair_radius", "5e-7"}}),
            "pair_radius and pair_mass go together (the stiffest pair; both, or neither for two spheres of "
            "smallest_radius)");
  EXPECT_EQ(problem_of(radii_only, {{"largest_radius", "5e-7"}}),
            "largest_radius = 5e-07 is below smallest_radius = 1e-06");
  EXPECT_EQ(problem_of(radii_only, {{"largest_radius", "-1"}}),
            "largest_radius = -1 must be > 0 (the largest particle radius, of the pair most prone to bounce)");
}

TEST(SceneNumbers, TheImpactSimilarityScalesBodyForcesAndTheSettlingPeriod) {
  const double lambda = 0.01, force = std::pow(lambda, 0.4);
  const SceneNumerics physical = evaluate(worked_example_words());
  const SceneNumerics quasistatic = evaluate(worked_example_words(), {{"stiffness_scale", "0.01"}});
  const SceneNumerics impact =
      evaluate(worked_example_words(), {{"stiffness_scale", "0.01"}, {"stiffness_similarity", "impact"}});
  // body forces: 1 (exactly: a deck's gravity stays the given one) or lambda^(2/5), as every contact force
  EXPECT_EQ(physical.external_force_factor, 1.0);
  EXPECT_EQ(quasistatic.external_force_factor, 1.0);
  EXPECT_NEAR(impact.external_force_factor / force, 1.0, 1e-15);
  EXPECT_NEAR(impact.F_C / physical.F_C, force, 1e-13);
  // the model material: impact keeps mu and widens theta by lambda^(-2/5); quasistatic the reverse
  EXPECT_NEAR(impact.model_material.mu / 0.3, 1.0, 1e-15);
  EXPECT_NEAR(impact.model_material.theta / (0.01 / force), 1.0, 1e-15);
  EXPECT_NEAR(quasistatic.model_material.mu / (0.3 / force), 1.0, 1e-15);
  EXPECT_EQ(quasistatic.model_material.theta, 0.01);
  // the settling hold's period: T0 of the physical material (quasistatic: physical rolling springs), of the
  // model (impact: every contact time lambda^(-2/5) longer); without adhesion 2 t_c of the same
  EXPECT_EQ(physical.rocking_period, physical.oscillation_period);
  EXPECT_EQ(quasistatic.rocking_period, quasistatic.oscillation_period_physical);
  EXPECT_NEAR(quasistatic.rocking_period / physical.oscillation_period, 1.0, 1e-15);
  EXPECT_EQ(impact.rocking_period, impact.oscillation_period);
  EXPECT_NEAR(impact.rocking_period / physical.oscillation_period, 1.0 / force, 1e-13);
  const SceneNumerics hertz_q = evaluate(worked_example_words(), {{"stiffness_scale", "0.01"}, {"w", "0"}});
  const SceneNumerics hertz_i =
      evaluate(worked_example_words(), {{"stiffness_scale", "0.01"}, {"w", "0"}, {"stiffness_similarity", "impact"}});
  EXPECT_EQ(hertz_q.rocking_period, 2.0 * hertz_q.hertz_time_physical);
  EXPECT_EQ(hertz_i.rocking_period, 2.0 * hertz_i.hertz_time);
  // the largest Hertz overlap of the impact, the pair style's guard estimate, of the model material
  EXPECT_NEAR(impact.hertz_overlap / hertz_max_overlap(impact.E_eff, impact.pair.radius, impact.pair.mass, 0.5), 1.0,
              1e-15);
  EXPECT_LT(physical.hertz_overlap, 0.1 * worked_example_radius);
}

TEST(SceneNumbers, ExportedVariablesCarryTheNumbersAndAPrintableAbsentPeriod) {
  const SceneNumerics n = evaluate(worked_example_words(), {{"stiffness_scale", "auto"}});
  const std::vector<SceneVariable> vars = scene_variables(n);
  const auto value = [&vars](const std::string& name) {
    for (const SceneVariable& v : vars)
      if (name == v.name) return v.value;
    ADD_FAILURE() << "no variable " << name;
    return 0.0;
  };
  EXPECT_EQ(value("stiffness_scale"), 0.01);
  EXPECT_EQ(value("F_C"), n.F_C);
  EXPECT_EQ(value("delta_C"), n.delta_C);
  EXPECT_EQ(value("v_star"), n.v_star);
  EXPECT_EQ(value("T_jkr"), n.oscillation_period);
  EXPECT_EQ(value("t_hertz"), n.hertz_time);
  EXPECT_EQ(value("T_rayleigh"), n.rayleigh_time);
  EXPECT_EQ(value("dt"), n.dt);
  EXPECT_EQ(value("V_cr"), n.critical_sticking_speed);
  EXPECT_EQ(value("E_m"), n.model_material.E);
  for (const SceneVariable& v : vars) EXPECT_TRUE(std::isfinite(v.value)) << v.name;
  const std::vector<SceneRule> rules = scene_rules(n);
  ASSERT_EQ(rules.size(), 2u);
  EXPECT_STREQ(rules[0].name, "stiffness_rule");
  EXPECT_STREQ(rules[0].value, "auto");
  EXPECT_STREQ(rules[1].value, "given");
  // without adhesion T0 does not exist: 1e300, not inf (a variable must read it back)
  const SceneNumerics hertz = evaluate(worked_example_words(), {{"adhesion", "off"}});
  for (const SceneVariable& v : scene_variables(hertz))
    if (std::string(v.name) == "T_jkr" || std::string(v.name) == "T_jkr_physical") { EXPECT_EQ(v.value, 1e300); }
  EXPECT_EQ(hertz.dt, 0.02 * hertz.hertz_time);  // T0 drops out of the rule
}

TEST(SceneNumbers, MetalUnitsGiveTheSameTimesAsSi) {
  // As tests/core/test_host_rules.cpp's Units test: the same scene in LAMMPS's metal units (length 1e-10 m,
  // time 1e-12 s, mass 1 g/mol; ftm2v = 1/mvv2e, nktv2p) gives the same physical times and lengths.
  const double mvv2e = 1.0364269e-4, nktv2p = 1.6021765e6, ftm2v = 1.0 / mvv2e;
  const double L = 1e-10, T = 1e-12, M = 1e-3 / 6.02214076e23;
  const double energy = M * L * L / (T * T) / mvv2e, force = energy / L, pressure = energy / (L * L * L) / nktv2p;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const auto word = [](double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
  };
  const std::string E = word(1e9 / pressure), w = word(0.03 / (energy / (L * L))), R = word(0.5e-6 / L),
                    m = word(m_eff / M), r = word(1e-6 / L), rho = word(2500.0 / (M / (L * L * L))),
                    V = word(0.5 / (L / T));
  SceneInput input;
  const Words words = {{"E", E.c_str()},
                       {"nu", "0.3"},
                       {"w", w.c_str()},
                       {"e", "0.7"},
                       {"mu", "0.3"},
                       {"theta", "0.01"},
                       {"pair_radius", R.c_str()},
                       {"pair_mass", m.c_str()},
                       {"smallest_radius", r.c_str()},
                       {"density", rho.c_str()},
                       {"impact_speed", V.c_str()}};
  ASSERT_EQ(read(words, input), "");
  const SceneNumerics metal = evaluate_scene(input, unit_conversion(ftm2v, nktv2p));
  const SceneNumerics si = evaluate(worked_example_words());
  EXPECT_NEAR(metal.dt * T / si.dt, 1.0, 1e-6);
  EXPECT_NEAR(metal.hertz_time * T / si.hertz_time, 1.0, 1e-6);
  EXPECT_NEAR(metal.oscillation_period * T / si.oscillation_period, 1.0, 1e-6);
  EXPECT_NEAR(metal.rayleigh_time * T / si.rayleigh_time, 1.0, 1e-6);
  EXPECT_NEAR(metal.delta_C * L / si.delta_C, 1.0, 1e-6);
  EXPECT_NEAR(metal.F_C * force / si.F_C, 1.0, 1e-6);
  EXPECT_NEAR(metal.v_star * (L / T) / si.v_star, 1.0, 1e-6);
  EXPECT_NEAR(metal.E_eff * pressure / si.E_eff, 1.0, 1e-6);  // in the style's pressure unit (bar)
  // and without the conversion the times would be off by far more than that
  const SceneNumerics unconverted = evaluate_scene(input, UnitConversion{});
  EXPECT_GT(std::fabs(unconverted.dt * T / si.dt - 1.0), 0.1);
}

TEST(SceneNumbers, TheReportNamesTheChoices) {
  SceneInput input;
  Words words = worked_example_words("0.5");
  words.push_back({"stiffness_scale", "auto"});
  words.push_back({"dt_factor", "auto"});
  ASSERT_EQ(read(words, input), "");
  const SceneNumerics n = evaluate_scene(input, UnitConversion{});
  const std::string text = describe(n, input, "jkr/marshall/scales", unit_names("si"));
  EXPECT_NE(
      text.find("stiffness_scale auto = 0.01: impact speed 0.5 m/s, critical sticking speed of the physical material "
                "0.5297 m/s"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("dt_factor 0.02 (auto)"), std::string::npos) << text;
}

TEST(SceneNumbers, NumbersThatOverflowAreRefused) {
  // each input finite and in range, a product of them not: E = 1e300 squares to inf, so t_c = 0
  EXPECT_EQ(check_scene_numbers(evaluate(worked_example_words())), "");
  const std::string problem = check_scene_numbers(evaluate(worked_example_words(), {{"E", "1e300"}}));
  EXPECT_NE(problem.find("for these inputs"), std::string::npos) << problem;
  const std::string huge_speed = check_scene_numbers(evaluate(worked_example_words("1e300"), {{"w", "1e300"}}));
  EXPECT_NE(huge_speed.find("for these inputs"), std::string::npos) << huge_speed;
}
