// Golden forces: fixed configurations of a few spheres (and a wall) run for N steps under one set of
// effects and rules, and the per-atom state, forces and torques and the per-contact outputs and history
// they end with. The file tests/golden/golden_forces.txt holds both the configurations and the results;
// golden_generate.cpp wrote it, test_golden.cpp checks the core against it and
// tests/integration/test_golden.py checks LAMMPS against it. A second host (LIGGGHTS) is checked against
// the same file.
//
// The run reproduces what LAMMPS does with fix nve/sphere (velocity Verlet, inertia 2/5 m r^2): a setup
// force evaluation that does not advance the history, then per step: half kick and drift, forces (pairs
// in ascending atom order, then the wall), half kick. The contact outputs at the end are those of a
// history-preserving evaluation in the final state (what LAMMPS's compute pair/local gets from single()).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
#include "core/settings.hpp"
#include "core/type_pairs.hpp"

namespace adpack {
namespace golden {

using core::Material;
using core::Vec3;

struct Atom {
  int id = 0, type = 1;
  double radius = 0.0, mass = 0.0;
  Vec3 x{0, 0, 0}, v{0, 0, 0}, omega{0, 0, 0};
};

struct Coeff {
  int i = 1, j = 1;
  Material material{0, 0, 0, 0, 0, 0};
};

// What one contact reports at the end (compute pair/local p1..p7 of the pair style) and its history.
struct ContactRecord {
  int id_i = 0, id_j = 0;  // id_j = 0: the wall
  double normal_force = 0, tangential_force = 0, rolling_torque = 0, twisting_torque = 0;
  double contact_radius = 0, overlap = 0;
  int state = 0;
  std::vector<double> history;
};

struct FinalAtom {
  int id = 0;
  Vec3 x{0, 0, 0}, v{0, 0, 0}, omega{0, 0, 0}, force{0, 0, 0}, torque{0, 0, 0};
};

struct Case {
  std::string name;
  int ntypes = 1;
  std::vector<std::string> settings;  // pair style (and wall) keywords, as words
  std::vector<Coeff> coeffs;          // pair_coeff I J, in input order
  bool wall = false;
  double wall_z = 0.0;  // a zplane wall below the atoms, at z = wall_z
  Material wall_material{0, 0, 0, 0, 0, 0};
  double dt = 0.0;
  int steps = 0;
  std::vector<Atom> atoms;
  // results
  std::vector<FinalAtom> final_atoms;
  std::vector<ContactRecord> contacts;
};

inline core::PairStyleSettings parse_settings(const std::vector<std::string>& words) {
  core::PairStyleSettings s;
  for (std::size_t k = 0; k < words.size(); k += 2) {
    const char* value = k + 1 < words.size() ? words[k + 1].c_str() : nullptr;
    const core::KeywordResult r = core::parse_pair_style_keyword(words[k].c_str(), value, s);
    if (r.used == 0 || !r.ok()) throw std::runtime_error("golden settings: '" + words[k] + "': " + r.error);
  }
  return s;
}

namespace detail {
inline Vec3 kick(const Vec3& v, double factor, const Vec3& f) {
  return Vec3{v.x + factor * f.x, v.y + factor * f.y, v.z + factor * f.z};
}
}  // namespace detail

// Runs the case and fills final_atoms and contacts.
inline void run(Case& c) {
  const core::PairStyleSettings settings = parse_settings(c.settings);
  const core::ModelSettings& model = settings.model;
  const core::ContactRules rules = model.contact_rules();
  core::TypePairTable table(c.ntypes);
  for (const Coeff& k : c.coeffs) table.set_explicit(k.i, k.j, k.material);
  table.build(model);
  const core::PairParameters wall_pair = core::same_material(model.model_material(c.wall_material), model.damping_rule);

  const std::size_t n = c.atoms.size();
  std::vector<Atom> a = c.atoms;
  std::vector<Vec3> f(n), t(n);
  const int size = core::history_size(model);
  // history of pair (i, j), i < j, and of atom i against the wall; touch flags beside them
  std::vector<std::vector<double>> pair_history(n * n, std::vector<double>(size, 0.0));
  std::vector<char> pair_touch(n * n, 0);
  std::vector<std::vector<double>> wall_history(n, std::vector<double>(size, 0.0));
  std::vector<char> wall_touch(n, 0);

  const auto state = [&](std::size_t i) {
    return core::SphereState{a[i].x, a[i].v, a[i].omega, a[i].radius, a[i].mass};
  };
  const auto wall_geometry = [&](std::size_t i, Vec3& normal, double& overlap) {
    normal = Vec3{0.0, 0.0, -1.0};
    overlap = a[i].radius - (a[i].x.z - c.wall_z);
  };

  const auto forces = [&](bool update) {
    core::dispatch_effects(model, [&](auto effects) {
      using Fx = decltype(effects);
      for (std::size_t i = 0; i < n; ++i) f[i] = t[i] = Vec3{0, 0, 0};
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const std::size_t k = i * n + j;
          const core::ContactInput in = core::sphere_pair_input(state(i), state(j), pair_touch[k] != 0, c.dt);
          const core::ContactOutput out = core::compute_contact<Fx>(in, table.parameters(a[i].type, a[j].type), rules,
                                                                    pair_history[k].data(), update);
          if (update) pair_touch[k] = out.touching;
          if (!out.touching && !Fx::events) continue;  // events exact: a break still has its impulse (3.5)
          f[i] += out.force_i;
          f[j] -= out.force_i;
          t[i] += out.torque_i;
          t[j] += out.torque_j;
        }
      if (!c.wall) return;
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 normal;
        double overlap;
        wall_geometry(i, normal, overlap);
        const core::ContactInput in =
            core::wall_input(state(i), normal, overlap, Vec3{0, 0, 0}, wall_touch[i] != 0, c.dt);
        const core::ContactOutput out = core::compute_contact<Fx>(in, wall_pair, rules, wall_history[i].data(), update);
        if (update) wall_touch[i] = out.touching;
        if (!out.touching && !Fx::events) continue;
        f[i] += out.force_i;
        t[i] += out.torque_i;
      }
    });
  };

