"""Monte Carlo campaign files: parsing, validation against the scenario schema, dispersions and
the values of each run (a function of the seed and the run's index alone). See docs/montecarlo.md.
"""
from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .config import (SECTIONS, ConfigError, ScenarioConfig, _toml_value, keys_of, load_config,
                     read_toml, require_runnable, split_key)

__all__ = ["CampaignError", "Campaign", "Dispersion", "load_campaign", "run_values",
           "TABLE_NOISE_KEY", "DISTRIBUTIONS"]


class CampaignError(ConfigError):
    """A campaign file or campaign directory is invalid."""


TABLE_NOISE_KEY = "gimbal.table_noise_deg"
DISTRIBUTIONS = ("normal", "uniform", "truncnormal", "choice")
_PARAMS = {  # distribution -> (required, optional) parameters
    "normal": ({"std"}, {"mean"}),
    "uniform": ({"low", "high"}, set()),
    "truncnormal": ({"std", "low", "high"}, {"mean"}),
    "choice": ({"values"}, set()),
}
kMaxRuns = 10_000_000
kMinTruncMass = 1e-6  # a truncnormal interval must hold at least this probability
kTruncTries = 100_000  # rejection draws per element before giving up


# ---- the campaign file -------------------------------------------------------------------------

@dataclass(frozen=True)
class Dispersion:
    """One ``[[disperse]]`` entry: the elements it sets and their distribution."""

    key: str  #: as written ("hub.mass_kg", "platform.r_PcP_P_m", "hub.inertia_kg_m2[0][1]")
    dist: str
    elements: tuple[str, ...]  #: dotted element keys, the result columns
    params: dict  #: mean/std/low/high: one float per element; values: options x elements
    line: int  #: of its [[disperse]] header

    def draw(self, rng: np.random.Generator) -> np.ndarray:
        """One value per element."""
        p = self.params
        n = len(self.elements)
        if self.dist == "normal":
            return rng.normal(np.asarray(p["mean"]), np.asarray(p["std"]), size=n)
        if self.dist == "uniform":
            return rng.uniform(np.asarray(p["low"]), np.asarray(p["high"]), size=n)
        if self.dist == "choice":
            return np.asarray(p["values"][int(rng.integers(len(p["values"])))], dtype=float)
        out = np.empty(n)
        for k in range(n):  # truncnormal by rejection (the mass was checked up front)
            mean, std, low, high = (p[q][k] for q in ("mean", "std", "low", "high"))
            if std == 0.0:
                out[k] = mean
                continue
            for _ in range(kTruncTries):
                x = rng.normal(mean, std)
                if low <= x <= high:
                    break
            else:
                raise RuntimeError(f"{self.key}: no truncnormal draw in [{low}, {high}] after "
                                   f"{kTruncTries} tries")
            out[k] = x
        return out


@dataclass(frozen=True)
class Campaign:
    """A validated campaign file."""

    source: str  #: the campaign file
    base_path: Path  #: the base scenario config
    base: ScenarioConfig
    runs: int
    seed: int
    keep: str  #: "final" or "states"
    dispersions: tuple[Dispersion, ...]
    table_noise_deg: float = 0.0  #: std of the Gaussian noise on every table tip/tilt entry
    text: str = field(default="", repr=False, compare=False)

    @property
    def columns(self) -> tuple[str, ...]:
        """The dispersed value columns, in file order."""
        return tuple(e for d in self.dispersions for e in d.elements)

    def values(self, index: int) -> dict[str, float]:
        """The dispersed values of run ``index``: a function of (seed, index) alone."""
        rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(index, 0)))
        out: dict[str, float] = {}
        for d in self.dispersions:
            for name, x in zip(d.elements, d.draw(rng)):
                out[name] = float(x)
        return out

    def resolved_toml(self) -> str:
        """The campaign with every default filled in (the base path absolute)."""
        lines = [f"# Campaign {self.source}, every value filled in.", "", "[campaign]",
                 f"base = {_toml_value(str(self.base_path))}", f"runs = {self.runs}",
                 f"seed = {self.seed}", f"keep = {_toml_value(self.keep)}"]
        for d in self.dispersions:
            lines += ["", "[[disperse]]", f"key = {_toml_value(d.key)}",
                      f"dist = {_toml_value(d.dist)}",
                      f"# elements: {', '.join(d.elements)}"]
            for name, v in d.params.items():
                v = [list(o) for o in v] if name == "values" else list(v)
                lines.append(f"{name} = {_toml_value(v)}")
        if self.table_noise_deg:
            lines += ["", "[[disperse]]", f"key = {_toml_value(TABLE_NOISE_KEY)}",
                      'dist = "normal"', f"std = {_toml_value(self.table_noise_deg)}"]
        return "\n".join(lines) + "\n"

    def fingerprint(self) -> str:
        """What a manifest must have been written by: the resolved campaign and base config."""
        h = hashlib.sha256(self.resolved_toml().encode())
        h.update(repr(self.base).encode())
        return h.hexdigest()[:16]


