// The model's settings and their keywords (plugin/core/settings.hpp): every keyword accepted with its
// effect, every bad value rejected with a message naming the keyword and echoing the value, the material
// ranges and their printed text, the material keyword checks and the restart record of the settings.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/reduced_stiffness.hpp"
#include "core/settings.hpp"

using namespace adpack::core;

namespace {

const double inf = std::numeric_limits<double>::infinity();
const double nan_value = std::numeric_limits<double>::quiet_NaN();

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Everything a ModelSettings holds, for "unchanged" and round-trip comparisons.
void expect_same(const ModelSettings& a, const ModelSettings& b, const std::string& what) {
  EXPECT_EQ(a.effects.adhesion, b.effects.adhesion) << what;
  EXPECT_EQ(a.effects.damping, b.effects.damping) << what;
  EXPECT_EQ(a.effects.sliding, b.effects.sliding) << what;
  EXPECT_EQ(a.effects.rolling, b.effects.rolling) << what;
  EXPECT_EQ(a.effects.twisting, b.effects.twisting) << what;
  EXPECT_EQ(a.rules.rolling_damping_ratio, b.rules.rolling_damping_ratio) << what;
  EXPECT_EQ(a.damping_rule, b.damping_rule) << what;
  EXPECT_EQ(a.rules.break_rule, b.rules.break_rule) << what;
  EXPECT_EQ(a.rules.twist_coeff, b.rules.twist_coeff) << what;
  EXPECT_EQ(a.rules.rolling_stiffness_factor, b.rules.rolling_stiffness_factor) << what;
  EXPECT_EQ(a.rules.twisting_stiffness_factor, b.rules.twisting_stiffness_factor) << what;
  EXPECT_EQ(a.stiffness_scale, b.stiffness_scale) << what;
  EXPECT_EQ(a.similarity, b.similarity) << what;
  EXPECT_EQ(a.events, b.events) << what;
}

void expect_same(const PairStyleSettings& a, const PairStyleSettings& b, const std::string& what) {
  expect_same(a.model, b.model, what);
  EXPECT_EQ(a.impact_speed, b.impact_speed) << what;
}

void expect_same(const Material& a, const Material& b, const std::string& what) {
  EXPECT_EQ(encode(a), encode(b)) << what;  // the six values in Material's order
}

// Offers one keyword to the model parser and expects it accepted (2 words, no message).
KeywordResult accept(const char* keyword, const char* value, ModelSettings& s) {
  const KeywordResult r = parse_model_keyword(keyword, value, s);
  EXPECT_EQ(r.used, 2) << keyword << " " << value;
  EXPECT_TRUE(r.ok()) << keyword << " " << value << ": " << r.error;
  return r;
}

// A bound as the range texts print it.
std::string bound_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// The text a range should have from its bounds alone: "k > lo", "k >= lo" or "lo <(=) k <(=) hi".
std::string expected_range_text(const MaterialRange& r) {
  const std::string k = r.keyword;
  if (std::isinf(r.hi)) return k + (r.lo_closed ? " >= " : " > ") + bound_text(r.lo);
  return bound_text(r.lo) + (r.lo_closed ? " <= " : " < ") + k + (r.hi_closed ? " <= " : " < ") + bound_text(r.hi);
}

Material good_material() { return Material{1e9, 0.3, 0.03, 0.7, 0.3, 0.01}; }

// The six keywords with values as a host would pass them, in a shuffled order.
MaterialInput read_material(const std::vector<std::pair<const char*, const char*>>& words) {
  MaterialInput input;
  for (const auto& [keyword, value] : words) {
    const KeywordResult r = parse_material_keyword(keyword, value, input);
    EXPECT_EQ(r.used, 2) << keyword;
    EXPECT_TRUE(r.ok()) << keyword << ": " << r.error;
  }
  return input;
}

}  // namespace

// ---- parse_number --------------------------------------------------------------------------------

TEST(ParseNumber, ReadsWholeWords) {
  double v = 0.0;
  EXPECT_TRUE(parse_number("1", v));
  EXPECT_EQ(v, 1.0);
  EXPECT_TRUE(parse_number("-2.5e3", v));
  EXPECT_EQ(v, -2500.0);
  EXPECT_TRUE(parse_number("0.3", v));
  EXPECT_EQ(v, 0.3);
  EXPECT_TRUE(parse_number("1e-3", v));
  EXPECT_EQ(v, 1e-3);
  EXPECT_TRUE(parse_number("inf", v));  // infinite values are read; the ranges reject them
  EXPECT_TRUE(std::isinf(v));
}

