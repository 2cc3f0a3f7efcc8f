"""Dotted names of a scenario's keys, for a Monte Carlo dispersion: every table of the file, every
body and every thruster, derived from the schema (gimbalkit.config_schema).

    hub.mass_kg                            a key of a top-level table
    platform.r_PcP_P_m[2]                  one element of a vector
    body.array_plus_y.inertia_kg_m2[0][1]  a key of the [[body]] entry named array_plus_y
    body.boom_gimbal.motors.max_accel_deg_s2   a key of a gimbal body's [body.motors]
    thruster.0.thrust_N                    a key of the first thruster ([[thruster]] entries have
                                           no names: they are addressed by index)

The shorthand's body "platform" (the [platform], [motors], [command] and [gimbal] tables) is
also ``body.platform...`` (``body.platform.mount_position_m`` is ``platform.r_MB_B_m``), and the
[thruster] table also ``thruster.0...``; the names :func:`dispersible` lists are the tables' own.
"""
from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from typing import Any, Iterator

from .config_schema import (GIMBAL_TABLES, PLATFORM, SECTIONS, BodyConfig, ConfigError,
                            PlatformConfig, SingleAxisConfig, Spec, ThrusterConfig, keys_of)
from .toml_text import _ADDRESS_RE, _toml_value

__all__ = ["KeyAddress", "key_address", "dispersible", "dispersed_data"]

#: [[body]] keys of the shorthand's "platform" that its [platform] table names differently.
_PLATFORM_KEYS = {"mount_position_m": "r_MB_B_m", "mount_sigma": "sigma_MB"}
_DOTTED_RE = re.compile(r"([A-Za-z_]\w*(?:\.\w+)*)\.([A-Za-z_]\w*)((?:\[\d+\])*)")
_SHAPES = {"float": 0, "vector": 1, "matrix": 2, "interval": 1}


@dataclass(frozen=True)
class KeyAddress:
    """Where a dotted key is: its table in the file (an address of toml_text._Locator:
    "hub", "body[2]", "body[2].motors", "thruster[0]"), the key's name there, its spec, the
    element index and the config's value of the whole key (None when unset)."""

    dotted: str  #: as named, e.g. "body.boom.mass_kg" or "platform.r_PcP_P_m[2]"
    table: str
    key: str
    spec: Spec
    index: tuple[int, ...]
    value: Any
    label: str  #: how messages name the table: '[hub]', '[[body]] "boom"'


@dataclass(frozen=True)
class _Table:
    prefix: str  #: "hub", "body.boom", "body.boom.motors", "thruster.0"
    address: str
    label: str
    keys: dict  #: name -> (key in the file, spec, value)
    listed: bool  #: the table's own name (dispersible() lists it), not an alias


def _keys(cls: type, obj: Any, *, entry: bool = False,
          rename: dict[str, str] | None = None) -> dict[str, tuple[str, Spec, Any]]:
    rename = rename or {}
    own = keys_of(cls, entry=entry)
    out = {}
    for name in (keys_of(BodyConfig) if rename else own):
        k = rename.get(name, name)
        if k in own:
            out[name] = (k, own[k], getattr(obj, k))
    return out


def _body_tables(cfg: Any, i: int, b: BodyConfig) -> Iterator[_Table]:
    if cfg.shorthand and i == 0:  # "platform": the top-level tables under a body's name
        yield _Table(f"body.{PLATFORM}", "platform", "[platform]",
                     _keys(PlatformConfig, cfg.platform, rename=_PLATFORM_KEYS), False)
        for sub, cls in GIMBAL_TABLES.items():
            yield _Table(f"body.{PLATFORM}.{sub}", sub, f"[{sub}]",
                         _keys(cls, getattr(cfg, sub)), False)
        return
    address = cfg.body_address(i)
    label = f'[[body]] "{b.name}"'
    keys = _keys(BodyConfig, b)
    if b.single_axis is not None:
        keys.update(_keys(SingleAxisConfig, b.single_axis))
    yield _Table(f"body.{b.name}", address, label, keys, True)
    if b.drive == "gimbal":
        for sub, cls in GIMBAL_TABLES.items():
            yield _Table(f"body.{b.name}.{sub}", f"{address}.{sub}", f"{label} [body.{sub}]",
                         _keys(cls, getattr(b, sub)), True)


def _tables(cfg: Any) -> dict[str, _Table]:
    """Every table of the config by its dotted prefix."""
    out: list[_Table] = [_Table(s, s, f"[{s}]", _keys(cls, getattr(cfg, s)), True)
                         for s, cls in SECTIONS.items() if getattr(cfg, s) is not None]
    for i, b in enumerate(cfg.bodies):
        out += _body_tables(cfg, i, b)
    for k, t in enumerate(cfg.thrusters):
        table = cfg.thruster is not None  # the [thruster] table is thruster.0 as well
        out.append(_Table(f"thruster.{k}", cfg.thruster_address(k),
                          "[thruster]" if table else f"[[thruster]] #{k + 1}",
                          _keys(ThrusterConfig, t, entry=not table), not table))
    return {t.prefix: t for t in out}


def _names(items: Any) -> str:
    return ", ".join(_toml_value(x) for x in items) or "none"


