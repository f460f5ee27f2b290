// adpack core: the model's settings and the keywords that set them — effects, rules and material — as
// data and host-free parsers. A host (LAMMPS pair style and wall fix, LIGGGHTS contact models) hands each
// keyword and its value to parse_*_keyword and turns a non-empty KeywordResult::error into its own error
// call, prefixed with the command's name. The physics behind the values lives in the other core files.
//
//   effects and rules:  adhesion on|off  damping on|off|marshall  sliding on|off  rolling on|off
//                       twisting on|off  break neck|pulloff  twist_limit <c_t>  stiffness_scale <lambda>
//                       rolling_damping <zeta_R>   (damping ratio of the rolling spring, (6.8); 0 = none, D4)
//                       stiffness_similarity quasistatic|impact   (what the reduced model keeps)
//                       events step|exact   (onset and break inside the step, (3.3)-(3.5), and the normal
//                                            damping at the force's time, (4.5); step = the plain step)
//   pair style only:    impact_speed <V>   (the speed of the Hertz contact time in the timestep advice)
//   material:           E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>, any order, all six required
#pragma once

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include "core/contact.hpp"
#include "core/effects.hpp"
#include "core/material.hpp"
#include "core/reduced_stiffness.hpp"

namespace adpack {
namespace core {

// How a step integrates the contact (keyword events): `step` evaluates the law once at the host's state for
// the whole step; `exact` resolves onset and break inside the step and takes the normal damping at the
// force's time (physics.md (3.3)-(3.5), (4.5); Effects::events).
enum class EventRule { step, exact };

// Which effects a force computation compiles in (dispatch_effects), and the rules they follow.
// `rules` and the materials are the user's physical values; with stiffness_scale < 1 the law runs the
// reduced model of reduced_stiffness.hpp (docs/reduced_stiffness.md), built by contact_rules() and
// model_material().
struct ModelSettings {
  EffectFlags effects{true, true, true, true, true};
  DampingRule damping_rule = DampingRule::exact;                      // D2
  ContactRules rules{};                                               // D1, D3
  double stiffness_scale = 1.0;                                       // lambda in (0, 1]
  StiffnessSimilarity similarity = StiffnessSimilarity::quasistatic;  // what the reduced model keeps
  EventRule events = EventRule::step;  // compiled in (Effects::events), not a ContactRules value
  ContactRules contact_rules() const { return reduced_stiffness_rules(rules, stiffness_scale, similarity); }
  bool exact_events() const { return events == EventRule::exact; }
  // (6.8) is compiled in where its ratio is non-zero: the ratio is the one home of that choice
  bool rolling_damped() const { return effects.rolling && rules.rolling_damping_ratio > 0.0; }
  Material model_material(const Material& physical) const {
    return reduced_stiffness_material(physical, stiffness_scale, similarity);
  }
};

// Calls f(Effects<...>{}) with the instantiation of these settings (effects.hpp), once per force computation.
template <class F>
decltype(auto) dispatch_effects(const ModelSettings& model, F&& f) {
  return dispatch_effects(model.effects, model.rolling_damped(), model.exact_events(), std::forward<F>(f));
}

// History doubles per contact of these settings (the layout of dispatch_effects' instantiation).
inline int history_size(const ModelSettings& model) { return history_size(model.effects, model.exact_events()); }

// The pair style's settings: the model plus what only the timestep advice needs.
struct PairStyleSettings {
  ModelSettings model;
  double impact_speed = 1.0;  // V of the Hertz contact time (9.5) in the advice (12.5) [m/s]
};

// Outcome of offering one keyword to a parser: `used` words (0: not this parser's keyword, 2: keyword
// and value), and the message if the keyword is this parser's but its value is not acceptable.
struct KeywordResult {
  int used = 0;
  std::string error;
  bool ok() const { return error.empty(); }
};

namespace detail {
inline KeywordResult used_keyword() { return KeywordResult{2, {}}; }
inline KeywordResult bad_keyword(const std::string& message) { return KeywordResult{2, message}; }
inline bool same(const char* a, const char* b) { return std::strcmp(a, b) == 0; }
}  // namespace detail

// A whole word read as a finite or infinite double (strtod; trailing text is an error).
inline bool parse_number(const char* text, double& value) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE) return false;
  value = parsed;
  return true;
}