class _Lines:
    """Lines of [campaign] keys and of the k-th [[disperse]] entry and its keys."""

    def __init__(self, text: str) -> None:
        self.lines = text.splitlines()

    def _headers(self) -> list[tuple[int, str]]:
        out = []
        for n, t in enumerate(self.lines, start=1):
            m = re.match(r"^\s*(\[\[?)\s*([A-Za-z0-9_.\-]+)\s*\]\]?\s*(#.*)?$", t)
            if m:
                name = m.group(2)
                out.append((n, f"[[{name}]]" if m.group(1) == "[[" else f"[{name}]"))
        return out

    def block(self, header: str, k: int = 0) -> tuple[int, int] | None:
        """(first, last) line of the k-th block with this header ('[campaign]', '[[disperse]]')."""
        hs = self._headers()
        found = [i for i, (_, h) in enumerate(hs) if h == header]
        if k >= len(found):
            return None
        i = found[k]
        end = hs[i + 1][0] - 1 if i + 1 < len(hs) else len(self.lines)
        return hs[i][0], end

    def key(self, header: str, k: int, name: str) -> int | None:
        b = self.block(header, k)
        if b is None:
            return None
        for n in range(b[0] + 1, b[1] + 1):
            if re.match(r"^\s*" + re.escape(name) + r"\s*=", self.lines[n - 1]):
                return n
        return b[0]


def load_campaign(path: str | Path) -> Campaign:
    """Read and validate a campaign file: every error names the file, line and key, before any
    run starts."""
    p = Path(path)
    text, data = read_toml(p, "campaign", CampaignError)
    return _parse_campaign(data, p, text)


def _parse_campaign(data: dict, p: Path, text: str) -> Campaign:
    lines = _Lines(text)

    def at(header: str, k: int = 0, name: str | None = None) -> str:
        n = lines.key(header, k, name) if name else (lines.block(header, k) or (None,))[0]
        return f"{p}:{n}" if n else str(p)

    for top in data:
        if top not in ("campaign", "disperse"):
            raise CampaignError(f"{at('[' + top + ']')}: unknown table [{top}]: expected "
                                "[campaign] and [[disperse]] entries")
    c = data.get("campaign")
    if not isinstance(c, dict):
        raise CampaignError(f"{p}: no [campaign] table: expected base, runs, seed and keep")

    def bad(name: str, allowed: str) -> CampaignError:
        return CampaignError(f"{at('[campaign]', 0, name)}: [campaign] {name} = "
                             f"{_written(c.get(name))} is invalid: expected {allowed}")

    for name in c:
        if name not in ("base", "runs", "seed", "keep"):
            raise CampaignError(f"{at('[campaign]', 0, name)}: unknown key [campaign] {name}: "
                                "expected one of base, runs, seed, keep")
    if not isinstance(c.get("base"), str) or not c["base"]:
        raise bad("base", "the path of a scenario config, relative to the campaign file")
    runs, seed, keep = c.get("runs"), c.get("seed", 0), c.get("keep", "final")
    if not _is_int(runs) or not 1 <= runs <= kMaxRuns:
        raise bad("runs", f"a whole number of runs in [1, {kMaxRuns}]")
    if not _is_int(seed) or not 0 <= seed < 2 ** 128:
        raise bad("seed", "a whole number >= 0")
    if keep not in ("final", "states"):
        raise bad("keep", "'final' (the last states.csv row) or 'states' (every row)")
    base_path = Path(c["base"])
    if not base_path.is_absolute():
        base_path = (p.resolve().parent / base_path)
    if not base_path.is_file():
        raise bad("base", f"an existing scenario config (no file {str(base_path)!r})")
    try:
        base = load_config(base_path)
        require_runnable(base)
    except ConfigError as exc:
        raise CampaignError(f"{at('[campaign]', 0, 'base')}: [campaign] base: {exc}") from None

    entries = data.get("disperse", [])
    if not isinstance(entries, list):
        raise CampaignError(f"{at('[[disperse]]')}: disperse must be [[disperse]] entries")
    available = base.dispersible()
    dispersions: list[Dispersion] = []
    noise = 0.0
    seen: dict[str, int] = {}
    for k, e in enumerate(entries):
        d = _parse_dispersion(e, k, (lines.block("[[disperse]]", k) or (0,))[0], base,
                              available, at)
        if d is None:  # the table noise
            if noise:
                raise CampaignError(f"{at('[[disperse]]', k, 'key')}: {TABLE_NOISE_KEY} is "
                                    "dispersed twice")
            noise = float(e["std"])
            continue
        for name in d.elements:
            if name in seen:
                raise CampaignError(f"{at('[[disperse]]', k, 'key')}: [[disperse]] key = "
                                    f"{d.key!r} sets {name}, which the entry at line "
                                    f"{seen[name]} sets already")
            seen[name] = d.line
        dispersions.append(d)
    camp = Campaign(source=str(p), base_path=base_path, base=base, runs=int(runs),
                    seed=int(seed), keep=keep, dispersions=tuple(dispersions),
                    table_noise_deg=noise, text=text)
    _check_up_front(camp)
    return camp


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _written(x: Any) -> str:
    try:
        return _toml_value(x)
    except TypeError:
        return repr(x)


