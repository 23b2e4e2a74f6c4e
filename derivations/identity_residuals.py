"""Residual measures of the identity catalog: relative errors over a batch of sample points."""

from __future__ import annotations

import numpy as np
import sympy as sp

from . import reproducible as rp


def rel(lhs: np.ndarray, rhs: np.ndarray, scale: np.ndarray | None = None) -> float:
    """max over points of |lhs - rhs|_inf / scale, scale = max(|lhs|, |rhs|) per point by default."""
    n = lhs.shape[0]
    diff = np.abs(lhs - rhs).reshape(n, -1).max(axis=1)
    if scale is None:
        scale = np.maximum(np.abs(lhs).reshape(n, -1).max(axis=1), np.abs(rhs).reshape(n, -1).max(axis=1))
    scale = np.maximum(scale, 1e-300)
    return float(np.max(diff / scale))


def matvec(A: np.ndarray, x: np.ndarray) -> np.ndarray:
    return rp.einsum("nij,nj->ni", A, x)


def quad(x: np.ndarray, A: np.ndarray, y: np.ndarray) -> np.ndarray:
    return rp.einsum("ni,nij,nj->n", x, A, y)


def norm(x: np.ndarray) -> np.ndarray:
    return np.abs(x).reshape(x.shape[0], -1).max(axis=1)


def symbolic_zero(mat: sp.Matrix) -> tuple[float, str]:
    residual = mat.applyfunc(sp.expand)
    nonzero = [e for e in residual if e != 0]
    return (0.0, "exact") if not nonzero else (float("inf"), f"residual {nonzero[0]}")
