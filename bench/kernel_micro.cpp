// Micro-benchmark of the contact kernel outside LAMMPS: the cost of core::compute_contact and of its
// parts on the contacts of bench/lattice_box.lmp (13 824 spheres, 41 472 compressed contacts, overlap
// 2 nm +- 10 %, random velocities and spins of the scene's scale), to cross-check the sampling profile of
// bench/profile_breakdown.py and to size the candidate optimisations of docs/notes/performance-2026-12.md. Each
// measurement is the median of --sweeps sweeps over all contacts, sweeps of all kernels interleaved.
// "throughput" kernels treat the contacts independently (the CPU may overlap consecutive contacts);
// "latency" kernels make each contact's input depend on the previous result (x + 0.0 * previous, which
// the compiler may not fold), so the time is that of the dependency chain — closer to the real contact
// loop, whose ~1000-instruction iterations leave little room to overlap one contact's chain with the next.
// Reads plugin/core only; nothing here is used by the plugin.
//
//   .venv/bin/python bench/kernel_micro.py   (builds this file with the release flags, runs it, writes JSON)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/contact.hpp"

namespace core = adpack::core;

namespace {

using Full = core::Effects<true, true, true, true, true>;
using JkrDamping = core::Effects<true, true, false, false, false>;
using HertzOnly = core::Effects<false, false, false, false, false>;

// cbrt without libm: exponent/3 bit trick for the first guess, then Newton steps; relative error
// below 1 ulp after the last step for normal positive doubles (checked in main against std::cbrt).
inline double cbrt_newton(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int k = 0; k < 4; ++k) y = y - (y * y * y - x) / (3.0 * y * y);
  return y;
}

// Candidate for the steady state of a contact (docs/notes/performance-2026-12.md): the JKR relation
// delta = a^2/R - sqrt(2 pi w a / E) is, in u = sqrt(a), the quartic f(u) = u^4/R - c u - delta with
// c = sqrt(2 pi w / E) (a per-type-pair constant), increasing on the physical branch (4 u^3/R > c).
// Newton from the previous step's root: no cbrt, no sqrt; a^3 = u^6, sqrt(8 pi w E a^3) = sqrt(8 pi w E) u^3.
inline double jkr_root_newton(double delta, double u, double inv_R, double c, int steps) {
  for (int k = 0; k < steps; ++k) {
    const double u3 = u * u * u;
    u -= (u3 * u * inv_R - c * u - delta) / (4.0 * u3 * inv_R - c);
  }
  return u;
}

struct Scene {
  std::vector<core::ContactInput> inputs;
  std::vector<double> history;  // Full::history_size per contact
};

Scene make_scene(int contacts) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double r = 1e-6, rho = 2500.0, m = rho * 4.0 / 3.0 * core::pi * r * r * r;
  Scene s;
  for (int c = 0; c < contacts; ++c) {
    core::ContactInput in{};
    core::Vec3 n{0.0, 0.0, 0.0};
    (c % 3 == 0 ? n.x : c % 3 == 1 ? n.y : n.z) = 1.0;  // lattice axes, tilted slightly
    n = n + core::Vec3{1e-3 * gauss(rng), 1e-3 * gauss(rng), 1e-3 * gauss(rng)};
    in.normal = n / core::norm(n);
    in.overlap = 2e-9 * (1.0 + 0.1 * uniform(rng));
    in.radius_i = in.radius_j = r;
    in.effective_radius = 0.5 * r;
    in.effective_mass = 0.5 * m;
    const double v = 0.01 * std::sqrt(2.0), w = 0.01 / r * std::sqrt(2.0);
    in.relative_velocity = {v * gauss(rng), v * gauss(rng), v * gauss(rng)};
    in.omega_i = {w * gauss(rng), w * gauss(rng), w * gauss(rng)};
    in.omega_j = {w * gauss(rng), w * gauss(rng), w * gauss(rng)};
    in.dt = 2e-10;
    s.inputs.push_back(in);
  }
  s.history.assign(static_cast<size_t>(contacts) * Full::history_size, 0.0);
  return s;
}

volatile double sink;

}  // namespace

