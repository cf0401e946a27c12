"""The accuracy contract: the hooks a module declares to be in `shadergen accuracy`.

A declaration (shadergen/modules.py) is data: it says what a module computes, not how
its float64 truth or its error budget are computed. Those hooks are the accuracy
harness's, described here as Protocols and looked up here, so that nothing below this
package knows the harness (docs/design.md, "Layers"):

* a light: ``reference(P, values, view=None) -> (L, radiance)`` (an ambient light: its
  radiance alone) and ``light_error_budget(params, P, radiance, p)``;
* a BRDF: ``reference(N, L, V, *, options, precision, **params) -> D or S`` and
  ``error_budget(options, N, L, V, params, value, p)``; a BRDF that needs the tangent
  (``Need.TANGENT``) gets the unit tangent as ``T=`` too, in both;
* a quantizer: ``reference(D, S, **params) -> (D, S)`` and
  ``error_budget(params, D, S, err_d, err_s)``;
* any of them: ``stiff_cases() -> tuple[Case, ...]`` (none by default).

Each is a classmethod of the module (docs/accuracy.md). A module that lacks one the
harness needs gets a UserError naming the module and the signature to declare. The
built-in modules' stiff cases need the harness's own building blocks (materials, light
sets, probe groups), so they live in :mod:`shadergen.accuracy.own_cases`, found by
class as a user module's own ``stiff_cases`` is (cases.py's ``catalogue``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from shadergen.errors import UserError
from shadergen.modules import LightModule
from shadergen.params import Value
from shadergen.precision import Precision

if TYPE_CHECKING:
    from .case_parts import Case


class LightHooks(Protocol):
    """What a light declares to be in the accuracy table."""

    @classmethod
    def reference(cls, P: np.ndarray, values: Mapping[str, Value],
                  view: np.ndarray | None = None) -> Any:
        """float64 reference at camera-space fragments ``P`` (n, 3), ``values`` in scene
        space moved by ``view`` (matV): (L, radiance), both (n, 3); an ambient light
        returns its radiance (n, 3) alone."""

    @classmethod
    def light_error_budget(cls, params: Mapping[str, Value], P: np.ndarray,
                           radiance: np.ndarray, p: Precision) -> np.ndarray:
        """Absolute error (n, 3) the light's own arithmetic adds to ``radiance``."""


class BrdfHooks(Protocol):
    """What a BRDF declares to be in the accuracy table."""

    @classmethod
    def reference(cls, N: np.ndarray, L: np.ndarray, V: np.ndarray, *,
                  options: Mapping[str, str] | None = None, precision: str = "highp",
                  T: np.ndarray | None = None, **params: Any) -> np.ndarray:
        """float64 D or S (n,) at unit rows N, L, V (n, 3): the exact formula of the
        ``options`` chosen, ``params`` scalars or (n,); where it has no value, its limit.
        ``T``: the unit tangent (n, 3), perpendicular to N, given only to a module that
        needs it (``Need.TANGENT``)."""

    @classmethod
    def error_budget(cls, options: Mapping[str, str], N: np.ndarray, L: np.ndarray,
                     V: np.ndarray, params: Mapping[str, Any], value: np.ndarray,
                     p: Precision, *, T: np.ndarray | None = None) -> np.ndarray:
        """Absolute error (n,) the term's own arithmetic (divisions, pow, trig,
        cancellation) adds to ``value``, its reference at exact inputs (``T`` as in
        :meth:`reference`)."""


class QuantizerHooks(Protocol):
    """What a quantizer (toon) declares to be in the accuracy table."""

    @classmethod
    def reference(cls, D: np.ndarray, S: np.ndarray, **params: Any
                  ) -> tuple[np.ndarray, np.ndarray]:
        """float64 remapped (D, S), each (n,), from the terms' references."""

    @classmethod
    def error_budget(cls, params: Mapping[str, Any], D: np.ndarray | None,
                     S: np.ndarray | None, err_d: np.ndarray, err_s: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """Absolute errors of the remapped D and S (None: no such term)."""


class CaseHooks(Protocol):
    @classmethod
    def stiff_cases(cls) -> tuple[Case, ...]:
        """The module's own stiff cases (shadergen.accuracy.cases.Case)."""


_SIGNATURES = {
    ("light", "reference"): "reference(cls, P, values, view=None) -> (L, radiance)",
    ("brdf", "reference"): "reference(cls, N, L, V, *, options, precision, **params) (and "
    "T=, the tangent, for a module that needs Need.TANGENT)",
    ("quantizer", "reference"): "reference(cls, D, S, **params) -> (D, S)",
    ("light", "light_error_budget"): "light_error_budget(cls, params, P, radiance, p) -> the "
    "absolute error (n, 3) its own arithmetic adds (budget.py's rules)",
    ("brdf", "error_budget"): "error_budget(cls, options, N, L, V, params, value, p) -> the "
    "absolute error (n,) its own arithmetic adds (budget.py's precision rules)",
    ("quantizer", "error_budget"): "error_budget(cls, params, D, S, err_d, err_s) -> (error "
    "of D, of S)",
}


def _role(module: type) -> str:
    if issubclass(module, LightModule):
        return "light"
    return "quantizer" if getattr(module, "role", "") == "quantizer" else "brdf"


def _declared(module: type, hook: str) -> Callable[..., Any] | None:
    fn = getattr(module, hook, None)
    return fn if callable(fn) else None


def declares(module: type, hook: str) -> bool:
    """Whether ``module`` declares ``hook`` (its own or inherited)."""
    return _declared(module, hook) is not None


def reference(module: type) -> Callable[..., Any]:
    """The module's float64 ``reference``, or a UserError saying what to declare."""
    fn = _declared(module, "reference")
    if fn is None:
        raise UserError(f"module {getattr(module, 'name', module.__name__)!r} has no float64 "
                        f"`reference` (it declares none); declare "
                        f"{_SIGNATURES[(_role(module), 'reference')]}")
    return fn


def error_budget(module: type) -> Callable[..., Any]:
    """A BRDF's or quantizer's ``error_budget``, or a UserError saying what to declare."""
    fn = _declared(module, "error_budget")
    if fn is None:
        raise UserError(f"module {getattr(module, 'name', module.__name__)!r} declares no "
                        f"error budget: declare {_SIGNATURES[(_role(module), 'error_budget')]}")
    return fn


def light_error_budget(module: type[LightModule]) -> Callable[..., Any]:
    """A light's ``light_error_budget``; by default none where the radiance is a colour
    parameter (a uniform, whose float32 rounding is in the composite's budget,
    tolerance.py), else a UserError saying what to declare."""
    fn = _declared(module, "light_error_budget")
    if fn is not None:
        return fn
    if isinstance(module.radiance, str):
        return _no_error
    raise UserError(f"light {module.name!r} computes its radiance but declares no error "
                    f"budget: declare {_SIGNATURES[('light', 'light_error_budget')]}")


def _no_error(params: Mapping[str, Value], P: np.ndarray, radiance: np.ndarray,
              p: Precision) -> np.ndarray:
    return np.zeros_like(radiance)
