"""Validity estimates of an example scene, from physics.md (§2, 9.5, 9.6, 12.5), independent of the plugin.

For the smallest pair of particles (radius r, density rho) hitting each other, or the wall, at speed V:
- the Hertz estimate of the largest overlap, delta_max = (15 m* V^2 / (16 E* sqrt(R)))^(2/5), which must stay
  well below the radius (here: below 10 % of the smaller radius), or the material is too soft for the impact;
- the advised time step min(t_c/50, T0/50, T_R/5): the Hertz contact time t_c = 2.868 (m*^2/(R E*^2 V))^(1/5),
  the JKR oscillation period T0 = 6.313 t* (adhesive pairs only), the Rayleigh time T_R.

Usage: python3 examples/scene_check.py E nu w r_min rho V [dt]   (any consistent units; prints the numbers)
"""
from __future__ import annotations

import math
import sys


def effective_modulus(E: float, nu: float) -> float:
    return E / (2.0 * (1.0 - nu * nu))  # (1.4), one material


def estimates(E: float, nu: float, w: float, r: float, rho: float, V: float) -> dict[str, float]:
    m = 4.0 / 3.0 * math.pi * r**3 * rho
    E_eff = effective_modulus(E, nu)
    out = {}
    for name, R, m_eff in (("pair", r / 2.0, m / 2.0), ("wall", r, m)):
        delta_max = (15.0 * m_eff * V * V / (16.0 * E_eff * math.sqrt(R))) ** 0.4
        t_c = 2.868265699195333 * (m_eff * m_eff / (R * E_eff * E_eff * V)) ** 0.2
        out[f"{name} delta_max/r"] = delta_max / r
        out[f"{name} t_c"] = t_c
        if w > 0.0:
            F_C = 1.5 * math.pi * w * R
            a0 = (4.5 * math.pi * w * R * R / E_eff) ** (1.0 / 3.0)
            delta_C = a0 * a0 / (2.0 * 6.0 ** (1.0 / 3.0) * R)
            t_star = math.sqrt(m_eff * delta_C / F_C)
            out[f"{name} T0"] = 6.313 * t_star
            out[f"{name} v*"] = math.sqrt(F_C * delta_C / m_eff)
    G = E / (2.0 * (1.0 + nu))
    out["T_R"] = math.pi * r * math.sqrt(rho / G) / (0.1631 * nu + 0.8766)
    times = [out["pair t_c"] / 50.0, out["wall t_c"] / 50.0, out["T_R"] / 5.0]
    times += [out[k] / 50.0 for k in out if k.endswith("T0")]
    out["advised dt"] = min(times)
    return out


def main(argv: list[str]) -> int:
    if len(argv) not in (7, 8):
        print(__doc__)
        return 2
    E, nu, w, r, rho, V = map(float, argv[1:7])
    for key, value in estimates(E, nu, w, r, rho, V).items():
        print(f"{key:18s} {value:.4g}")
    if len(argv) == 8:
        print(f"{'dt':18s} {float(argv[7]):.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
