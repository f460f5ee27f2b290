// adpack core: the constants of every pair of atom types — each pair either given explicitly (pair_coeff
// I J) or mixed from the two types' own materials (D9) — and the contact cutoff they imply.
#pragma once

#include <algorithm>
#include <vector>

#include "core/jkr.hpp"
#include "core/material.hpp"
#include "core/settings.hpp"

namespace adpack {
namespace core {

// Largest distance beyond r_i + r_j at which a contact of this pair can still be alive (§3, D1): what a
// host adds to its neighbour cutoff. 0 without adhesion, or while either radius is unknown (<= 0).
inline double break_distance(const PairParameters& p, double radius_i, double radius_j, const ModelSettings& settings) {
  if (!settings.effects.adhesion || radius_i <= 0.0 || radius_j <= 0.0) return 0.0;
  const double R = radius_i * radius_j / (radius_i + radius_j);  // (1.3)
  return max_separation(p.E_eff, p.w, R, settings.rules.break_rule);
}

// Types 1..n; index 0 is unused so that a host's type numbers index the table directly.
class TypePairTable {
 public:
  explicit TypePairTable(int ntypes = 0) { resize(ntypes); }

  void resize(int ntypes) {
    n_ = ntypes;
    const int size = (n_ + 1) * (n_ + 1);
    given_.assign(size, Material{0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
    explicit_.assign(size, false);
    pair_constants_.assign(size, false);
    parameters_.assign(size, PairParameters{});
  }
  int ntypes() const { return n_; }

  // pair_coeff I J with this material (I = J: the type's own material, also what unlike pairs mix).
  void set_explicit(int i, int j, const Material& m) {
    given_[index(i, j)] = given_[index(j, i)] = m;
    explicit_[index(i, j)] = explicit_[index(j, i)] = true;
    pair_constants_[index(i, j)] = pair_constants_[index(j, i)] = false;
  }
  bool is_explicit(int i, int j) const { return explicit_[index(i, j)]; }
  const Material& given(int i, int j) const { return given_[index(i, j)]; }

  // A host that gives E and nu per type and w, e, mu, theta per type pair (LIGGGHTS's fix property/global):
  // each type's own material is set_explicit(i, i, ...); an unlike pair i j gets its own four constants here
  // (E and nu of `constants` are not read), and build() mixes E by (1.4) and G by (1.5) from the two types'
  // moduli and takes the pair's w, e, mu, theta as they are (D9's geometric mean of a value with itself).
  void set_pair_constants(int i, int j, const Material& constants) {
    given_[index(i, j)] = given_[index(j, i)] = constants;
    explicit_[index(i, j)] = explicit_[index(j, i)] = false;
    pair_constants_[index(i, j)] = pair_constants_[index(j, i)] = true;
  }
  bool has_pair_constants(int i, int j) const { return pair_constants_[index(i, j)]; }

  // The host's unit conversion (units.hpp): the given materials are in its units, the constants in force units.
  void set_units(const UnitConversion& units) { units_ = units; }
  const UnitConversion& units() const { return units_; }

  // A given material as the law computes with it: the model material (stiffness_scale < 1) in force units.
  Material law_material(const Material& given, const ModelSettings& settings) const {
    return in_force_units(settings.model_material(given), units_);
  }

  // The constants of every pair of types 1..n: an explicit pair uses its own material, an unlike pair
  // without one mixes the two types' materials (D9), or only their moduli where it has constants of its own
  // (set_pair_constants); all of the model material when stiffness_scale < 1 (the reduction commutes with
  // D9's mixing, docs/reduced_stiffness.md). Needs every I I explicit.
  void build(const ModelSettings& settings) {
    const auto with_constants = [](Material type, const Material& pair) {
      type.w = pair.w, type.e = pair.e, type.mu = pair.mu, type.theta = pair.theta;
      return type;
    };
    for (int i = 1; i <= n_; ++i)
      for (int j = i; j <= n_; ++j) {
        PairParameters p;
        if (is_explicit(i, j)) {
          p = same_material(law_material(given(i, j), settings), settings.damping_rule);
        } else if (has_pair_constants(i, j)) {
          p = mix(law_material(with_constants(given(i, i), given(i, j)), settings),
                  law_material(with_constants(given(j, j), given(i, j)), settings), settings.damping_rule);
        } else {
          p = mix(law_material(given(i, i), settings), law_material(given(j, j), settings), settings.damping_rule);
        }
        parameters_[index(i, j)] = parameters_[index(j, i)] = p;
      }
  }
  const PairParameters& parameters(int i, int j) const { return parameters_[index(i, j)]; }

  // Cutoff of types i j for the largest radii a host knows of each type (0 = none known): r_i + r_j plus
  // the break distance; when either type has no known radius, the widest like-pair cutoff, so that the
  // host's binning stays sensible.
  double cutoff(int i, int j, const std::vector<double>& max_radius, const ModelSettings& settings) const {
    if (max_radius[i] > 0.0 && max_radius[j] > 0.0)
      return max_radius[i] + max_radius[j] + break_distance(parameters(i, j), max_radius[i], max_radius[j], settings);
    double widest = 0.0;
    for (int k = 1; k <= n_; ++k)
      widest = std::max(widest,
                        2.0 * max_radius[k] + break_distance(parameters(k, k), max_radius[k], max_radius[k], settings));
    return widest;
  }

  std::size_t memory_bytes() const {
    return given_.size() * sizeof(Material) + parameters_.size() * sizeof(PairParameters) + explicit_.size() / 4;
  }

 private:
  int index(int i, int j) const { return i * (n_ + 1) + j; }
  int n_ = 0;
  std::vector<Material> given_;
  std::vector<bool> explicit_, pair_constants_;
  std::vector<PairParameters> parameters_;
  UnitConversion units_{};
};

}  // namespace core
}  // namespace adpack