TEST(ParseNumber, RejectsEmptyTrailingTextWordsAndOverflow) {
  for (const char* bad : {"", "1e9x", "abc", "1e999", "-1e999", "1.0 ", "0x", "e5", "1,5"}) {
    double v = 42.0;
    EXPECT_FALSE(parse_number(bad, v)) << "'" << bad << "'";
    EXPECT_EQ(v, 42.0) << "value left alone for '" << bad << "'";
  }
  double v = 42.0;
  EXPECT_FALSE(parse_number(nullptr, v));
  EXPECT_EQ(v, 42.0);
}

// ---- effects and rules ---------------------------------------------------------------------------

TEST(ModelKeywords, DefaultsAreTheFullPhysicalLaw) {
  const ModelSettings s;
  EXPECT_TRUE(s.effects.adhesion);
  EXPECT_TRUE(s.effects.damping);
  EXPECT_TRUE(s.effects.sliding);
  EXPECT_TRUE(s.effects.rolling);
  EXPECT_TRUE(s.effects.twisting);
  EXPECT_EQ(s.damping_rule, DampingRule::exact);
  EXPECT_EQ(s.rules.break_rule, BreakRule::neck);
  EXPECT_EQ(s.rules.twist_coeff, 3.0 * pi / 16.0);
  EXPECT_EQ(s.stiffness_scale, 1.0);
  EXPECT_FALSE(s.rolling_damped());  // D4: no rolling damping by default
  EXPECT_EQ(s.rules.rolling_damping_ratio, 0.0);
  const PairStyleSettings p;
  EXPECT_EQ(p.impact_speed, 1.0);
  expect_same(p.model, s, "pair style defaults");
}

TEST(ModelKeywords, EffectSwitchesAcceptOnOffYesNo) {
  struct Switch {
    const char* keyword;
    bool EffectFlags::*flag;
  };
  const Switch switches[] = {{"adhesion", &EffectFlags::adhesion},
                             {"damping", &EffectFlags::damping},
                             {"sliding", &EffectFlags::sliding},
                             {"rolling", &EffectFlags::rolling},
                             {"twisting", &EffectFlags::twisting}};
  for (const Switch& sw : switches) {
    ModelSettings s;
    accept(sw.keyword, "off", s);
    EXPECT_FALSE(s.effects.*sw.flag) << sw.keyword;
    accept(sw.keyword, "on", s);
    EXPECT_TRUE(s.effects.*sw.flag) << sw.keyword;
    accept(sw.keyword, "no", s);
    EXPECT_FALSE(s.effects.*sw.flag) << sw.keyword;
    accept(sw.keyword, "yes", s);
    EXPECT_TRUE(s.effects.*sw.flag) << sw.keyword;
    // Only its own flag changes.
    accept(sw.keyword, "off", s);
    for (const Switch& other : switches) {
      if (other.flag != sw.flag) { EXPECT_TRUE(s.effects.*other.flag) << sw.keyword << " changed " << other.keyword; }
    }
  }
}

TEST(ModelKeywords, DampingMarshallSelectsThePolynomialAndOnOffTheExactRule) {
  ModelSettings s;
  accept("damping", "marshall", s);
  EXPECT_TRUE(s.effects.damping);
  EXPECT_EQ(s.damping_rule, DampingRule::marshall);
  accept("damping", "on", s);
  EXPECT_TRUE(s.effects.damping);
  EXPECT_EQ(s.damping_rule, DampingRule::exact);
  accept("damping", "marshall", s);
  accept("damping", "off", s);
  EXPECT_FALSE(s.effects.damping);
  EXPECT_EQ(s.damping_rule, DampingRule::exact);
  accept("damping", "marshall", s);  // marshall switches damping back on
  EXPECT_TRUE(s.effects.damping);
  EXPECT_EQ(s.damping_rule, DampingRule::marshall);
}

TEST(ModelKeywords, BreakTwistLimitAndStiffnessScale) {
  ModelSettings s;
  accept("break", "pulloff", s);
  EXPECT_EQ(s.rules.break_rule, BreakRule::pulloff);
  accept("break", "neck", s);
  EXPECT_EQ(s.rules.break_rule, BreakRule::neck);

  accept("twist_limit", "0.6666", s);
  EXPECT_EQ(s.rules.twist_coeff, 0.6666);
  accept("twist_limit", "0", s);  // >= 0: zero is allowed (no twisting resistance beyond the spring)
  EXPECT_EQ(s.rules.twist_coeff, 0.0);
  accept("twist_limit", "2e1", s);
  EXPECT_EQ(s.rules.twist_coeff, 20.0);

  accept("stiffness_scale", "0.01", s);
  EXPECT_EQ(s.stiffness_scale, 0.01);
  accept("stiffness_scale", "1", s);
  EXPECT_EQ(s.stiffness_scale, 1.0);
  accept("stiffness_scale", "1e-300", s);
  EXPECT_EQ(s.stiffness_scale, 1e-300);
  EXPECT_EQ(s.similarity, StiffnessSimilarity::quasistatic);  // the default
  accept("stiffness_similarity", "impact", s);
  EXPECT_EQ(s.similarity, StiffnessSimilarity::impact);
  accept("stiffness_similarity", "quasistatic", s);
  EXPECT_EQ(s.similarity, StiffnessSimilarity::quasistatic);
}

