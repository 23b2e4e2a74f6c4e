"""Symbolic derivations of the marine-craft port-Hamiltonian models (paper section III)
and of the v-dPBC tracking controllers (section IV), imported as ``marine_ph.derivations``.

This package knows nothing of code generation: it turns a vessel file into SymPy
expressions and checks the paper's identities on them.
"""

from .model import Model
from .pipeline import derive
from .vessel import Vessel, VesselError, load_vessel

__all__ = ["Model", "Vessel", "VesselError", "derive", "load_vessel"]
