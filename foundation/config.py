"""The settings loader: a tree of frozen dataclasses with documented defaults, overridden by a
TOML file and by ``--set key=value``.

The tree itself (every stage's settings) is :class:`drivefeel.settings.Settings`; this module
knows nothing of its fields. A TOML table per dataclass (``[ingest]``, ``[ingest.rules]`` …);
``--set ingest.rules.max_gap_s=0.2`` overrides a single value and is parsed as the type of the
value it replaces. Unknown keys and wrong types are :class:`SettingsError`.
"""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")


class SettingsError(ValueError):
    """A settings file or override that does not fit the settings' fields."""


def _coerce(text: str, current: Any, key: str) -> Any:
    """Parse an override's text as the type of the value it replaces (as TOML when it replaces ``None``)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        if isinstance(current, str) or current is None:
            return text
        raise SettingsError(f"--set {key}={text}: not a valid value for {type(current).__name__}") from None


def _like(value: Any, current: Any) -> Any:
    """TOML's int where a float is expected and arrays where a tuple is, as the setting's type."""
    if isinstance(current, float) and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if isinstance(current, tuple) and isinstance(value, list):
        template = current[0] if current else None
        return tuple(_like(v, template) for v in value)
    return value


def _merged(obj: Any, values: dict, prefix: str) -> Any:
    fields = {f.name: f for f in dataclasses.fields(obj)}
    changes = {}
    for key, value in values.items():
        name = f"{prefix}{key}"
        if key not in fields:
            raise SettingsError(f"unknown setting {name!r}; known: {', '.join(prefix + f for f in fields)}")
        current = getattr(obj, key)
        if dataclasses.is_dataclass(current):
            if not isinstance(value, dict):
                raise SettingsError(f"setting {name!r} is a table")
            changes[key] = _merged(current, value, f"{name}.")
        else:
            value = _like(value, current)
            if current is not None and type(value) is not type(current):
                raise SettingsError(f"setting {name!r} must be {type(current).__name__}, got {value!r}")
            changes[key] = value
    try:
        return dataclasses.replace(obj, **changes)
    except ValueError as error:
        raise SettingsError(f"[{prefix.rstrip('.') or 'settings'}]: {error}") from None


def load(defaults: T, config: Path | None = None, overrides: tuple[str, ...] = ()) -> T:
    """``defaults`` (a frozen dataclass tree), then ``config`` (default ``./drivefeel.toml`` when it
    exists), then ``key=value`` overrides, each checked against the field it replaces."""
    settings = defaults
    path = config if config is not None else Path("drivefeel.toml")
    if config is not None or path.exists():
        try:
            settings = _merged(settings, tomllib.loads(path.read_text(encoding="utf-8")), "")
        except (OSError, tomllib.TOMLDecodeError) as error:
            raise SettingsError(f"{path}: {error}") from None
    for override in overrides:
        key, sep, text = override.partition("=")
        if not sep:
            raise SettingsError(f"--set {override}: expected key=value")
        parts = key.strip().split(".")
        obj = settings
        for part in parts[:-1]:
            obj = getattr(obj, part, None)
        if not dataclasses.is_dataclass(obj) or parts[-1] not in {f.name for f in dataclasses.fields(obj)}:
            raise SettingsError(f"--set {override}: unknown setting {key!r}")
        current = getattr(obj, parts[-1])
        nested: dict = {parts[-1]: _coerce(text.strip(), current, key)}
        for part in reversed(parts[:-1]):
            nested = {part: nested}
        settings = _merged(settings, nested, "")
    return settings


def as_dict(settings: Any) -> dict:
    """Settings as plain data, for manifests, MLflow params and summaries."""
    return dataclasses.asdict(settings)
