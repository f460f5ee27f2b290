"""LAMMPS's unit styles as the tests convert a physical scene into them: the SI value of one length, mass and
time unit of each style and LAMMPS's own factors mvv2e and nktv2p (update.cpp), from which the energy, force and
pressure units follow, so that a scene converted from SI is the SI scene to round-off."""

from __future__ import annotations

from dataclasses import dataclass

AMU = 1e-3 / 6.02214076e23  # kg: 1 g/mol


@dataclass(frozen=True)
class UnitStyle:
    """SI value of one length, mass and time unit of a style, and its LAMMPS factors mvv2e and nktv2p."""

    name: str
    length: float
    mass: float
    time: float
    mvv2e: float = 1.0
    nktv2p: float = 1.0

    @property
    def energy(self) -> float:  # J: LAMMPS's energy unit is mass length^2 / time^2 / mvv2e
        return self.mass * self.length**2 / self.time**2 / self.mvv2e

    @property
    def force(self) -> float:
        return self.energy / self.length

    @property
    def pressure(self) -> float:  # Pa: nktv2p energy/volume is one pressure unit
        return self.energy / self.length**3 / self.nktv2p

    @property
    def speed(self) -> float:
        return self.length / self.time


STYLES = [
    UnitStyle("si", 1.0, 1.0, 1.0),
    UnitStyle("cgs", 1e-2, 1e-3, 1.0),
    UnitStyle("micro", 1e-6, 1e-15, 1e-6),
    UnitStyle("nano", 1e-9, 1e-21, 1e-9),
    UnitStyle("lj", 1e-6, 1e-15, 1e-6),  # sigma = 1 um, m = 1 pg, epsilon = 1e-15 J, so tau = 1 us
    UnitStyle("metal", 1e-10, AMU, 1e-12, mvv2e=1.0364269e-4, nktv2p=1.6021765e6),
    UnitStyle("real", 1e-10, AMU, 1e-15, mvv2e=48.88821291**2, nktv2p=68568.415),
]
SI = STYLES[0]