inline bool parse_on_off(const char* value, bool& flag) {
  if (detail::same(value, "on") || detail::same(value, "yes")) return flag = true, true;
  if (detail::same(value, "off") || detail::same(value, "no")) return flag = false, true;
  return false;
}

// --- effects and rules ---------------------------------------------------------------------------------

inline constexpr std::array<const char*, 11> model_keywords = {
    "adhesion", "damping",     "sliding",         "rolling",         "twisting",
    "break",    "twist_limit", "stiffness_scale", "rolling_damping", "stiffness_similarity",
    "events"};

inline bool is_model_keyword(const char* keyword) {
  for (const char* name : model_keywords)
    if (detail::same(keyword, name)) return true;
  return false;
}

// Reads `keyword value` into `settings` if keyword is an effect or rule keyword; `value` is nullptr when
// the input ended after the keyword.
inline KeywordResult parse_model_keyword(const char* keyword, const char* value, ModelSettings& settings) {
  using detail::bad_keyword;
  using detail::same;
  if (!is_model_keyword(keyword)) return KeywordResult{};
  const std::string name = keyword;
  if (value == nullptr) return bad_keyword("keyword " + name + " needs a value");
  const std::string typed = value;
  const auto on_off = [&](bool& flag) {
    return parse_on_off(value, flag) ? detail::used_keyword()
                                     : bad_keyword("keyword " + name + " expects on or off, not '" + typed + "'");
  };

  if (same(keyword, "adhesion")) return on_off(settings.effects.adhesion);
  if (same(keyword, "sliding")) return on_off(settings.effects.sliding);
  if (same(keyword, "rolling")) return on_off(settings.effects.rolling);
  if (same(keyword, "twisting")) return on_off(settings.effects.twisting);
  if (same(keyword, "damping")) {
    if (same(value, "marshall")) {
      settings.effects.damping = true;
      settings.damping_rule = DampingRule::marshall;
      return detail::used_keyword();
    }
    bool damping = false;
    if (!parse_on_off(value, damping))
      return bad_keyword("keyword damping expects on, off or marshall, not '" + typed + "'");
    settings.effects.damping = damping;
    settings.damping_rule = DampingRule::exact;
    return detail::used_keyword();
  }
  if (same(keyword, "stiffness_similarity")) {
    if (same(value, "quasistatic"))
      return settings.similarity = StiffnessSimilarity::quasistatic, detail::used_keyword();
    if (same(value, "impact")) return settings.similarity = StiffnessSimilarity::impact, detail::used_keyword();
    return bad_keyword("keyword stiffness_similarity expects quasistatic or impact, not '" + typed + "'");
  }
  if (same(keyword, "break")) {
    if (same(value, "neck")) return settings.rules.break_rule = BreakRule::neck, detail::used_keyword();
    if (same(value, "pulloff")) return settings.rules.break_rule = BreakRule::pulloff, detail::used_keyword();
    return bad_keyword("keyword break expects neck or pulloff, not '" + typed + "'");
  }
  if (same(keyword, "events")) {
    if (same(value, "step")) return settings.events = EventRule::step, detail::used_keyword();
    if (same(value, "exact")) return settings.events = EventRule::exact, detail::used_keyword();
    return bad_keyword("keyword events expects step or exact, not '" + typed + "'");
  }
  double number = 0.0;
  if (!parse_number(value, number)) return bad_keyword("keyword " + name + " expects a number, not '" + typed + "'");
  if (same(keyword, "stiffness_scale")) {
    if (validate_stiffness_scale(number))
      return bad_keyword("stiffness_scale = " + typed + " must be in (0, 1] (1 = the physical material)");
    settings.stiffness_scale = number;
    return detail::used_keyword();
  }
  if (same(keyword, "rolling_damping")) {
    if (!(number >= 0.0) || !std::isfinite(number))
      return bad_keyword("rolling_damping = " + typed +
                         " must be >= 0 (the damping ratio of the rolling spring; 1 = critical)");
    settings.rules.rolling_damping_ratio = number;  // 0 compiles the undamped spring (D4)
    return detail::used_keyword();
  }
  // twist_limit: c_t of D3
  if (!(number >= 0.0) || !std::isfinite(number)) return bad_keyword("twist_limit = " + typed + " must be >= 0");
  settings.rules.twist_coeff = number;
  return detail::used_keyword();
}