TEST(ModelKeywords, EventsChoosesTheIntegratorAndItsHistory) {
  ModelSettings s;
  EXPECT_EQ(s.events, EventRule::step);  // the default until the packing-scale check (docs/accuracy_cost.md)
  EXPECT_EQ(history_size(s), 8);
  accept("events", "exact", s);
  EXPECT_EQ(s.events, EventRule::exact);
  EXPECT_EQ(history_size(s), 9);  // + the rate of (4.5)
  EXPECT_TRUE(dispatch_effects(s, [](auto fx) { return decltype(fx)::events; }));
  EXPECT_EQ(dispatch_effects(s, [](auto fx) { return decltype(fx)::history_size; }), 9);
  accept("damping", "off", s);
  EXPECT_EQ(history_size(s), 8);  // no damping, no rate slot
  accept("events", "step", s);
  EXPECT_EQ(s.events, EventRule::step);
  EXPECT_FALSE(dispatch_effects(s, [](auto fx) { return decltype(fx)::events; }));
}

TEST(ModelKeywords, StiffnessScaleDrivesTheModelRulesAndMaterial) {
  ModelSettings s;
  accept("twist_limit", "0.5", s);
  const Material physical = good_material();
  // lambda = 1: the user's rules and material, exactly.
  const ContactRules r1 = s.contact_rules();
  EXPECT_EQ(r1.twist_coeff, 0.5);
  EXPECT_EQ(r1.rolling_stiffness_factor, 1.0);
  EXPECT_EQ(r1.twisting_stiffness_factor, 1.0);
  expect_same(s.model_material(physical), physical, "lambda = 1");
  // lambda < 1: the reduced model of reduced_stiffness.hpp.
  accept("stiffness_scale", "0.01", s);
  const ContactRules r = s.contact_rules(), expected = reduced_stiffness_rules(s.rules, 0.01);
  EXPECT_EQ(r.twist_coeff, expected.twist_coeff);
  EXPECT_EQ(r.rolling_stiffness_factor, expected.rolling_stiffness_factor);
  EXPECT_EQ(r.twisting_stiffness_factor, expected.twisting_stiffness_factor);
  EXPECT_EQ(r.break_rule, s.rules.break_rule);
  EXPECT_EQ(s.rules.twist_coeff, 0.5);  // the user's value is kept as given
  expect_same(s.model_material(physical), reduced_stiffness_material(physical, 0.01), "lambda = 0.01");
  EXPECT_NE(s.model_material(physical).E, physical.E);
}

// A keyword with a value it must reject, and the message that must say so.
struct Bad {
  const char* keyword;
  const char* value;
  const char* message;
};

TEST(ModelKeywords, RejectsBadValuesNamingTheKeywordAndEchoingTheValue) {
  const Bad bad[] = {
      {"adhesion", "maybe", "keyword adhesion expects on or off, not 'maybe'"},
      {"sliding", "ON", "keyword sliding expects on or off, not 'ON'"},
      {"rolling", "maybe", "keyword rolling expects on or off, not 'maybe'"},
      {"twisting", "1", "keyword twisting expects on or off, not '1'"},
      {"twisting", "", "keyword twisting expects on or off, not ''"},
      {"damping", "tsuji", "keyword damping expects on, off or marshall, not 'tsuji'"},
      {"break", "snap", "keyword break expects neck or pulloff, not 'snap'"},
      {"events", "second_order", "keyword events expects step or exact, not 'second_order'"},
      {"events", "Exact", "keyword events expects step or exact, not 'Exact'"},
      {"stiffness_scale", "0", "stiffness_scale = 0 must be in (0, 1]"},
      {"stiffness_similarity", "dynamic", "keyword stiffness_similarity expects quasistatic or impact, not 'dynamic'"},
      {"stiffness_scale", "-0.5", "stiffness_scale = -0.5 must be in (0, 1]"},
      {"stiffness_scale", "1.0000001", "stiffness_scale = 1.0000001 must be in (0, 1]"},
      {"stiffness_scale", "nan", "stiffness_scale = nan must be in (0, 1]"},
      {"stiffness_scale", "inf", "stiffness_scale = inf must be in (0, 1]"},
      {"stiffness_scale", "abc", "keyword stiffness_scale expects a number, not 'abc'"},
      {"stiffness_scale", "1e999", "keyword stiffness_scale expects a number, not '1e999'"},
      {"twist_limit", "-2", "twist_limit = -2 must be >= 0"},
      {"twist_limit", "-1e-300", "twist_limit = -1e-300 must be >= 0"},
      {"twist_limit", "nan", "twist_limit = nan must be >= 0"},
      {"twist_limit", "inf", "twist_limit = inf must be >= 0"},
      {"twist_limit", "0.5x", "keyword twist_limit expects a number, not '0.5x'"},
      {"twist_limit", "", "keyword twist_limit expects a number, not ''"},
      {"rolling_damping", "-0.1", "rolling_damping = -0.1 must be >= 0"},
      {"rolling_damping", "nan", "rolling_damping = nan must be >= 0"},
      {"rolling_damping", "inf", "rolling_damping = inf must be >= 0"},
      {"rolling_damping", "critical", "keyword rolling_damping expects a number, not 'critical'"},
  };
  for (const Bad& b : bad) {
    ModelSettings s;
    accept("damping", "marshall", s);
    const ModelSettings before = s;
    const KeywordResult r = parse_model_keyword(b.keyword, b.value, s);
    EXPECT_EQ(r.used, 2) << b.keyword << " " << b.value;
    EXPECT_FALSE(r.ok()) << b.keyword << " " << b.value;
    EXPECT_TRUE(contains(r.error, b.message)) << "'" << r.error << "' lacks '" << b.message << "'";
    EXPECT_TRUE(contains(r.error, b.keyword)) << r.error;
    EXPECT_TRUE(contains(r.error, std::string("'") + b.value + "'") || contains(r.error, std::string("= ") + b.value))
        << r.error;
    // A rejected value changes nothing (the damping rule stays marshall after a bad damping value).
    expect_same(s, before, std::string(b.keyword) + " " + b.value);
  }
  // The full stiffness_scale message says what 1 means.
  ModelSettings s;
  EXPECT_EQ(parse_model_keyword("stiffness_scale", "0", s).error,
            "stiffness_scale = 0 must be in (0, 1] (1 = the physical material)");
}

