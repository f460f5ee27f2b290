// adpack core: the effects of the contact law as compile-time policies, the per-pair history layout
// they imply, and the one runtime -> compile-time switch a host makes per force computation.
#pragma once

#include <array>
#include <utility>

namespace adpack {
namespace core {

// Which parts of the law are compiled in. An effect that is off has no history slot and no code in
// the contact loop (`if constexpr` on these flags in compute_contact).
// RollingDamping (the viscous term of (6.8), keyword rolling_damping) is a refinement of rolling: it
// has no history of its own and is compiled in only together with Rolling.
// Events (keyword `events exact`) is not an effect of the law but how a step integrates it: contact onset and
// break resolved inside the step (physics.md (3.3)-(3.5)) and the normal damping taken at the step's time
// (4.5). It adds one history slot where damping is on.
template <bool Adhesion, bool Damping, bool Sliding, bool Rolling, bool Twisting, bool RollingDamping = false,
          bool Events = false>
struct Effects {
  static constexpr bool adhesion = Adhesion;                          // JKR (§2) vs Hertz only (D7)
  static constexpr bool damping = Damping;                            // §4
  static constexpr bool sliding = Sliding;                            // §5
  static constexpr bool rolling = Rolling;                            // §6
  static constexpr bool twisting = Twisting;                          // §7
  static constexpr bool rolling_damping = Rolling && RollingDamping;  // (6.8); off by default (D4)
  static constexpr bool events = Events;                              // (3.3)-(3.5), (4.5); off by default
  // The springs and the JKR root only: whether the contact is alive (§3) is the host's flag
  // (ContactInput::was_touching, ContactOutput::touching), kept once, where the host keeps its neighbour data.
  static constexpr int sliding_slot = 0;                            // ξ_S, 3 doubles if Sliding
  static constexpr int rolling_slot = 3 * Sliding;                  // ξ_R, 3 doubles if Rolling
  static constexpr int twisting_slot = rolling_slot + 3 * Rolling;  // ξ_Q, 1 double if Twisting
  // u = sqrt(a) of the last step, 1 double if Adhesion: the start of the JKR inversion (2.8); 0 when the
  // contact is new (the inversion then uses (2.7)). Not a spring: symmetric under i <-> j.
  static constexpr int root_slot = twisting_slot + Twisting;
  // (4.5): the overlap rate this contact alone would give the pair at the next step, 1 double if Events and
  // Damping; its difference from the rate the host then gives is what the other forces did. Symmetric under
  // i <-> j, 0 for a new contact.
  static constexpr int rate_slot = root_slot + Adhesion;
  static constexpr int history_size = rate_slot + (Events && Damping);
};

// The largest history of any instantiation (a buffer every layout fits in).
constexpr int max_history_size = Effects<true, true, true, true, true, true, true>::history_size;

// The same choice at run time: the five effects a user switches on or off (the host's keywords).
// Whether rolling is damped is not a sixth switch but follows from the damping ratio of (6.8)
// (ContactRules::rolling_damping_ratio > 0), so it is passed to dispatch_effects beside the flags.
struct EffectFlags {
  bool adhesion, damping, sliding, rolling, twisting;
};

// History doubles per contact of these effects; `events` is the integrator's choice (Effects::events).
constexpr int history_size(EffectFlags f, bool events = false) {
  return 3 * (f.sliding ? 1 : 0) + 3 * (f.rolling ? 1 : 0) + (f.twisting ? 1 : 0) + (f.adhesion ? 1 : 0) +
         (events && f.damping ? 1 : 0);
}

// One value of the history: its name (hosts register the values by name, LIGGGHTS with a prefix of its own)
// and whether it changes sign when the host swaps i and j. The sliding spring integrates v_S, which is odd
// under i <-> j (5.1); the rolling (6.1) and twisting (7.1) springs are even (Omega_i - Omega_j and n both
// flip), and the JKR root u is a property of the pair.
struct HistorySlot {
  const char* name;
  bool flips_for_partner;
};

// The history of an effect set, in Effects<>'s slot order: the one table both hosts build their per-contact
// storage from (LAMMPS's fix NEIGH_HISTORY through history_seen_from_partner, LIGGGHTS's add_history_value
// with its newton flag "1" for a value that flips).
struct HistoryLayout {
  std::array<HistorySlot, max_history_size> slots{};
  int size = 0;
};

constexpr HistoryLayout history_layout(EffectFlags f, bool events = false) {
  HistoryLayout layout;
  const auto add = [&layout](const char* name, bool flips) { layout.slots[layout.size++] = HistorySlot{name, flips}; };
  if (f.sliding) add("slide_x", true), add("slide_y", true), add("slide_z", true);  // sliding_slot, ξ_S
  if (f.rolling) add("roll_x", false), add("roll_y", false), add("roll_z", false);  // rolling_slot, ξ_R
  if (f.twisting) add("twist", false);                                              // twisting_slot, ξ_Q
  if (f.adhesion) add("root", false);                                               // root_slot, u of (2.8)
  if (events && f.damping) add("rate", false);                                      // rate_slot, (4.5)
  return layout;
}

template <class Fx>
constexpr EffectFlags effect_flags() {
  return EffectFlags{Fx::adhesion, Fx::damping, Fx::sliding, Fx::rolling, Fx::twisting};
}

namespace detail {
// Chooses one flag per recursion level, in the order of Effects' parameters.
template <bool... Chosen, class F>
decltype(auto) dispatch_effects_from(const bool (&flags)[7], F&& f) {
  if constexpr (sizeof...(Chosen) == 7) {
    return std::forward<F>(f)(Effects<Chosen...>{});
  } else if constexpr (sizeof...(Chosen) == 5) {
    // rolling damping exists only with rolling: 48 instantiations rather than 64
    constexpr bool rolling = Effects<Chosen...>::rolling;
    if (rolling && flags[5]) return dispatch_effects_from<Chosen..., rolling>(flags, std::forward<F>(f));
    return dispatch_effects_from<Chosen..., false>(flags, std::forward<F>(f));
  } else {
    if (flags[sizeof...(Chosen)]) return dispatch_effects_from<Chosen..., true>(flags, std::forward<F>(f));
    return dispatch_effects_from<Chosen..., false>(flags, std::forward<F>(f));
  }
}
}  // namespace detail

// Calls f(Effects<...>{}) with the instantiation that matches `flags`, `rolling_damping` and `events` (one
// of 96; rolling_damping counts only where rolling is on). Do this once per force computation, outside the
// neighbour loop; f must return the same type for every instantiation. A host passes its model
// settings instead (settings.hpp), which derive rolling_damping from the damping ratio.
template <class F>
decltype(auto) dispatch_effects(EffectFlags flags, bool rolling_damping, bool events, F&& f) {
  const bool ordered[7] = {flags.adhesion, flags.damping,   flags.sliding, flags.rolling,
                           flags.twisting, rolling_damping, events};
  return detail::dispatch_effects_from<>(ordered, std::forward<F>(f));
}

// The step integrator (events step), with or without rolling damping.
template <class F>
decltype(auto) dispatch_effects(EffectFlags flags, bool rolling_damping, F&& f) {
  return dispatch_effects(flags, rolling_damping, false, std::forward<F>(f));
}

// The undamped rolling spring of D4, the step integrator.
template <class F>
decltype(auto) dispatch_effects(EffectFlags flags, F&& f) {
  return dispatch_effects(flags, false, false, std::forward<F>(f));
}

}  // namespace core
}  // namespace adpack