def _unknown_table(cfg: Any, dotted: str, prefix: str) -> ConfigError:
    parts = prefix.split(".")
    bodies = [b.name for b in cfg.bodies]
    if parts[0] == "body" and len(parts) >= 2:
        b = next((b for b in cfg.bodies if b.name == parts[1]), None)
        if b is None:
            return ConfigError(f"{dotted!r}: no body {parts[1]!r}: expected body.<name>.<key> "
                               f"with a body of the base config ({_names(bodies)})")
        subs = ", ".join(GIMBAL_TABLES) if b.drive == "gimbal" else "none"
        return ConfigError(f"{dotted!r}: body {b.name!r} (drive = {_toml_value(b.drive)}) has "
                           f"no sub-table {'.'.join(parts[2:])!r}: expected "
                           f"body.{b.name}.<key> or a gimbal drive's sub-table ({subs})")
    if parts[0] == "thruster" and len(parts) == 2:
        n = len(cfg.thrusters)
        return ConfigError(f"{dotted!r}: no thruster {parts[1]!r}: expected thruster.<index>."
                           f"<key> with an index in [0, {n}) (the base has {n} thruster(s); "
                           "thrusters have no names)")
    if len(parts) == 1 and parts[0] in SECTIONS:
        return ConfigError(f"{dotted}: this config has no [{parts[0]}] table (it has [[body]] "
                           "or [[thruster]] entries in its place): expected body.<name>.<key> "
                           f"({_names(bodies)}) or thruster.<index>.<key>")
    return ConfigError(f"{dotted!r}: no section [{prefix}]: expected one of "
                       + ", ".join(SECTIONS) + ", body.<name>, thruster.<index>")


def _check_index(dotted: str, t: _Table, name: str, spec: Spec, index: tuple[int, ...]) -> None:
    if spec.kind not in _SHAPES:
        raise ConfigError(f"{dotted!r}: {t.label} {name} is not a real-valued key "
                          f"({spec.allowed()})")
    shape = {"float": (), "vector": (spec.n,), "matrix": (3, 3), "interval": (2,)}[spec.kind]
    if index and (len(index) != len(shape) or any(i >= n for i, n in zip(index, shape))):
        dims = "".join(f"[0..{n - 1}]" for n in shape) or "no index"
        raise ConfigError(f"{dotted!r}: {t.label} {name} takes {dims}")


def _resolve(tables: dict[str, _Table], cfg: Any, dotted: str) -> KeyAddress:
    m = _DOTTED_RE.fullmatch(dotted)
    if not m:
        raise ConfigError(f"{dotted!r} is not a dotted key: expected 'section.key', "
                          "'section.key[i]', 'section.key[i][j]', 'body.<name>.<key>' or "
                          "'thruster.<index>.<key>'")
    prefix, name = m.group(1), m.group(2)
    index = tuple(int(i) for i in re.findall(r"\[(\d+)\]", m.group(3)))
    t = tables.get(prefix)
    if t is None:
        raise _unknown_table(cfg, dotted, prefix)
    if name not in t.keys:
        raise ConfigError(f"{dotted!r}: {t.label} has no key {name}: expected one of "
                          + ", ".join(t.keys))
    key, spec, value = t.keys[name]
    _check_index(dotted, t, name, spec, index)
    return KeyAddress(dotted, t.address, key, spec, index, value, t.label)


def key_address(cfg: Any, dotted: str) -> KeyAddress:
    """Where ``dotted`` is in ``cfg``; ConfigError naming the key, and what exists, if not."""
    return _resolve(_tables(cfg), cfg, dotted)


def _elements(v: Any, suffix: str = "") -> Iterator[tuple[str, float]]:
    if isinstance(v, (tuple, list)):
        for i, x in enumerate(v):
            yield from _elements(x, f"{suffix}[{i}]")
    else:
        yield suffix, v


def dispersible(cfg: Any) -> dict[str, float]:
    """Every real-valued key ``cfg`` has a value for, element by element, by its dotted name."""
    out: dict[str, float] = {}
    for t in _tables(cfg).values():
        if not t.listed:
            continue
        for name, (_, spec, v) in t.keys.items():
            if spec.numeric and v is not None:
                for suffix, x in _elements(v):
                    out[f"{t.prefix}.{name}{suffix}"] = float(x)
    return out


def _to_lists(v: Any) -> Any:
    return [_to_lists(x) for x in v] if isinstance(v, (tuple, list)) else v


def _data_table(data: dict, address: str) -> dict:
    """The parsed-TOML table at an address, created when the file leaves it out."""
    top, k, sub = _ADDRESS_RE.fullmatch(address).groups()
    t = data.setdefault(top, {}) if k is None else data[top][int(k)]
    return t if sub is None else t.setdefault(sub, {})


def dispersed_data(cfg: Any, values: dict[str, float]) -> tuple[dict, set[tuple[str, str]]]:
    """The config's parsed TOML with ``values`` (dotted names) set, and the (table, key) pairs
    they changed; ConfigError for a key that is not real-valued or not set."""
    tables = _tables(cfg)
    data = copy.deepcopy(cfg.data)
    changed: set[tuple[str, str]] = set()
    for dotted, x in values.items():
        a = _resolve(tables, cfg, dotted)
        if not a.spec.numeric:
            raise ConfigError(f"{dotted}: not a real-valued scenario key")
        table = _data_table(data, a.table)
        current = table[a.key] if (a.table, a.key) in changed else _to_lists(a.value)
        if a.index:
            if current is None:
                raise ConfigError(f"{dotted}: {a.label} {a.key} is not set in {cfg.source}")
            target = current
            for i in a.index[:-1]:
                target = target[i]
            target[a.index[-1]] = x
        else:
            current = x
        table[a.key] = current
        changed.add((a.table, a.key))
    return data, changed