TEST(ModelKeywords, RollingDampingSetsTheRatioAndCompilesTheTermOnlyWhenPositive) {
  ModelSettings s;
  accept("rolling_damping", "0.7", s);
  EXPECT_EQ(s.rules.rolling_damping_ratio, 0.7);
  EXPECT_TRUE(s.rolling_damped());
  EXPECT_TRUE(dispatch_effects(s, [](auto fx) { return decltype(fx)::rolling_damping; }));
  EXPECT_EQ(s.contact_rules().rolling_damping_ratio, 0.7);  // a ratio: the reduced model keeps it
  accept("stiffness_scale", "0.01", s);
  EXPECT_EQ(s.contact_rules().rolling_damping_ratio, 0.7);
  accept("rolling_damping", "0", s);  // 0 = D4's undamped spring, compiled without the term
  EXPECT_EQ(s.rules.rolling_damping_ratio, 0.0);
  EXPECT_FALSE(s.rolling_damped());
  EXPECT_FALSE(dispatch_effects(s, [](auto fx) { return decltype(fx)::rolling_damping; }));
  accept("rolling_damping", "0.7", s);
  accept("rolling", "off", s);  // a ratio without the spring it damps compiles nothing
  EXPECT_FALSE(s.rolling_damped());
  EXPECT_FALSE(dispatch_effects(s, [](auto fx) { return decltype(fx)::rolling_damping; }));
}

TEST(ModelKeywords, MissingValueIsAnError) {
  for (const char* keyword : model_keywords) {
    ModelSettings s;
    const KeywordResult r = parse_model_keyword(keyword, nullptr, s);
    EXPECT_EQ(r.used, 2) << keyword;
    EXPECT_EQ(r.error, std::string("keyword ") + keyword + " needs a value");
    expect_same(s, ModelSettings{}, keyword);
    PairStyleSettings p;
    EXPECT_EQ(parse_pair_style_keyword(keyword, nullptr, p).error,
              std::string("keyword ") + keyword + " needs a value");
  }
  PairStyleSettings p;
  const KeywordResult r = parse_pair_style_keyword("impact_speed", nullptr, p);
  EXPECT_EQ(r.used, 2);
  EXPECT_EQ(r.error, "keyword impact_speed needs a value");
  EXPECT_EQ(p.impact_speed, 1.0);
}

TEST(ModelKeywords, OtherWordsAreNotUsed) {
  for (const char* word :
       {"E", "nu", "impact_speed", "Rolling", "rolling_", "", "on", "neck", "damp", "event", "exact"}) {
    ModelSettings s;
    for (const char* value : {"on", "1", static_cast<const char*>(nullptr)}) {
      const KeywordResult r = parse_model_keyword(word, value, s);
      EXPECT_EQ(r.used, 0) << "'" << word << "'";
      EXPECT_TRUE(r.ok()) << "'" << word << "': " << r.error;
    }
    expect_same(s, ModelSettings{}, word);
    EXPECT_FALSE(is_model_keyword(word)) << word;
  }
  for (const char* keyword : model_keywords) EXPECT_TRUE(is_model_keyword(keyword)) << keyword;
  EXPECT_EQ(model_keywords.size(), 11u);
}

