"""Hard case 3 (issue 6): fast impacts at 10 m/s with the deck's default time step (inputs/model.lmp rule,
dt_factor 0.02), head-on and oblique (impact parameter b = 0.5), for r_p = 1 um (Ad = 1.2e-4, V/v* = 63) and
r_p = 50 um (V/v* = 1650), all other values the deck defaults (E = 1 GPa, nu = 0.3, w = 30 mJ/m^2, e = 0.7,
mu = 0.3, theta = 0.01; all effects on for the oblique impacts).

Asserted, per impact:
- no blow-up: the deck separates the pair and every reported number is finite;
- the largest overlap stays below the undamped Hertz estimate (15 m* V_n^2 / (16 E sqrt(R)))^{2/5} + 10 %,
  and equals the overlap of the reference ODE of physics.md §9 (hard_oracle.head_on) within 2 %;
- the normal restitution e_n (relative normal speed at the break over V_n) equals the effective restitution
  of that ODE at the same V_n/v* within 1 % (head-on and oblique: the normal problem hardly feels the
  sliding), is below e (adhesion only takes energy away), and at V/v* > 1000 is within 1 % of e: the ODE
  gives e_eff/e = 0.9953 at V/v* = 1650 (the §9.3 trend: e_eff -> e as V/v* grows), plus 0.5 % for the time
  discretisation.
"""

import math

import numpy as np
import pytest
from hard_decks import read_json, run_deck
from hard_oracle import alpha_exact, head_on, hertz_max_overlap
from scene import read_table

SPEED = 10.0  # m/s, relative approach speed
CASES = [(1e-6, 0.0), (1e-6, 0.5), (50e-6, 0.0), (50e-6, 0.5)]


@pytest.mark.parametrize("radius,impact_parameter", CASES, ids=[f"r{r * 1e6:g}um-b{b:g}" for r, b in CASES])
def test_fast_impact(lammps, tmp_path, radius, impact_parameter):
    run_deck(
        lammps,
        "collision.lmp",
        tmp_path,
        {"V": SPEED, "r1": radius, "r2": radius, "b": impact_parameter, "print_every": 1},
    )
    params = read_json(tmp_path / "params.json")
    result = read_json(tmp_path / "result.json")
    trace = read_table(tmp_path / "collision.txt")
    assert np.isfinite(trace).all(), "non-finite values in collision.txt"
    assert all(math.isfinite(v) for v in (result["e_n"], result["vn_final"], result["vt_final"]))
    assert result["stuck"] == 0, "a 10 m/s impact must rebound"

    V_n, v_star, delta_C = params["V_n"], params["v_star"], params["delta_C"]
    oracle = head_on(V_n / v_star, alpha_exact(params["e"]))
    hertz = hertz_max_overlap(params["m_eff"], V_n, params["E_eff"], params["R"])
    max_overlap = float(trace[:, 2].max())
    # normal restitution at the break of the contact (first traced step without contact after it): the
    # relative velocity along the line of centres then. The deck stops at that step (fix halt) and
    # reports the same; measured later, an oblique pair's line of centres would have turned towards the
    # relative velocity and e_n would come out too large (0.727 instead of 0.669 at r = 1 um, b = 0.5).
    state = trace[:, 5]
    after_contact = np.nonzero(np.maximum.accumulate(state > 0) & (state == 0))[0]
    assert after_contact.size, "the contact never ended"
    e_n = -trace[after_contact[0], 4] / V_n
    assert e_n == pytest.approx(result["e_n"], rel=1e-6)
    print(
        f"r = {radius:g} m, b = {impact_parameter}: dt = {params['dt']:.4g} s, V_n/v* = {V_n / v_star:.1f}, "
        f"max overlap {max_overlap:.5g} m (ODE {oracle.max_overlap_ratio * delta_C:.5g}, Hertz {hertz:.5g}), "
        f"e_n = {e_n:.5f} (ODE {oracle.restitution:.5f}, e = {params['e']})"
    )

    assert max_overlap < 1.1 * hertz
    assert max_overlap == pytest.approx(oracle.max_overlap_ratio * delta_C, rel=0.02)
    assert e_n == pytest.approx(oracle.restitution, rel=0.01)
    assert e_n < params["e"]
    if V_n / v_star > 1000:
        assert e_n == pytest.approx(params["e"], rel=0.01)
