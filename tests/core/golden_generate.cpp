// Writes tests/golden/golden_forces.txt: the golden configurations x effect sets of golden.hpp, run by the
// core. Run it only when the law is meant to change (then say why in the commit):
//   build/tests/core/adpack_golden_generate tests/golden/golden_forces.txt
// Configurations: micron spheres of two materials (r = 1 and 1.5 um), oblique approaches with spin, a
// pair separating from an overlap (necking and, for some rules, a break), a triplet with an explicit unlike
// pair_coeff, a sphere on a zplane wall with a second sphere on top, and an oblique spinning impact from a
// gap that touches, bounces and breaks within the run (the onset and break events of physics.md (3.3)-(3.5)). dt = 5e-10 s is below the advised
// timestep of these particles (about 6e-10 s, physics.md 12.5).
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "golden.hpp"

using adpack::core::Material;
using adpack::core::Vec3;
using namespace adpack::golden;

namespace {

constexpr double pi = 3.14159265358979323846;
const Material silica{1e9, 0.3, 0.03, 0.7, 0.3, 0.01};
const Material harder{2e9, 0.25, 0.05, 0.5, 0.4, 0.02};
const Material unlike{1.5e9, 0.28, 0.02, 0.6, 0.35, 0.015};
constexpr double r1 = 1e-6, r2 = 1.5e-6, rho = 2500.0;

double mass(double r) { return 4.0 / 3.0 * pi * r * r * r * rho; }

Atom atom(int id, int type, double r, Vec3 x, Vec3 v, Vec3 w) { return Atom{id, type, r, mass(r), x, v, w}; }

struct Configuration {
  std::string name;
  int ntypes;
  std::vector<Coeff> coeffs;
  bool wall;
  std::vector<Atom> atoms;
  int steps;
};

std::vector<Configuration> configurations() {
  const double c = 10e-6;  // the scenes sit around (c, c, c), far from any box edge
  std::vector<Configuration> list;
  // two equal spheres touching (overlap 1 nm), approaching obliquely and spinning
  list.push_back({"oblique",
                  1,
                  {{1, 1, silica}},
                  false,
                  {atom(1, 1, r1, {c, c, c}, {0.15, 0.05, -0.02}, {1e5, -2e5, 3e5}),
                   atom(2, 1, r1, {c + 2 * r1 - 1e-9, c + 1e-8, c - 2e-8}, {-0.15, -0.05, 0.03}, {-2e5, 1e5, -1e5})},
                  50});  // ends in compression, for every rule
  // unequal spheres of two (mixed) materials pulled apart from an overlap of 4 nm: the neck
  list.push_back({"separating",
                  2,
                  {{1, 1, silica}, {2, 2, harder}},
                  false,
                  {atom(1, 1, r1, {c, c, c}, {-0.2, 0.01, 0.0}, {0.0, 3e4, 2e5}),
                   atom(2, 2, r2, {c + r1 + r2 - 4e-9, c, c + 3e-8}, {0.2, -0.01, 0.02}, {1e4, 0.0, -1e5})},
                  50});  // ends necked (delta < 0), or broken for break pulloff
  // a bent chain of three, with an explicit unlike pair_coeff 1 2
  list.push_back(
      {"triplet",
       2,
       {{1, 1, silica}, {2, 2, harder}, {1, 2, unlike}},
       false,
       {atom(1, 1, r1, {c, c, c}, {0.05, 0.1, 0.0}, {2e5, 0.0, 0.0}),
        atom(2, 2, r2, {c + r1 + r2 - 3e-9, c, c}, {-0.05, 0.0, 0.05}, {0.0, -1e5, 5e4}),
        atom(3, 1, r1, {c + r1 + r2 - 3e-9, c + r1 + r2 - 2e-9, c + 1e-7}, {0.0, -0.1, -0.05}, {-1e5, 1e5, 0.0})},
       300});
  // a sphere landing obliquely on a zplane wall at z = 0, with a second sphere resting on it
  list.push_back({"wall",
                  1,
                  {{1, 1, silica}},
                  true,
                  {atom(1, 1, r1, {c, c, r1 - 1e-9}, {0.1, -0.05, -0.1}, {0.0, 1e5, -5e4}),
                   atom(2, 1, r1, {c + 3e-8, c, 3 * r1 - 2e-9}, {0.0, 0.05, -0.15}, {-1e5, 0.0, 2e5})},
                  300});
  // two equal spheres 3 nm apart meeting obliquely at 0.9 m/s (5.7 v*: a bounce) with spins: they touch
  // after about 7 steps and break after about 120 more
  list.push_back({"impact",
                  1,
                  {{1, 1, silica}},
                  false,
                  {atom(1, 1, r1, {c, c, c}, {0.45, 0.02, 0.0}, {0.0, 1e5, -2e5}),
                   atom(2, 1, r1, {c + 2 * r1 + 3e-9, c + 2e-7, c - 1e-7}, {-0.45, -0.02, 0.01}, {3e5, 0.0, 1e5})},
                  250});
  return list;
}

struct EffectSet {
  std::string name;
  std::vector<std::string> words;
};

std::vector<EffectSet> effect_sets() {
  const std::vector<std::string> all{"adhesion", "on",      "damping", "on",       "sliding",
                                     "on",       "rolling", "on",      "twisting", "on"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> w = all;
    w.insert(w.end(), extra.begin(), extra.end());
    return w;
  };
  return {
      {"full", all},
      {"hertz", {"adhesion", "off", "damping", "off", "sliding", "off", "rolling", "off", "twisting", "off"}},
      {"adhesion_damping", {"adhesion", "on", "damping", "on", "sliding", "off", "rolling", "off", "twisting", "off"}},
      {"adhesion_damping_sliding",
       {"adhesion", "on", "damping", "on", "sliding", "on", "rolling", "off", "twisting", "off"}},
      {"hertz_friction", with({"adhesion", "off"})},
      {"marshall_pulloff", with({"damping", "marshall", "break", "pulloff", "twist_limit", "0.66666666666666663"})},
      {"reduced", with({"stiffness_scale", "0.01"})},
      {"events", with({"events", "exact"})},
  };
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: adpack_golden_generate OUTPUT\n";
    return 2;
  }
  const std::string path = argv[1];
  const std::string partial = path + ".partial";  // written whole, then renamed over the old file
  {
    std::ofstream out(partial);
    if (!out) {
      std::cerr << "cannot write " << partial << "\n";
      return 1;
    }
    out << "# adpack golden forces, written by tests/core/golden_generate.cpp (format: tests/core/golden.hpp).\n"
        << "# Per case: the pair style keywords, pair_coeff lines, an optional zplane wall, dt and steps, the\n"
        << "# atoms (id type radius mass x v omega), then after the run: per atom x v omega force torque, and per\n"
        << "# contact alive at the end (id_j = 0: the wall) F_N |F_S| |M_R| |M_t| a delta state and the history.\n"
        << "# SI units.\n";
    for (const Configuration& conf : configurations())
      for (const EffectSet& effects : effect_sets()) {
        Case c;
        c.name = conf.name + "/" + effects.name;
        c.ntypes = conf.ntypes;
        c.settings = effects.words;
        c.coeffs = conf.coeffs;
        c.wall = conf.wall;
        c.wall_z = 0.0;
        c.wall_material = silica;
        c.dt = 5e-10;
        c.steps = conf.steps;
        c.atoms = conf.atoms;
        run(c);
        write(out, c);
      }
    if (!out.good()) {
      std::cerr << "error writing " << partial << "\n";
      return 1;
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::cerr << "cannot rename " << partial << " to " << path << "\n";
    return 1;
  }
  return 0;
}