TEST(PairStyleKeywords, ImpactSpeedAndTheModelKeywords) {
  PairStyleSettings p;
  KeywordResult r = parse_pair_style_keyword("impact_speed", "2.5", p);
  EXPECT_EQ(r.used, 2);
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(p.impact_speed, 2.5);
  // The model's keywords go to the model.
  r = parse_pair_style_keyword("rolling", "off", p);
  EXPECT_EQ(r.used, 2);
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(p.model.effects.rolling);
  r = parse_pair_style_keyword("break", "pulloff", p);
  EXPECT_EQ(p.model.rules.break_rule, BreakRule::pulloff);
  r = parse_pair_style_keyword("rolling", "maybe", p);
  EXPECT_EQ(r.error, "keyword rolling expects on or off, not 'maybe'");
  // Not a keyword of either.
  for (const char* word : {"E", "dt", "impact"}) {
    r = parse_pair_style_keyword(word, "1", p);
    EXPECT_EQ(r.used, 0) << word;
    EXPECT_TRUE(r.ok()) << word;
  }
  EXPECT_EQ(p.impact_speed, 2.5);
}

TEST(PairStyleKeywords, ImpactSpeedMustBePositiveAndFinite) {
  for (const char* bad : {"-1", "0", "-0", "inf", "nan", "abc", "1e999", "", "2m/s"}) {
    PairStyleSettings p;
    const KeywordResult r = parse_pair_style_keyword("impact_speed", bad, p);
    EXPECT_EQ(r.used, 2) << bad;
    EXPECT_EQ(r.error, std::string("impact_speed = ") + bad + " must be > 0") << bad;
    EXPECT_EQ(p.impact_speed, 1.0) << bad;
  }
  PairStyleSettings p;
  EXPECT_EQ(parse_pair_style_keyword("impact_speed", "-1", p).error, "impact_speed = -1 must be > 0");
  EXPECT_TRUE(parse_pair_style_keyword("impact_speed", "1e-300", p).ok());
  EXPECT_EQ(p.impact_speed, 1e-300);
}

// ---- material ranges -------------------------------------------------------------------------------