  // fix nve/sphere, in its own order of operations (dtf = dt/2, dtirotate = dtf / (0.4 r^2 m))
  const double dtf = 0.5 * c.dt;
  const double dtfrotate = dtf / 0.4;
  forces(false);  // setup
  for (int step = 0; step < c.steps; ++step) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dtfm = dtf / a[i].mass;
      a[i].v = detail::kick(a[i].v, dtfm, f[i]);
      a[i].x = Vec3{a[i].x.x + c.dt * a[i].v.x, a[i].x.y + c.dt * a[i].v.y, a[i].x.z + c.dt * a[i].v.z};
      const double dtirotate = dtfrotate / (a[i].radius * a[i].radius * a[i].mass);
      a[i].omega = detail::kick(a[i].omega, dtirotate, t[i]);
    }
    forces(true);
    for (std::size_t i = 0; i < n; ++i) {
      const double dtfm = dtf / a[i].mass;
      a[i].v = detail::kick(a[i].v, dtfm, f[i]);
      const double dtirotate = dtfrotate / (a[i].radius * a[i].radius * a[i].mass);
      a[i].omega = detail::kick(a[i].omega, dtirotate, t[i]);
    }
  }

  c.final_atoms.clear();
  for (std::size_t i = 0; i < n; ++i)
    c.final_atoms.push_back(FinalAtom{a[i].id, a[i].x, a[i].v, a[i].omega, f[i], t[i]});

  // the contacts at the end, evaluated without advancing their history
  c.contacts.clear();
  core::dispatch_effects(model, [&](auto effects) {
    using Fx = decltype(effects);
    const auto record = [&](int id_i, int id_j, const core::ContactOutput& out, const std::vector<double>& h) {
      ContactRecord r;
      r.id_i = id_i, r.id_j = id_j;
      r.normal_force = out.normal_force, r.tangential_force = out.tangential_force;
      r.rolling_torque = out.rolling_torque, r.twisting_torque = out.twisting_torque;
      r.contact_radius = out.contact_radius, r.overlap = out.overlap, r.state = out.state;
      r.history = std::vector<double>(h.begin(), h.end());  // (a copy-assignment trips GCC 12 -Wnonnull)
      c.contacts.push_back(r);
    };
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const std::size_t k = i * n + j;
        if (!pair_touch[k]) continue;
        std::vector<double> h = pair_history[k];
        const core::ContactInput in = core::sphere_pair_input(state(i), state(j), true, c.dt);
        const core::ContactOutput out =
            core::compute_contact<Fx>(in, table.parameters(a[i].type, a[j].type), rules, h.data(), false);
        record(a[i].id, a[j].id, out, pair_history[k]);
      }
    if (!c.wall) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (!wall_touch[i]) continue;
      std::vector<double> h = wall_history[i];
      Vec3 normal;
      double overlap;
      wall_geometry(i, normal, overlap);
      const core::ContactInput in = core::wall_input(state(i), normal, overlap, Vec3{0, 0, 0}, true, c.dt);
      record(a[i].id, 0, core::compute_contact<Fx>(in, wall_pair, rules, h.data(), false), wall_history[i]);
    }
  });
}

// --- the file --------------------------------------------------------------------------------------------

inline std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

