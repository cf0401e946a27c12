"""A user's anisotropic BRDF (a test fixture, written as a newcomer writes one): Ward's
lobe, which needs the tangent. ``shadergen accuracy --module ward.py`` measures it
against the float64 reference below; ward.glsl beside it is the GPU's formula."""

import numpy as np

from shadergen import BrdfModule, Need, Param, register


def _dot(a, b):
    return np.einsum("ij,ij->i", a, b)


@register
class Ward(BrdfModule):
    name = "ward"
    title = "Ward"
    summary = "S = N.L exp(-((H.T/ax)^2 + (H.B/ay)^2) / (N.H)^2), B = N x T"
    role = "specular"
    function = "ward"
    needs = frozenset({Need.N, Need.T, Need.L, Need.H})
    params = (Param("alpha_x", "float", 0.2, 0.05, 1.0, "lobe width along the tangent"),
              Param("alpha_y", "float", 0.6, 0.05, 1.0, "lobe width across the tangent"))

    @staticmethod
    def _parts(N, T, L, V, alpha_x, alpha_y):
        """N.L, N.H, x = H.T / ax, y = H.B / ay and the exponent E = (x^2 + y^2) / N.H^2
        (0 where N.H <= 0: no half vector above the surface, nothing reflected)."""
        H = L + V
        length = np.linalg.norm(H, axis=1, keepdims=True)
        H = np.divide(H, length, out=np.zeros_like(H), where=length > 0)
        nh = _dot(N, H)
        x = _dot(H, T) / alpha_x
        y = _dot(H, np.cross(N, T)) / alpha_y
        with np.errstate(divide="ignore", invalid="ignore"):
            E = np.where(nh > 0, (x * x + y * y) / np.maximum(nh, 1e-300) ** 2, np.inf)
        return _dot(N, L), nh, x, y, E

    @classmethod
    def reference(cls, N, L, V, *, T, options=None, precision="highp", alpha_x=0.2,
                  alpha_y=0.6):
        """float64 reference: the formula where N.L > 0 and N.H > 0, else 0 (the lobe's
        limit; exp(-E) is 0 in float64 long before the shader's N.H < 1/64 cut)."""
        nl, nh, _, _, E = cls._parts(N, T, L, V, alpha_x, alpha_y)
        return np.where((nl > 0) & (nh > 0), nl * np.exp(-E), 0.0)

    @classmethod
    def error_budget(cls, options, N, L, V, params, value, p, *, T):
        """What the shader's own arithmetic adds (the dots' rounding, N's, T's, L's and
        V's, is explored by the harness): x and y divide (5u) and square (2 x 5u + u),
        the sum u, N.H^2 u, the division 5u: 18u relative on E; B = cross(N, T) is off
        by 3u per component (two products and a difference of unit vectors), so H.B by
        3 sqrt(3) u < 6u, y by 6u / ay and E by 12u |y| / (ay N.H^2); exp(-E) adds
        (3 + 2E) ULP = 6u + 4uE relative (Vulkan's exp), the product by N.L u."""
        ax, ay = params["alpha_x"], params["alpha_y"]
        _, nh, _, y, E = cls._parts(N, T, L, V, ax, ay)
        E = np.where(np.isfinite(E), E, 0.0)  # where value is 0
        cross = 12.0 * p.u * np.abs(y) / (ay * np.maximum(nh, 1.0 / 64.0) ** 2)
        return value * (22.0 * p.u * E + cross + 7.0 * p.u)