def _parse_dispersion(e: Any, k: int, line: int, base: ScenarioConfig,
                      available: dict[str, float], at: Callable) -> Dispersion | None:
    where = at("[[disperse]]", k)
    if not isinstance(e, dict):
        raise CampaignError(f"{where}: [[disperse]] must be a table")
    key_name = e.get("key")

    def bad(name: str, allowed: str) -> CampaignError:
        return CampaignError(f"{at('[[disperse]]', k, name)}: [[disperse]] key = "
                             f"{_written(key_name)}: {name} = {_written(e.get(name))} is "
                             f"invalid: expected {allowed}")

    if not isinstance(key_name, str):
        raise bad("key", "a dotted scenario key, e.g. 'hub.mass_kg' or 'platform.r_PcP_P_m[2]'")
    dist = e.get("dist")
    if dist not in DISTRIBUTIONS:
        raise bad("dist", " or ".join(repr(x) for x in DISTRIBUTIONS))
    required, optional = _PARAMS[dist]
    for name in e:
        if name not in {"key", "dist"} | required | optional:
            raise CampaignError(
                f"{at('[[disperse]]', k, name)}: [[disperse]] key = {key_name!r}: unknown key "
                f"{name} for dist = {dist!r}: expected "
                + ", ".join(sorted(required | optional)))
    for name in sorted(required):
        if name not in e:
            raise CampaignError(f"{where}: [[disperse]] key = {key_name!r}: dist = {dist!r} "
                                f"needs {name}")
    if key_name == TABLE_NOISE_KEY:
        if dist != "normal" or "mean" in e:
            raise bad("dist", f"'normal' with std only for {TABLE_NOISE_KEY} (zero-mean noise "
                              "on every tip/tilt entry of the table)")
        std = e["std"]
        if not _is_real(std) or not 0.0 <= std <= 90.0:
            raise bad("std", "a number of degrees in [0, 90]")
        return None
    try:
        s, name_, idx = split_key(key_name)
    except ConfigError as exc:
        raise CampaignError(f"{at('[[disperse]]', k, 'key')}: [[disperse]] key: {exc}") from None
    spec = keys_of(SECTIONS[s])[name_]
    prefix = f"{s}.{name_}"
    if spec.kind == "matrix":  # symmetric: the upper triangle; [j][i] follows [i][j]
        if idx and idx[0] > idx[1]:
            idx = (idx[1], idx[0])
        elements = ([f"{prefix}[{idx[0]}][{idx[1]}]"] if idx else
                    [f"{prefix}[{i}][{j}]" for i in range(3) for j in range(i, 3)])
    else:
        elements = [prefix + "".join(f"[{i}]" for i in idx)] if idx else [
            x for x in available if x == prefix or x.startswith(prefix + "[")]
    missing = [x for x in elements if x not in available]
    if missing or not elements:
        raise bad("key", f"a key the base scenario has a value for ({prefix} is not set in "
                         f"{base.source}; set it there first)")
    n = len(elements)
    nominal = [available[x] for x in elements]

    def per_element(name: str, default: list[float] | None = None) -> tuple[float, ...]:
        v = e.get(name)
        if v is None:
            if default is None:
                raise bad(name, "a number")
            return tuple(default)
        vals = v if isinstance(v, list) else [v] * n
        if len(vals) != n or not all(_is_real(x) for x in vals):
            raise bad(name, f"a finite number or a list of {n} (one per element of "
                            f"{key_name})")
        return tuple(float(x) for x in vals)

    params: dict[str, Any] = {}
    if dist == "choice":
        v = e["values"]
        if not isinstance(v, list) or not v:
            raise bad("values", "a non-empty list of options")
        opts = []
        for o in v:
            o = o if isinstance(o, list) else [o]
            if n > 1 and len(o) == 1:
                raise bad("values", f"options of {n} numbers each (one per element)")
            if len(o) != n or not all(_is_real(x) for x in o):
                raise bad("values", f"options of {n} finite number(s) each")
            opts.append(tuple(float(x) for x in o))
        params["values"] = tuple(opts)
    else:
        if "std" in required:
            params["mean"] = per_element("mean", nominal)
            params["std"] = per_element("std")
            if any(x < 0.0 for x in params["std"]):
                raise bad("std", "standard deviations >= 0")
        if "low" in required:
            params["low"] = per_element("low")
            params["high"] = per_element("high")
            if any(lo > hi for lo, hi in zip(params["low"], params["high"])):
                raise bad("high", "high >= low for every element")
        if dist == "truncnormal":
            for m, sd, lo, hi in zip(params["mean"], params["std"], params["low"],
                                     params["high"]):
                mass = (1.0 if sd == 0.0 and lo <= m <= hi else 0.0) if sd == 0.0 else 0.5 * (
                    math.erf((hi - m) / (sd * math.sqrt(2.0)))
                    - math.erf((lo - m) / (sd * math.sqrt(2.0))))
                if mass < kMinTruncMass:
                    raise bad("low", f"an interval [low, high] holding at least "
                                     f"{kMinTruncMass:g} of the normal's probability "
                                     f"(mean {m:g}, std {sd:g}: {mass:.3g})")
    return Dispersion(key=key_name, dist=dist, elements=tuple(elements), params=params,
                      line=line)