// The model keywords plus the pair style's own (impact_speed).
inline KeywordResult parse_pair_style_keyword(const char* keyword, const char* value, PairStyleSettings& settings) {
  if (!detail::same(keyword, "impact_speed")) return parse_model_keyword(keyword, value, settings.model);
  if (value == nullptr) return detail::bad_keyword("keyword impact_speed needs a value");
  double speed = 0.0;
  if (!parse_number(value, speed) || !(speed > 0.0) || !std::isfinite(speed))
    return detail::bad_keyword("impact_speed = " + std::string(value) + " must be > 0");
  settings.impact_speed = speed;
  return detail::used_keyword();
}

// --- material --------------------------------------------------------------------------------------------

// The allowed range of one material value: lo <(=) value <(=) hi, and finite. `text` is the same range
// as the messages print it (tests/core checks it against the bounds; the Python package's copy is tied
// to this table by tests/python).
struct MaterialRange {
  const char* keyword;
  const char* text;
  double Material::*member;
  double lo;
  bool lo_closed;
  double hi;
  bool hi_closed;
  bool accepts(double v) const {
    if (!std::isfinite(v)) return false;
    const bool above = lo_closed ? v >= lo : v > lo;
    const bool below = hi_closed ? v <= hi : v < hi;
    return above && below;
  }
};

constexpr int material_keyword_count = 6;
// In the order of Material's members.
inline const std::array<MaterialRange, material_keyword_count> material_ranges = {{
    {"E", "E > 0", &Material::E, 0.0, false, HUGE_VAL, false},
    {"nu", "-1 < nu < 0.5", &Material::nu, -1.0, false, 0.5, false},
    {"w", "w >= 0", &Material::w, 0.0, true, HUGE_VAL, false},
    {"e", "0 < e <= 1", &Material::e, 0.0, false, 1.0, true},
    {"mu", "mu >= 0", &Material::mu, 0.0, true, HUGE_VAL, false},
    {"theta", "theta >= 0", &Material::theta, 0.0, true, HUGE_VAL, false},
}};

// nullptr if every value of m is in its range, else the first keyword that is not.
inline const char* validate(const Material& m) {
  for (const MaterialRange& range : material_ranges)
    if (!range.accepts(m.*range.member)) return range.keyword;
  return nullptr;
}