inline std::string material_words(const Material& m) {
  return "E " + number(m.E) + " nu " + number(m.nu) + " w " + number(m.w) + " e " + number(m.e) + " mu " +
         number(m.mu) + " theta " + number(m.theta);
}

inline std::string vec_words(const Vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

inline void write(std::ostream& out, const Case& c) {
  out << "case " << c.name << "\n";
  out << "ntypes " << c.ntypes << "\n";
  out << "settings";
  for (const std::string& w : c.settings) out << " " << w;
  out << "\n";
  for (const Coeff& k : c.coeffs) out << "coeff " << k.i << " " << k.j << " " << material_words(k.material) << "\n";
  if (c.wall) out << "wall zplane " << number(c.wall_z) << " " << material_words(c.wall_material) << "\n";
  out << "run dt " << number(c.dt) << " steps " << c.steps << "\n";
  for (const Atom& a : c.atoms)
    out << "atom " << a.id << " " << a.type << " " << number(a.radius) << " " << number(a.mass) << " " << vec_words(a.x)
        << " " << vec_words(a.v) << " " << vec_words(a.omega) << "\n";
  for (const FinalAtom& a : c.final_atoms)
    out << "final " << a.id << " " << vec_words(a.x) << " " << vec_words(a.v) << " " << vec_words(a.omega) << " "
        << vec_words(a.force) << " " << vec_words(a.torque) << "\n";
  for (const ContactRecord& r : c.contacts) {
    out << "contact " << r.id_i << " " << r.id_j << " " << number(r.normal_force) << " " << number(r.tangential_force)
        << " " << number(r.rolling_torque) << " " << number(r.twisting_torque) << " " << number(r.contact_radius) << " "
        << number(r.overlap) << " " << r.state << " history";
    for (double h : r.history) out << " " << number(h);
    out << "\n";
  }
  out << "end\n";
}

namespace detail {
inline Material read_material(std::istream& in) {
  Material m{0, 0, 0, 0, 0, 0};
  core::MaterialInput input;
  for (int k = 0; k < core::material_keyword_count; ++k) {
    std::string keyword, value;
    in >> keyword >> value;
    const core::KeywordResult r = core::parse_material_keyword(keyword.c_str(), value.c_str(), input);
    if (r.used == 0 || !r.ok()) throw std::runtime_error("golden file: bad material word '" + keyword + "'");
  }
  const std::string problem = core::check_material(input);
  if (!problem.empty()) throw std::runtime_error("golden file: " + problem);
  m = input.material();
  return m;
}
inline Vec3 read_vec(std::istream& in) {
  Vec3 v;
  in >> v.x >> v.y >> v.z;
  return v;
}
}  // namespace detail

inline std::vector<Case> read(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open golden file " + path);
  std::vector<Case> cases;
  std::string line;
  Case c;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "case") {
      c = Case{};
      in >> c.name;
    } else if (word == "ntypes") {
      in >> c.ntypes;
    } else if (word == "settings") {
      for (std::string w; in >> w;) c.settings.push_back(w);
    } else if (word == "coeff") {
      Coeff k;
      in >> k.i >> k.j;
      k.material = detail::read_material(in);
      c.coeffs.push_back(k);
    } else if (word == "wall") {
      std::string style;
      in >> style >> c.wall_z;
      c.wall = true;
      c.wall_material = detail::read_material(in);
    } else if (word == "run") {
      std::string dt_word, steps_word;
      in >> dt_word >> c.dt >> steps_word >> c.steps;
    } else if (word == "atom") {
      Atom a;
      in >> a.id >> a.type >> a.radius >> a.mass;
      a.x = detail::read_vec(in), a.v = detail::read_vec(in), a.omega = detail::read_vec(in);
      c.atoms.push_back(a);
    } else if (word == "final") {
      FinalAtom a;
      in >> a.id;
      a.x = detail::read_vec(in), a.v = detail::read_vec(in), a.omega = detail::read_vec(in);
      a.force = detail::read_vec(in), a.torque = detail::read_vec(in);
      c.final_atoms.push_back(a);
    } else if (word == "contact") {
      ContactRecord r;
      std::string history_word;
      in >> r.id_i >> r.id_j >> r.normal_force >> r.tangential_force >> r.rolling_torque >> r.twisting_torque >>
          r.contact_radius >> r.overlap >> r.state >> history_word;
      for (double h; in >> h;) r.history.push_back(h);
      c.contacts.push_back(r);
    } else if (word == "end") {
      cases.push_back(c);
    } else {
      throw std::runtime_error("golden file: unknown line '" + line + "'");
    }
    if (in.fail() && !in.eof()) throw std::runtime_error("golden file: unreadable line '" + line + "'");
  }
  return cases;
}

}  // namespace golden
}  // namespace adpack
