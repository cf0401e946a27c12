"""shadergen: one minimal GLSL vertex/fragment pair per material x light set.

>>> from shadergen import compose, material, light
>>> pair = compose(material("lambert", "blinn_phong"), [light("directional")])
>>> pair.vertex, pair.fragment, pair.manifest, pair.key
"""

from __future__ import annotations

from . import _startup  # noqa: F401, I001 - first: a Ctrl-C during the imports below

from .version import __version__  # noqa: E402

from .compose import PairSpec, ShaderPair, Variable, clear_cache, compose  # noqa: E402
from .errors import ComposeError, UserError, ValidationFailure  # noqa: E402
from .lightset import Light, LightSet, light  # noqa: E402
from .material import Material, material  # noqa: E402
from .modules import BrdfModule, Call, Derived, LightModule, Need, QuantizerModule, Uniform  # noqa: E402
from .params import Param  # noqa: E402
from .registry import DEFAULT_REGISTRY, Registry  # noqa: E402
from . import module_check  # noqa: E402, F401 - installs the GLSL check of registration
from .user_modules import load_file as load_modules, register  # noqa: E402
from .targets import TARGETS, Target  # noqa: E402

__all__ = [
    "BrdfModule", "Call", "ComposeError", "Derived", "DEFAULT_REGISTRY", "Light", "LightModule", "LightSet",
    "Material", "Need", "PairSpec", "Param", "QuantizerModule", "Registry", "ShaderPair",
    "TARGETS", "Target", "Uniform", "UserError", "ValidationFailure", "Variable",
    "clear_cache", "compose", "light", "load_modules", "material", "register",
]