int main(int argc, char** argv) {
  int contacts = 41472, sweeps = 41;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (std::string(argv[k]) == "--contacts") contacts = std::atoi(argv[k + 1]);
    if (std::string(argv[k]) == "--sweeps") sweeps = std::atoi(argv[k + 1]);
  }
  Scene s = make_scene(contacts);
  const core::PairParameters p =
      core::same_material(core::Material{1e9, 0.3, 0.03, 0.7, 0.3, 0.01}, core::DampingRule::exact);
  const core::ContactRules rules{};
  const double dC3 = core::critical_overlap_cubed(p.E_eff, p.w, 0.5e-6);

  // Newton seeds: the root u = sqrt(a) of the previous step, taken at overlap delta (1 - step_change)
  const double step_change = 1e-3;  // relative change of delta per step (scene: v dt / delta0 ~ 1e-3)
  const double c_jkr = std::sqrt(2.0 * core::pi * p.w / p.E_eff), sqrt_8piwE = std::sqrt(8.0 * core::pi * p.w * p.E_eff);
  std::vector<double> seed(contacts);
  for (int c = 0; c < contacts; ++c)
    seed[c] = std::sqrt(core::jkr_contact_radius(s.inputs[c].overlap * (1.0 - step_change), dC3, 0.5e-6));
  double newton_error[4] = {0, 0, 0, 0};
  for (int c = 0; c < contacts; ++c) {
    const double a = core::jkr_contact_radius(s.inputs[c].overlap, dC3, 0.5e-6);
    for (int steps = 1; steps <= 3; ++steps) {
      const double u = jkr_root_newton(s.inputs[c].overlap, seed[c], 2e6, c_jkr, steps);
      newton_error[steps] = std::max(newton_error[steps], std::fabs(u * u / a - 1.0));
    }
  }

  // worst relative error of cbrt_newton on the arguments the kernel passes to cbrt
  double worst = 0.0;
  for (const auto& in : s.inputs) {
    const double d = in.overlap, d3 = d * d * d;
    const double arg = 2.0 * dC3 + d3 + 2.0 * std::sqrt(dC3 * (dC3 + d3));
    worst = std::max(worst, std::fabs(cbrt_newton(arg) / std::cbrt(arg) - 1.0));
  }

  struct Kernel {
    const char* name;
    std::function<double()> sweep;
  };
  auto over_contacts = [&](auto body) {
    return [&, body]() {
      double acc = 0.0;
      for (int c = 0; c < contacts; ++c) acc += body(c);
      return acc;
    };
  };
  // body(c, chained overlap) -> result; the next contact's overlap waits for it
  auto chained = [&](auto body) {
    return [&, body]() {
      double previous = 0.0, acc = 0.0;
      for (int c = 0; c < contacts; ++c) {
        previous = body(c, s.inputs[c].overlap + 0.0 * previous);
        acc += previous;
      }
      return acc;
    };
  };
  std::vector<Kernel> kernels = {
      {"compute_contact, all effects", over_contacts([&](int c) {
         return core::compute_contact<Full>(s.inputs[c], p, rules, &s.history[c * Full::history_size]).force_i.x;
       })},
      {"compute_contact, JKR + damping", over_contacts([&](int c) {
         return core::compute_contact<JkrDamping>(s.inputs[c], p, rules, &s.history[c * Full::history_size])
             .force_i.x;
       })},
      {"compute_contact, Hertz only", over_contacts([&](int c) {
         return core::compute_contact<HertzOnly>(s.inputs[c], p, rules, &s.history[c * Full::history_size])
             .force_i.x;
       })},
      {"jkr_contact_radius", over_contacts([&](int c) {
         return core::jkr_contact_radius(s.inputs[c].overlap, dC3, s.inputs[c].effective_radius);
       })},
      {"jkr_contact_radius + adhesive force + F_ne", over_contacts([&](int c) {
         const double R = s.inputs[c].effective_radius;
         const double a = core::jkr_contact_radius(s.inputs[c].overlap, dC3, R);
         return (4.0 / 3.0) * p.E_eff * a * a * a / R - core::jkr_adhesive_force(p.E_eff, p.w, a);
       })},
      {"critical_overlap_cubed (delta_C^3 per contact)", over_contacts([&](int c) {
         return core::critical_overlap_cubed(p.E_eff, p.w, s.inputs[c].effective_radius);
       })},
      {"std::cbrt of the kernel's argument", over_contacts([&](int c) {
         const double d = s.inputs[c].overlap, d3 = d * d * d;
         return std::cbrt(2.0 * dC3 + d3 + 2.0 * std::sqrt(dC3 * (dC3 + d3)));
       })},
      {"cbrt_newton of the same argument", over_contacts([&](int c) {
         const double d = s.inputs[c].overlap, d3 = d * d * d;
         return cbrt_newton(2.0 * dC3 + d3 + 2.0 * std::sqrt(dC3 * (dC3 + d3)));
       })},
      {"one sqrt (damping: alpha sqrt(m* k_N))", over_contacts([&](int c) {
         return p.alpha * std::sqrt(s.inputs[c].effective_mass * s.inputs[c].overlap * 1e9);
       })},
      {"empty loop (load one input)", over_contacts([&](int c) { return s.inputs[c].overlap; })},
      {"latency: compute_contact, all effects", chained([&](int c, double delta) {
         core::ContactInput in = s.inputs[c];
         in.overlap = delta;
         return core::compute_contact<Full>(in, p, rules, &s.history[c * Full::history_size]).force_i.x;
       })},
      {"latency: compute_contact, JKR + damping", chained([&](int c, double delta) {
         core::ContactInput in = s.inputs[c];
         in.overlap = delta;
         return core::compute_contact<JkrDamping>(in, p, rules, &s.history[c * Full::history_size]).force_i.x;
       })},
      {"latency: compute_contact, Hertz only", chained([&](int c, double delta) {
         core::ContactInput in = s.inputs[c];
         in.overlap = delta;
         return core::compute_contact<HertzOnly>(in, p, rules, &s.history[c * Full::history_size]).force_i.x;
       })},
      {"latency: jkr_contact_radius", chained([&](int c, double delta) {
         return core::jkr_contact_radius(delta, dC3, s.inputs[c].effective_radius);
       })},
      {"latency: jkr_contact_radius + adhesive force + F_ne", chained([&](int c, double delta) {
         const double R = s.inputs[c].effective_radius;
         const double a = core::jkr_contact_radius(delta, dC3, R);
         return (4.0 / 3.0) * p.E_eff * a * a * a / R - core::jkr_adhesive_force(p.E_eff, p.w, a);
       })},
      {"latency: Newton for u = sqrt(a), 2 steps from the previous root, + F_ne", chained([&](int c, double delta) {
         const double R = s.inputs[c].effective_radius;
         const double u = jkr_root_newton(delta, seed[c], 1.0 / R, c_jkr, 2);
         const double u3 = u * u * u;
         return (4.0 / 3.0) * p.E_eff * u3 * u3 / R - sqrt_8piwE * u3;
       })},
      {"latency: Newton for u = sqrt(a), 3 steps from the previous root, + F_ne", chained([&](int c, double delta) {
         const double R = s.inputs[c].effective_radius;
         const double u = jkr_root_newton(delta, seed[c], 1.0 / R, c_jkr, 3);
         const double u3 = u * u * u;
         return (4.0 / 3.0) * p.E_eff * u3 * u3 / R - sqrt_8piwE * u3;
       })},
      {"latency: std::cbrt of the kernel's argument", chained([&](int, double d) {
         const double d3 = d * d * d;
         return std::cbrt(2.0 * dC3 + d3 + 2.0 * std::sqrt(dC3 * (dC3 + d3)));
       })},
      {"latency: cbrt_newton of the same argument", chained([&](int, double d) {
         const double d3 = d * d * d;
         return cbrt_newton(2.0 * dC3 + d3 + 2.0 * std::sqrt(dC3 * (dC3 + d3)));
       })},
      {"latency: one sqrt", chained([&](int c, double d) {
         return std::sqrt(s.inputs[c].effective_mass * d);
       })},
      {"latency: empty chain", chained([&](int, double d) { return d; })},
  };
  for (int warm = 0; warm < 3; ++warm)
    for (auto& k : kernels) sink = k.sweep();
  std::vector<std::vector<double>> ns(kernels.size());
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (size_t k = 0; k < kernels.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      sink = kernels[k].sweep();
      const auto t1 = std::chrono::steady_clock::now();
      ns[k].push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / contacts);
    }
  std::printf("%d contacts, median of %d interleaved sweeps, ns per contact\n", contacts, sweeps);
  for (size_t k = 0; k < kernels.size(); ++k) {
    std::vector<double> v = ns[k];
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    std::printf("%8.2f  %s\n", v[v.size() / 2], kernels[k].name);
  }
  std::printf("cbrt_newton: worst relative error against std::cbrt %.2e\n", worst);
  std::printf("Newton for u = sqrt(a) from the root at delta (1 - %.0e): worst relative error of a against "
              "jkr_contact_radius after 1, 2, 3 steps: %.2e %.2e %.2e\n", step_change, newton_error[1],
              newton_error[2], newton_error[3]);
  return 0;
}