TEST(MaterialRanges, TableFollowsMaterialsMembersInOrder) {
  const char* names[] = {"E", "nu", "w", "e", "mu", "theta"};
  ASSERT_EQ(material_ranges.size(), 6u);
  ASSERT_EQ(material_keyword_count, 6);
  const Material m{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  for (int k = 0; k < material_keyword_count; ++k) {
    EXPECT_STREQ(material_ranges[k].keyword, names[k]);
    EXPECT_EQ(m.*material_ranges[k].member, k + 1.0) << names[k];
  }
}

TEST(MaterialRanges, TextMatchesTheBounds) {
  for (const MaterialRange& r : material_ranges) {
    EXPECT_EQ(std::string(r.text), expected_range_text(r)) << r.keyword;
    EXPECT_TRUE(std::isfinite(r.lo)) << r.keyword;
    EXPECT_TRUE(std::isinf(r.hi) ? !r.hi_closed : true) << r.keyword;
  }
  // And the physics of D9/§1 as written down, so that a change of the table is a visible change.
  EXPECT_STREQ(material_ranges[0].text, "E > 0");
  EXPECT_STREQ(material_ranges[1].text, "-1 < nu < 0.5");
  EXPECT_STREQ(material_ranges[2].text, "w >= 0");
  EXPECT_STREQ(material_ranges[3].text, "0 < e <= 1");
  EXPECT_STREQ(material_ranges[4].text, "mu >= 0");
  EXPECT_STREQ(material_ranges[5].text, "theta >= 0");
}

TEST(MaterialRanges, AcceptsJustInsideAndRejectsJustOutsideEachBound) {
  for (const MaterialRange& r : material_ranges) {
    const double above_lo = std::nextafter(r.lo, inf), below_lo = std::nextafter(r.lo, -inf);
    EXPECT_TRUE(r.accepts(above_lo)) << r.keyword;
    EXPECT_FALSE(r.accepts(below_lo)) << r.keyword;
    EXPECT_EQ(r.accepts(r.lo), r.lo_closed) << r.keyword;
    if (std::isfinite(r.hi)) {
      const double below_hi = std::nextafter(r.hi, -inf), above_hi = std::nextafter(r.hi, inf);
      EXPECT_TRUE(r.accepts(below_hi)) << r.keyword;
      EXPECT_FALSE(r.accepts(above_hi)) << r.keyword;
      EXPECT_EQ(r.accepts(r.hi), r.hi_closed) << r.keyword;
    } else {
      EXPECT_TRUE(r.accepts(std::numeric_limits<double>::max())) << r.keyword;
    }
    EXPECT_FALSE(r.accepts(nan_value)) << r.keyword;
    EXPECT_FALSE(r.accepts(-nan_value)) << r.keyword;
    EXPECT_FALSE(r.accepts(inf)) << r.keyword;
    EXPECT_FALSE(r.accepts(-inf)) << r.keyword;
  }
}

TEST(MaterialRanges, ValidateNamesTheFirstValueOutOfItsRange) {
  EXPECT_EQ(validate(good_material()), nullptr);
  for (const MaterialRange& r : material_ranges) {
    Material m = good_material();
    const double outside = r.lo_closed ? std::nextafter(r.lo, -inf) : r.lo;
    m.*r.member = outside;
    EXPECT_STREQ(validate(m), r.keyword);
    m.*r.member = nan_value;
    EXPECT_STREQ(validate(m), r.keyword);
    m.*r.member = inf;
    EXPECT_STREQ(validate(m), r.keyword);
    m.*r.member = r.lo_closed ? r.lo : std::nextafter(r.lo, inf);
    EXPECT_EQ(validate(m), nullptr) << r.keyword;
  }
  Material m = good_material();
  m.nu = 0.5;
  m.theta = -1.0;
  EXPECT_STREQ(validate(m), "nu");  // the first in the table's order
}

// ---- material keywords -----------------------------------------------------------------------------

TEST(MaterialKeywords, AllSixInAnyOrder) {
  const MaterialInput input =
      read_material({{"theta", "0.01"}, {"mu", "0.3"}, {"E", "1e9"}, {"e", "0.7"}, {"w", "0.03"}, {"nu", "0.3"}});
  EXPECT_EQ(check_material(input), "");
  expect_same(input.material(), good_material(), "parsed");
  for (int k = 0; k < material_keyword_count; ++k) EXPECT_TRUE(input.given[k]) << k;
  EXPECT_EQ(input.text[0], "1e9");  // as typed
  EXPECT_EQ(input.text[5], "0.01");
  // The boundaries are materials too.
  const MaterialInput edge =
      read_material({{"E", "1e-300"}, {"nu", "-0.999"}, {"w", "0"}, {"e", "1"}, {"mu", "0"}, {"theta", "0"}});
  EXPECT_EQ(check_material(edge), "");
  // A keyword given twice: the last value counts.
  MaterialInput twice = read_material(
      {{"E", "1e9"}, {"nu", "0.3"}, {"w", "0.03"}, {"e", "0.7"}, {"mu", "0.3"}, {"theta", "0.01"}, {"E", "2e9"}});
  EXPECT_EQ(twice.material().E, 2e9);
  EXPECT_EQ(twice.text[0], "2e9");
}

TEST(MaterialKeywords, MissingKeywordsAreNamedInTableOrder) {
  const std::vector<std::pair<const char*, const char*>> all = {{"E", "1e9"}, {"nu", "0.3"}, {"w", "0.03"},
                                                                {"e", "0.7"}, {"mu", "0.3"}, {"theta", "0.01"}};
  for (int missing = 0; missing < material_keyword_count; ++missing) {
    std::vector<std::pair<const char*, const char*>> words;
    for (int k = 0; k < material_keyword_count; ++k)
      if (k != missing) words.push_back(all[k]);
    EXPECT_EQ(check_material(read_material(words)),
              std::string("missing material keyword ") + all[missing].first + " (needs E, nu, w, e, mu, theta)");
  }
  EXPECT_EQ(check_material(MaterialInput{}), "missing material keyword E (needs E, nu, w, e, mu, theta)");
  // A missing keyword is reported before a value out of range.
  EXPECT_EQ(check_material(read_material({{"E", "-1"}, {"nu", "0.3"}})),
            "missing material keyword w (needs E, nu, w, e, mu, theta)");
}

TEST(MaterialKeywords, OutOfRangeEchoesTheValueAsTypedAndTheRange) {
  const Bad bad[] = {
      {"E", "0", "E = 0 is out of range (needs E > 0)"},
      {"E", "-1e9", "E = -1e9 is out of range (needs E > 0)"},
      {"E", "inf", "E = inf is out of range (needs E > 0)"},
      {"nu", "0.5", "nu = 0.5 is out of range (needs -1 < nu < 0.5)"},
      {"nu", "-1.0", "nu = -1.0 is out of range (needs -1 < nu < 0.5)"},
      {"nu", "nan", "nu = nan is out of range (needs -1 < nu < 0.5)"},
      {"w", "-1e-6", "w = -1e-6 is out of range (needs w >= 0)"},
      {"e", "0", "e = 0 is out of range (needs 0 < e <= 1)"},
      {"e", "1.0001", "e = 1.0001 is out of range (needs 0 < e <= 1)"},
      {"mu", "-0.1", "mu = -0.1 is out of range (needs mu >= 0)"},
      {"theta", "-0.01", "theta = -0.01 is out of range (needs theta >= 0)"},
      {"theta", "INF", "theta = INF is out of range (needs theta >= 0)"},
  };
  for (const Bad& b : bad) {
    std::vector<std::pair<const char*, const char*>> words = {{"E", "1e9"}, {"nu", "0.3"}, {"w", "0.03"},
                                                              {"e", "0.7"}, {"mu", "0.3"}, {"theta", "0.01"}};
    words.push_back({b.keyword, b.value});
    EXPECT_EQ(check_material(read_material(words)), b.message);
  }
  // Two out of range: the first in the table's order.
  EXPECT_EQ(check_material(read_material(
                {{"E", "1e9"}, {"nu", "0.3"}, {"w", "0.03"}, {"e", "2"}, {"mu", "-1"}, {"theta", "0.01"}})),
            "e = 2 is out of range (needs 0 < e <= 1)");
}

TEST(MaterialKeywords, ValuesAHostHoldsAsNumbersGetTheSameWording) {
  // LIGGGHTS reads its materials from fix property/global: the same message, the value with 15 digits.
  int which = -1;
  EXPECT_EQ(check_material_values(Material{1e9, 0.3, 0.03, 0.7, 0.3, 0.01}, &which), "");
  EXPECT_EQ(which, -1);
  EXPECT_EQ(check_material_values(Material{1e9, 0.3, 0.03, 1.5, 0.3, 0.01}, &which),
            "e = 1.5 is out of range (needs 0 < e <= 1)");
  EXPECT_EQ(which, 3);
  EXPECT_EQ(check_material_values(Material{1e9, 0.5000001, -0.1, 1.5, 0.3, 0.01}, &which),
            "nu = 0.5000001 is out of range (needs -1 < nu < 0.5)");
  EXPECT_EQ(which, 1);
  EXPECT_EQ(check_material_values(Material{1e9, 0.3, 0.03, 0.7, 0.3, -HUGE_VAL}, &which),
            "theta = -inf is out of range (needs theta >= 0)");
  EXPECT_EQ(which, 5);
}

TEST(MaterialKeywords, BadNumbersMissingValuesAndOtherWords) {
  for (const MaterialRange& range : material_ranges) {
    MaterialInput input;
    KeywordResult r = parse_material_keyword(range.keyword, "abc", input);
    EXPECT_EQ(r.used, 2);
    EXPECT_EQ(r.error, std::string("keyword ") + range.keyword + " expects a number, not 'abc'");
    r = parse_material_keyword(range.keyword, "1e999", input);
    EXPECT_EQ(r.error, std::string("keyword ") + range.keyword + " expects a number, not '1e999'");
    r = parse_material_keyword(range.keyword, nullptr, input);
    EXPECT_EQ(r.used, 2);
    EXPECT_EQ(r.error, std::string("keyword ") + range.keyword + " needs a value");
    for (bool given : input.given) EXPECT_FALSE(given) << "a rejected value is not given";
  }
  MaterialInput input;
  EXPECT_EQ(parse_material_keyword("E", "abc", input).error, "keyword E expects a number, not 'abc'");
  for (const char* word : {"rolling", "impact_speed", "youngs", "G", "", "e0"}) {
    const KeywordResult r = parse_material_keyword(word, "1", input);
    EXPECT_EQ(r.used, 0) << word;
    EXPECT_TRUE(r.ok()) << word;
    EXPECT_EQ(parse_material_keyword(word, nullptr, input).used, 0) << word;
  }
  for (bool given : input.given) EXPECT_FALSE(given);
}

// ---- restart record --------------------------------------------------------------------------------

TEST(RestartRecord, SettingsRoundTrip) {
  std::vector<PairStyleSettings> cases(4);
  // [0]: the defaults.
  {  // [1]: everything off and every rule changed
    PairStyleSettings& s = cases[1];
    s.model.effects = EffectFlags{false, false, false, false, false};
    s.model.damping_rule = DampingRule::marshall;
    s.model.rules.break_rule = BreakRule::pulloff;
    s.model.rules.twist_coeff = 2.0 / 3.0;
    s.model.stiffness_scale = 0.001;
    s.impact_speed = 3.7;
  }
  {  // [2]: mixed
    PairStyleSettings& s = cases[2];
    s.model.effects = EffectFlags{true, false, true, false, true};
    s.model.rules.twist_coeff = 0.0;
    s.model.stiffness_scale = 0.123456789012345;
    s.model.rules.rolling_damping_ratio = 0.3;
    s.impact_speed = 1e-3;
  }
  {  // [3]: the other mix, through the keywords
    PairStyleSettings& s = cases[3];
    for (const auto& [k, v] : std::vector<std::pair<const char*, const char*>>{{"adhesion", "off"},
                                                                               {"damping", "marshall"},
                                                                               {"rolling", "off"},
                                                                               {"twisting", "off"},
                                                                               {"break", "pulloff"},
                                                                               {"twist_limit", "0.1"},
                                                                               {"stiffness_scale", "0.5"},
                                                                               {"stiffness_similarity", "impact"},
                                                                               {"rolling_damping", "1.25"},
                                                                               {"events", "exact"},
                                                                               {"impact_speed", "12"}})
      EXPECT_TRUE(parse_pair_style_keyword(k, v, s).ok()) << k;
    EXPECT_EQ(s.model.events, EventRule::exact);
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::array<double, settings_record_max_size> record = encode(cases[k]);
    EXPECT_EQ(record[0], settings_record_version);
    EXPECT_EQ(settings_record_size(record[0]), static_cast<int>(record.size()));
    PairStyleSettings decoded;
    decoded.impact_speed = -99.0;  // overwritten
    decoded.model.effects.sliding = !cases[k].model.effects.sliding;
    ASSERT_TRUE(decode(record, decoded)) << k;
    expect_same(decoded, cases[k], "case " + std::to_string(k));
  }
}

TEST(RestartRecord, OtherLayoutVersionIsRejectedAndLeavesTheSettings) {
  PairStyleSettings s;
  s.model.effects.rolling = false;
  s.impact_speed = 5.0;
  for (double version : {0.0, 1.0, settings_record_version + 1.0, -1.0, nan_value}) {
    EXPECT_EQ(settings_record_size(version), 0) << version;
    std::array<double, settings_record_max_size> record = encode(PairStyleSettings{});
    record[0] = version;
    PairStyleSettings target = s;
    EXPECT_FALSE(decode(record, target)) << version;
    expect_same(target, s, "version " + std::to_string(version));
  }
}

// A record of version 2 (before stiffness_similarity and events): 12 doubles, read as the quasistatic
// similarity and the step integrator, whose history layout is version 2's. Written here as that version wrote
// it, with what follows in the file (here: 1.0) not read.
TEST(RestartRecord, VersionTwoRecordReadsAsQuasistaticStepEvents) {
  PairStyleSettings written;
  written.model.rules.break_rule = BreakRule::pulloff;
  written.model.rules.rolling_damping_ratio = 0.5;
  written.impact_speed = 2.5;
  std::array<double, settings_record_max_size> record = encode(written);
  ASSERT_EQ(settings_record_size(2.0), 12);
  record[0] = 2.0;
  record[12] = 1.0;  // not part of a version-2 record: must not turn stiffness_similarity impact on
  record[13] = 1.0;  // nor events exact
  PairStyleSettings decoded;
  decoded.model.similarity = StiffnessSimilarity::impact;
  decoded.model.events = EventRule::exact;
  ASSERT_TRUE(decode(record, decoded));
  EXPECT_EQ(decoded.model.similarity, StiffnessSimilarity::quasistatic);
  EXPECT_EQ(decoded.model.events, EventRule::step);
  expect_same(decoded, written, "version 2");
}

// A record of version 3 (stiffness_similarity, before events): 13 doubles, its slot 12 the similarity, read
// as the step integrator.
TEST(RestartRecord, VersionThreeRecordKeepsTheSimilarityAndReadsAsStepEvents) {
  PairStyleSettings written;
  written.model.stiffness_scale = 0.25;
  written.model.similarity = StiffnessSimilarity::impact;
  written.impact_speed = 3.5;
  std::array<double, settings_record_max_size> record = encode(written);
  ASSERT_EQ(settings_record_size(3.0), 13);
  ASSERT_EQ(record[12], 1.0);  // the similarity's slot, as version 3 wrote it
  record[0] = 3.0;
  record[13] = 1.0;  // not part of a version-3 record: must not turn events exact on
  PairStyleSettings decoded;
  decoded.model.events = EventRule::exact;
  ASSERT_TRUE(decode(record, decoded));
  EXPECT_EQ(decoded.model.similarity, StiffnessSimilarity::impact);
  EXPECT_EQ(decoded.model.events, EventRule::step);
  expect_same(decoded, written, "version 3");
}

TEST(RestartRecord, MaterialRoundTrip) {
  for (const Material& m : {good_material(), Material{4e10, -0.5, 0.0, 1.0, 0.0, 0.0},
                            Material{1.234567890123e7, 0.4999, 1e-300, 1e-3, 17.0, 1.5}}) {
    const std::array<double, material_keyword_count> record = encode(m);
    for (int k = 0; k < material_keyword_count; ++k) EXPECT_EQ(record[k], m.*material_ranges[k].member) << k;
    expect_same(decode_material(record), m, "material");
  }
}
