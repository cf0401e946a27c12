"""Flag parsing shared by sub-commands."""

from __future__ import annotations

import argparse
import tomllib
from typing import Any

from ..errors import UserError
from ..targets import DEFAULT_TARGET, PRECISIONS, TARGETS


def parse_value(text: str, where: str) -> Any:
    """``64`` -> 64, ``0.8,0.2,0.2`` or ``[0.8, 0.2, 0.2]`` -> a list, ``course`` -> a string."""
    raw = text.strip()
    if "," in raw and not raw.startswith("["):
        raw = f"[{raw}]"
    try:
        return tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        if raw.replace("_", "").isalnum():
            return raw
        raise UserError(f"{where}: cannot read the value '{text}'") from None


def key_values(items: list[str] | None, flag: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise UserError(f"{flag} {item!r} must be NAME=VALUE")
        out[name.strip()] = parse_value(value, f"{flag} {item}")
    return out


def add_target_flags(parser: argparse.ArgumentParser, default: str | None = DEFAULT_TARGET) -> None:
    parser.add_argument("--target", default=default, metavar="TARGET",
                        help=f"GLSL dialect: {', '.join(TARGETS)} (default {DEFAULT_TARGET})")
    parser.add_argument("--precision", default="highp", metavar="PRECISION",
                        help=f"float precision on ES targets: {', '.join(PRECISIONS)}")
