"""Spring, damper, gas-spring and one-sided contact element laws (one element per module).

Convention for every law: ``F`` is the force the element exerts along its own length,
positive when it pushes the two end points apart, and F = −dU/dL where a potential U exists.
A tendon force F maps to joint space as qfrc += J_tendonᵀ F.  Derivations and sources of
the laws: docs/laws.md.
"""
from types import ModuleType
from typing import Literal

from sms_mj.elements import bottoming_spring, contact, damper, gas_spring, legacy_bottoming, linear_spring
from sms_mj.elements.bottoming_spring import (bottoming_spring_energy, bottoming_spring_force, bottoming_spring_stiffness, bottoming_zone)
from sms_mj.elements.contact import contact_energy, contact_force
from sms_mj.elements.damper import damper_force
from sms_mj.elements.gas_spring import gas_spring_energy, gas_spring_force, gas_spring_stiffness, gas_zone
from sms_mj.elements.legacy_bottoming import legacy_bottoming_energy, legacy_bottoming_force, legacy_zone
from sms_mj.elements.linear_spring import linear_spring_energy, linear_spring_force

LawName = Literal["linear_spring", "bottoming_spring", "legacy_bottoming", "damper", "gas_spring", "contact"]
LAWS: dict[LawName, ModuleType] = {
    "linear_spring": linear_spring,
    "bottoming_spring": bottoming_spring,
    "legacy_bottoming": legacy_bottoming,
    "damper": damper,
    "gas_spring": gas_spring,
    "contact": contact,
}
LAW_BY_ID: dict[int, ModuleType] = {mod.LAW_ID: mod for mod in LAWS.values()}
NPARAM_MAX = max(len(mod.PARAMS) for mod in LAWS.values())
NUSER_TENDON = 1 + NPARAM_MAX  # a tendon_user row: the law id and its parameters

__all__ = [
    "LAWS", "LAW_BY_ID", "NPARAM_MAX", "NUSER_TENDON", "LawName",
    "linear_spring_force", "linear_spring_energy", "bottoming_spring_force",
    "bottoming_spring_energy", "bottoming_spring_stiffness", "bottoming_zone",
    "legacy_bottoming_force", "legacy_bottoming_energy", "legacy_zone", "damper_force",
    "gas_spring_force", "gas_spring_energy", "gas_spring_stiffness", "gas_zone", "contact_force", "contact_energy",
]
