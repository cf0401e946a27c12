"""Hostile API cases of a material's flat values (issue 26, "one value shape"):
``material(..., sigma2=..., ns=...)`` as a scene file and ``--param`` name them."""

from __future__ import annotations

from .cases import ApiCase


def _api() -> list[ApiCase]:
    import shadergen as s
    from shadergen.output import Output

    def on(**params: object) -> object:
        return s.material("oren_nayar", "blinn_phong", **params)  # type: ignore[arg-type]

    return [
        ApiCase("material(sigma2=nan) flat", lambda: on(sigma2=float("nan")),
                "oren_nayar.sigma2 = nan must be finite"),
        ApiCase("material(ns=1e39) flat", lambda: on(ns=1e39),
                "blinn_phong.ns = 1e+39 is outside [0, 1e+06]"),
        ApiCase("material(sigma2=[0.1, 0.2]) flat", lambda: on(sigma2=[0.1, 0.2]),
                "oren_nayar.sigma2 = [0.1, 0.2] must be a number"),
        ApiCase("material(ns='32') flat", lambda: on(ns="32"),
                "blinn_phong.ns = '32' must be a number"),
        ApiCase("material(sigma=...) flat, a misspelt name", lambda: on(sigma=0.3),
                "material('oren_nayar', 'blinn_phong'): no parameter 'sigma' (did you mean "
                "'sigma2'?); this material takes ka, kd, ks (colours), sigma2 (oren_nayar: "),
        ApiCase("material(**{'a\\nb': 1}) flat, a control character in the name",
                lambda: on(**{"a\nb": 1}), "no parameter 'a\\nb'"),
        ApiCase("material(ns=..., specular_params={'ns': ...}) given twice",
                lambda: on(ns=20, specular_params={"ns": 30}),
                "'ns' is given twice, as ns= and in specular_params"),
        ApiCase("Material.with_params(sigma=...)",
                lambda: on().with_params(sigma=0.3),  # type: ignore[attr-defined]
                "material('oren_nayar', 'blinn_phong').with_params: no parameter 'sigma'"),
        ApiCase("Output(dither='blue')", lambda: Output("none", "srgb", dither="blue"),
                "unknown dither 'blue'"),
        ApiCase("Output(dither=None)", lambda: Output("none", "srgb", dither=None),  # type: ignore[arg-type]
                "unknown dither None"),
    ]


API_CASES: list[ApiCase] = _api()