// The material keywords as read so far: which were given, and the words as typed (for messages).
struct MaterialInput {
  Material values{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  std::array<bool, material_keyword_count> given{};
  std::array<std::string, material_keyword_count> text{};
  Material material() const { return values; }
};

inline KeywordResult parse_material_keyword(const char* keyword, const char* value, MaterialInput& input) {
  for (int k = 0; k < material_keyword_count; ++k) {
    const MaterialRange& range = material_ranges[k];
    if (!detail::same(keyword, range.keyword)) continue;
    const std::string name = keyword;
    if (value == nullptr) return detail::bad_keyword("keyword " + name + " needs a value");
    double number = 0.0;
    if (!parse_number(value, number))
      return detail::bad_keyword("keyword " + name + " expects a number, not '" + std::string(value) + "'");
    input.values.*range.member = number;
    input.given[k] = true;
    input.text[k] = value;
    return detail::used_keyword();
  }
  return KeywordResult{};
}

// "<keyword> = <value> is out of range (needs <range>)": the one wording of a material value out of range,
// whichever host read it (keywords typed by the user, or LIGGGHTS's fix property/global values).
inline std::string out_of_range_message(const MaterialRange& range, const std::string& value_text) {
  return std::string(range.keyword) + " = " + value_text + " is out of range (needs " + range.text + ")";
}

// "" if all six keywords were given with values in range; else the message naming the first that was
// missing, or the first out of range with its value as typed and its allowed range.
inline std::string check_material(const MaterialInput& input) {
  for (int k = 0; k < material_keyword_count; ++k)
    if (!input.given[k])
      return std::string("missing material keyword ") + material_ranges[k].keyword + " (needs E, nu, w, e, mu, theta)";
  for (int k = 0; k < material_keyword_count; ++k) {
    const MaterialRange& range = material_ranges[k];
    if (!range.accepts(input.values.*range.member)) return out_of_range_message(range, input.text[k]);
  }
  return {};
}

// The same check of a material a host holds as numbers: "" if every value is in range, else the message of
// the first that is not, its value printed with 15 significant digits. `which` receives the index of that
// value in material_ranges (the host names it in its own vocabulary, e.g. LIGGGHTS's property names).
inline std::string check_material_values(const Material& m, int* which = nullptr) {
  for (int k = 0; k < material_keyword_count; ++k) {
    const MaterialRange& range = material_ranges[k];
    const double value = m.*range.member;
    if (range.accepts(value)) continue;
    if (which) *which = k;
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", value);
    return out_of_range_message(range, text);
  }
  return {};
}

// --- restart record ----------------------------------------------------------------------------------------

// The pair style's settings as doubles, for a host's restart file: a layout version first, then every
// setting. decode() returns false (and leaves `settings` alone) for a record of another layout.
// Version 2: the history gained the JKR root of (2.8) (effects.hpp), so a restart file of version 1
// holds per-contact histories of the old length, which must not be read as the new layout. Slot 11,
// reserved (0) when version 2 began, holds rolling_damping: 0 there is the undamped spring. Version 3 adds
// stiffness_similarity (slot 12); version 4 adds `events` (slot 13, 1 = exact), whose exact integrator has
// one history slot more. Versions 2 and 3 are still read, as events step (and version 2 as stiffness_similarity
// quasistatic): their per-contact histories have the step integrator's layout, which neither slot changed.
// A host reads the version first and then settings_record_size(version) - 1 more doubles.
constexpr double settings_record_version = 4.0;
constexpr int settings_record_max_size = 14;

// The number of doubles of a record of `version`, the version included; 0 for a layout this code cannot read.
constexpr int settings_record_size(double version) {
  return version == 4.0 ? 14 : version == 3.0 ? 13 : version == 2.0 ? 12 : 0;
}

inline std::array<double, settings_record_max_size> encode(const PairStyleSettings& s) {
  const ModelSettings& m = s.model;
  return {settings_record_version,
          m.effects.adhesion ? 1.0 : 0.0,
          m.effects.damping ? 1.0 : 0.0,
          m.effects.sliding ? 1.0 : 0.0,
          m.effects.rolling ? 1.0 : 0.0,
          m.effects.twisting ? 1.0 : 0.0,
          m.damping_rule == DampingRule::marshall ? 1.0 : 0.0,
          m.rules.break_rule == BreakRule::pulloff ? 1.0 : 0.0,
          m.rules.twist_coeff,
          m.stiffness_scale,
          s.impact_speed,
          m.rules.rolling_damping_ratio,
          m.similarity == StiffnessSimilarity::impact ? 1.0 : 0.0,
          m.exact_events() ? 1.0 : 0.0};
}

// `r` holds settings_record_size(r[0]) doubles (the rest is not read).
inline bool decode(const std::array<double, settings_record_max_size>& r, PairStyleSettings& s) {
  if (settings_record_size(r[0]) == 0) return false;
  PairStyleSettings d;
  d.model.effects = EffectFlags{r[1] != 0.0, r[2] != 0.0, r[3] != 0.0, r[4] != 0.0, r[5] != 0.0};
  d.model.damping_rule = r[6] != 0.0 ? DampingRule::marshall : DampingRule::exact;
  d.model.rules.break_rule = r[7] != 0.0 ? BreakRule::pulloff : BreakRule::neck;
  d.model.rules.twist_coeff = r[8];
  d.model.stiffness_scale = r[9];
  d.impact_speed = r[10];
  d.model.rules.rolling_damping_ratio = r[11];  // 0 in a record written before rolling_damping existed
  const double version = r[0];
  d.model.similarity = version >= 3.0 && r[12] != 0.0 ? StiffnessSimilarity::impact  // version 2: quasistatic
                                                      : StiffnessSimilarity::quasistatic;
  d.model.events = version >= 4.0 && r[13] != 0.0 ? EventRule::exact : EventRule::step;  // 2 and 3: step
  s = d;
  return true;
}

// A material as doubles (restart files), in the order of Material's members.
inline std::array<double, material_keyword_count> encode(const Material& m) {
  return {m.E, m.nu, m.w, m.e, m.mu, m.theta};
}
inline Material decode_material(const std::array<double, material_keyword_count>& v) {
  return Material{v[0], v[1], v[2], v[3], v[4], v[5]};
}

}  // namespace core
}  // namespace adpack
