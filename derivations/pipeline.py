"""From a validated vessel to everything the paper derives for it: section III, then section IV.

The model of section III (:mod:`derivations.model`) knows nothing of the controllers;
the tracking laws of section IV (:mod:`derivations.controllers`) are built on it, and
:func:`derive` returns one frozen :class:`~derivations.model.Model` holding the
functions of both.
"""

from __future__ import annotations

import dataclasses

from .controllers import derive_controllers
from .integral import derive_integral_controllers
from .model import Model, derive_model
from .vessel_types import Vessel


def derive(vessel: Vessel) -> Model:
    """Derive the body (eq. pH-body) and inertial (eq. pH-inertial, eq. pH-inertial-alternative) models,
    and both tracking controllers (eq. controlaw1, eq. controlaw1-inertial) built on them, plain and with integral
    action (derivations.integral)."""
    model = derive_model(vessel)
    laws = [*derive_controllers(model), *derive_integral_controllers(model)]
    functions = {**model.functions, **{f.name: f for f in laws}}
    return dataclasses.replace(model, functions=functions)
