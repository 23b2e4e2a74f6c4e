"""From a validated vessel to everything the paper derives for it: section III, then section IV.

The model of section III (:mod:`derivations.model`) knows nothing of the controllers;
the tracking laws of section IV (:mod:`derivations.controllers`) are built on it, and
:func:`derive` returns one frozen :class:`~derivations.model.Model` holding the
functions of both.
"""

from __future__ import annotations

import dataclasses

from .controllers import body_controller, controller_symbols, inertial_controller, printed_body_controller, printed_inertial_controller
from .function import Deferred
from .integral import derive_integral_controllers
from .model import Model, derive_model
from .vessel_types import Vessel


def derive(vessel: Vessel) -> Model:
    """Derive the body (eq. pH-body) and inertial (eq. pH-inertial, eq. pH-inertial-alternative) models,
    and both tracking controllers (eq. controlaw1, eq. controlaw1-inertial) built on them, plain and with integral
    action (derivations.integral).

    The laws as the paper prints them (errata E2, E3; those of :func:`derivations.controllers.derive_controllers`
    after the corrected two) are derived when first read from ``functions``: only tests read them."""
    model = derive_model(vessel)
    s = controller_symbols(model.dof)
    laws = [body_controller(model, s), inertial_controller(model, s)]
    printed = [
        Deferred("tau_body_printed", lambda: printed_body_controller(model, s)),
        Deferred("tau_inertial_printed", lambda: printed_inertial_controller(model, s)),
    ]
    functions = {**model.functions.entries(), **{f.name: f for f in [*laws, *printed, *derive_integral_controllers(model)]}}
    return dataclasses.replace(model, functions=functions)