def _is_real(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(float(x))


def _check_up_front(camp: Campaign) -> None:
    """The config at every dispersion's mean (or midpoint) must be valid, and, one dispersion at
    a time, at its bounds (uniform, truncnormal) and at each option (choice)."""
    def centre(d: Dispersion) -> tuple[float, ...]:
        if "mean" in d.params:
            return d.params["mean"]
        if "low" in d.params:
            return tuple(0.5 * (a + b) for a, b in zip(d.params["low"], d.params["high"]))
        return d.params["values"][0]

    for d in camp.dispersions:
        cases = [("mean" if "mean" in d.params else "the midpoint of low and high"
                  if "low" in d.params else "values[0]", centre(d))]
        cases += ([("low", d.params["low"]), ("high", d.params["high"])] if "low" in d.params
                  else [("values", o) for o in d.params.get("values", ())[1:]])
        for name, vals in cases:
            try:
                run_values(camp.base, dict(zip(d.elements, vals)))
            except ConfigError as exc:
                where = f"{camp.source}:{d.line}" if d.line else camp.source
                raise CampaignError(f"{where}: [[disperse]] key = {d.key!r}: {name} = "
                                    f"{_written(list(vals))} gives an invalid config: "
                                    f"{exc}") from None
    centres = {name: x for d in camp.dispersions for name, x in zip(d.elements, centre(d))}
    try:
        run_values(camp.base, centres)
    except ConfigError as exc:
        raise CampaignError(f"{camp.source}: the dispersions together, each at its mean, give "
                            f"an invalid config: {exc}") from None


def run_values(base: ScenarioConfig, values: dict[str, float]) -> ScenarioConfig:
    """The base config with dispersed values, validated; an off-diagonal inertia element sets
    its mirror too."""
    full = dict(values)
    for name, x in values.items():
        m = re.fullmatch(r"(.*)\[(\d)\]\[(\d)\]", name)
        if m and m.group(2) != m.group(3):
            full[f"{m.group(1)}[{m.group(3)}][{m.group(2)}]"] = x
    return base.with_values(full) if full else base
