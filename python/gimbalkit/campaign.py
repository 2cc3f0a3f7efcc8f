"""Monte Carlo campaign files: parsing, validation against the scenario schema, dispersions and
the values of each run (a function of the seed and the run's index alone). See docs/montecarlo.md.

A dispersion names any real-valued key of the base config by its dotted name
(gimbalkit.config_keys): a top-level table's key (``hub.mass_kg``), a body's
(``body.array_plus_y.inertia_kg_m2[0][1]``, ``body.boom_gimbal.motors.max_accel_deg_s2``) or a
thruster's (``thruster.0.thrust_N``). The campaign's fingerprint covers the content of every file
a run reads: the base config and each gimbal body's table.
"""
from __future__ import annotations

import functools
import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .config import ConfigError, ScenarioConfig, _toml_value, load_config, read_toml
from .config_keys import KeyAddress, key_address

__all__ = ["CampaignError", "Campaign", "Dispersion", "GimbalTable", "load_campaign",
           "run_values", "gimbal_tables", "TABLE_NOISE_KEY", "DISTRIBUTIONS"]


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
    #: where each element is in the base config: (table address, key, index)
    targets: tuple = field(default=(), compare=False, repr=False)

    @functools.cached_property
    def _arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v, dtype=float) for k, v in self.params.items() if k != "values"}

    def draw(self, rng: np.random.Generator) -> np.ndarray:
        """One value per element."""
        p = self.params
        n = len(self.elements)
        if self.dist == "normal":
            return rng.normal(self._arrays["mean"], self._arrays["std"], size=n)
        if self.dist == "uniform":
            return rng.uniform(self._arrays["low"], self._arrays["high"], size=n)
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
class GimbalTable:
    """The lookup table of one gimbal body: the file a run reads."""

    body: str  #: the body's name
    index: int  #: the body's index in cfg.bodies
    path: str  #: absolute
    euler_sequence: tuple[int, int]
    where: str  #: file:line of its [gimbal] table key, for messages
    columns: tuple | None = None  #: its [gimbal] columns


def gimbal_tables(cfg: ScenarioConfig) -> tuple[GimbalTable, ...]:
    """The table of every gimbal body of ``cfg``, in body order."""
    from .chain import chain_view
    from .tables import resolve_table_path

    out = []
    for i, b in enumerate(cfg.bodies):
        if b.drive == "gimbal":
            view = chain_view(cfg, i)
            out.append(GimbalTable(b.name, i, resolve_table_path(view),
                                   tuple(b.gimbal.euler_sequence), view.where("gimbal", "table"),
                                   b.gimbal.columns))
    return tuple(out)


def _file_digest(path: str, what: str) -> str:
    """sha256 of a file a run reads; CampaignError naming it (``what``: where it is named)."""
    p = Path(path)
    if not p.is_file():
        kind = ("no such file" if not p.exists() else "a folder, not a file" if p.is_dir()
                else "not a regular file (a FIFO, socket or device)")
        raise CampaignError(f"{what}: {kind}: {path!r}: expected a readable file")
    try:
        return hashlib.sha256(p.read_bytes()).hexdigest()
    except OSError as exc:
        raise CampaignError(f"{what}: cannot read {path!r}: {exc.strerror or exc}") from None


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
    #: (path, sha256) of every file a run reads: the base config, then the gimbal tables
    inputs: tuple[tuple[str, str], ...] = ()

    @functools.cached_property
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

    def settings_digest(self) -> str:
        """The resolved campaign file's digest (its settings, without the inputs' content)."""
        return hashlib.sha256(self.resolved_toml().encode()).hexdigest()[:16]

    def fingerprint(self) -> str:
        """What a manifest must have been written by: the resolved campaign and the content of
        every input file (:attr:`inputs`)."""
        h = hashlib.sha256(self.resolved_toml().encode())
        for path, digest in self.inputs:
            h.update(f"\n{path}\n{digest}".encode())
        return h.hexdigest()[:16]

    def changed_inputs(self, recorded: dict[str, str]) -> list[str]:
        """The input files whose content differs from ``recorded`` (path -> sha256), with
        what changed, for messages."""
        now = dict(self.inputs)
        out = [f"{p} (sha256 {recorded[p][:12]}... then, {now[p][:12]}... now)"
               for p in now if p in recorded and recorded[p] != now[p]]
        out += [f"{p} (not an input then)" for p in now if p not in recorded]
        out += [f"{p} (an input then, not now)" for p in recorded if p not in now]
        return out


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


_CAMPAIGN_KEYS = ("base", "runs", "seed", "keep")


class _Where:
    """'file:line' of [campaign] keys and of the k-th [[disperse]] entry and its keys."""

    def __init__(self, p: Path, text: str) -> None:
        self.p, self.lines = p, _Lines(text)

    def __call__(self, header: str, k: int = 0, name: str | None = None) -> str:
        n = self.lines.key(header, k, name) if name else self.line(header, k)
        return f"{self.p}:{n}" if n else str(self.p)

    def line(self, header: str, k: int = 0) -> int:
        """The header line of the k-th block (0: not in the file)."""
        return (self.lines.block(header, k) or (0,))[0]


def _parse_campaign(data: dict, p: Path, text: str) -> Campaign:
    at = _Where(p, text)
    for top in data:
        if top not in ("campaign", "disperse"):
            raise CampaignError(f"{at('[' + top + ']')}: unknown table [{top}]: expected "
                                "[campaign] and [[disperse]] entries")
    c = data.get("campaign")
    if not isinstance(c, dict):
        raise CampaignError(f"{p}: no [campaign] table: expected base, runs, seed and keep")
    runs, seed, keep = _campaign_keys(c, at)
    base_path, base = _base(c, p, at)
    dispersions, noise = _dispersions(data.get("disperse", []), base, at)
    inputs = _inputs(base, base_path, at)
    camp = Campaign(source=str(p), base_path=base_path, base=base, runs=runs, seed=seed,
                    keep=keep, dispersions=dispersions, table_noise_deg=noise, text=text,
                    inputs=inputs)
    _check_up_front(camp)
    return camp


def _campaign_keys(c: dict, at: _Where) -> tuple[int, int, str]:
    def bad(name: str, allowed: str) -> CampaignError:
        return CampaignError(f"{at('[campaign]', 0, name)}: [campaign] {name} = "
                             f"{_written(c.get(name))} is invalid: expected {allowed}")

    for name in c:
        if name not in _CAMPAIGN_KEYS:
            raise CampaignError(f"{at('[campaign]', 0, name)}: unknown key [campaign] {name}: "
                                "expected one of " + ", ".join(_CAMPAIGN_KEYS))
    if not isinstance(c.get("base"), str) or not c["base"]:
        raise bad("base", "the path of a scenario config, relative to the campaign file")
    runs, seed, keep = c.get("runs"), c.get("seed", 0), c.get("keep", "final")
    if not _is_int(runs) or not 1 <= runs <= kMaxRuns:
        raise bad("runs", f"a whole number of runs in [1, {kMaxRuns}]")
    if not _is_int(seed) or not 0 <= seed < 2 ** 128:
        raise bad("seed", "a whole number >= 0")
    if keep not in ("final", "states"):
        raise bad("keep", "'final' (the last states.csv row) or 'states' (every row)")
    return int(runs), int(seed), keep


def _base(c: dict, p: Path, at: _Where) -> tuple[Path, ScenarioConfig]:
    """The base scenario config: any config `gimbalkit run` takes, trees of bodies included."""
    where = at("[campaign]", 0, "base")
    base_path = Path(c["base"])
    if not base_path.is_absolute():
        base_path = p.resolve().parent / base_path
    if not base_path.is_file():
        raise CampaignError(f"{where}: [campaign] base = {_written(c['base'])} is invalid: "
                            f"expected an existing scenario config (no file "
                            f"{str(base_path)!r})")
    try:
        return base_path, load_config(base_path)
    except ConfigError as exc:
        raise CampaignError(f"{where}: [campaign] base: {exc}") from None


def _inputs(base: ScenarioConfig, base_path: Path, at: _Where) -> tuple[tuple[str, str], ...]:
    """(path, sha256) of the base config, of every gimbal body's table and of every pull-out
    curve (hashed when the base was read)."""
    from .motors import curve_files

    out = {str(base_path): _file_digest(str(base_path), f"{at('[campaign]', 0, 'base')}: "
                                                       "[campaign] base")}
    for t in gimbal_tables(base):
        if t.path not in out:
            out[t.path] = _file_digest(t.path, f"{t.where}: the table of body {t.body!r}")
    for path, digest in curve_files(base):
        out.setdefault(path, digest)
    return tuple(out.items())


def _dispersions(entries: Any, base: ScenarioConfig, at: _Where
                 ) -> tuple[tuple[Dispersion, ...], float]:
    """The [[disperse]] entries and the table noise; an element set twice (under any of its
    names) is an error naming both entries."""
    if not isinstance(entries, list):
        raise CampaignError(f"{at('[[disperse]]')}: disperse must be [[disperse]] entries")
    out: list[Dispersion] = []
    noise = None
    seen: dict[tuple, int] = {}
    for k, e in enumerate(entries):
        d = _parse_dispersion(e, k, base, at)
        if isinstance(d, float):  # the table noise
            if noise is not None:
                raise CampaignError(f"{at('[[disperse]]', k, 'key')}: {TABLE_NOISE_KEY} is "
                                    "dispersed twice")
            noise = d
            continue
        for name, target in zip(d.elements, d.targets):
            if target in seen:
                raise CampaignError(f"{at('[[disperse]]', k, 'key')}: [[disperse]] key = "
                                    f"{d.key!r} sets {name}, which the entry at line "
                                    f"{seen[target]} sets already")
            seen[target] = d.line
        out.append(d)
    return tuple(out), noise or 0.0


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _written(x: Any) -> str:
    try:
        return _toml_value(x)
    except TypeError:
        return repr(x)


class _Entry:
    """One [[disperse]] entry being parsed: its table, its key as written, and its errors."""

    def __init__(self, e: dict, k: int, at: _Where) -> None:
        self.e, self.k, self.at = e, k, at
        self.key = e.get("key")
        self.line = at.line("[[disperse]]", k)

    def where(self, name: str | None = None) -> str:
        return self.at("[[disperse]]", self.k, name)

    def bad(self, name: str, allowed: str) -> CampaignError:
        return CampaignError(f"{self.where(name)}: [[disperse]] key = {_written(self.key)}: "
                             f"{name} = {_written(self.e.get(name))} is invalid: expected "
                             f"{allowed}")

    def error(self, name: str | None, message: str) -> CampaignError:
        return CampaignError(f"{self.where(name)}: [[disperse]] key = {_written(self.key)}: "
                             f"{message}")


def _parse_dispersion(e: Any, k: int, base: ScenarioConfig, at: _Where) -> Dispersion | float:
    """One [[disperse]] entry: a Dispersion, or the table noise's standard deviation."""
    if not isinstance(e, dict):
        raise CampaignError(f"{at('[[disperse]]', k)}: [[disperse]] must be a table")
    entry = _Entry(e, k, at)
    dist = _check_names(entry)
    if entry.key == TABLE_NOISE_KEY:
        return _table_noise(entry, dist, base)
    elements, targets, nominal = _targets(entry, base)
    params = _params(entry, dist, len(elements), nominal)
    return Dispersion(key=entry.key, dist=dist, elements=tuple(elements), params=params,
                      line=entry.line, targets=tuple(targets))


def _check_names(entry: _Entry) -> str:
    """The key is a string, dist one of DISTRIBUTIONS with its parameters and no others."""
    e = entry.e
    if not isinstance(entry.key, str):
        raise entry.bad("key", "a dotted scenario key, e.g. 'hub.mass_kg', "
                               "'platform.r_PcP_P_m[2]' or 'body.<name>.mass_kg'")
    dist = e.get("dist")
    if dist not in DISTRIBUTIONS:
        raise entry.bad("dist", " or ".join(repr(x) for x in DISTRIBUTIONS))
    required, optional = _PARAMS[dist]
    for name in e:
        if name not in {"key", "dist"} | required | optional:
            raise entry.error(name, f"unknown key {name} for dist = {dist!r}: expected "
                              + ", ".join(sorted(required | optional)))
    for name in sorted(required):
        if name not in e:
            raise entry.error(None, f"dist = {dist!r} needs {name}")
    return dist


def _table_noise(entry: _Entry, dist: str, base: ScenarioConfig) -> float:
    if dist != "normal" or "mean" in entry.e:
        raise entry.bad("dist", f"'normal' with std only for {TABLE_NOISE_KEY} (zero-mean noise "
                                "on every tip/tilt entry of the table)")
    std = entry.e["std"]
    if not _is_real(std) or not 0.0 <= std <= 90.0:
        raise entry.bad("std", "a number of degrees in [0, 90]")
    tables = gimbal_tables(base)
    if len(tables) != 1:
        names = ", ".join(repr(t.body) for t in tables) or "none"
        raise entry.error("key", f"{TABLE_NOISE_KEY} is noise on the table of the gimbal body, "
                          f"and {base.source} has {len(tables)} gimbal bodies ({names}): "
                          "expected exactly one")
    return float(std)


def _element_names(a: KeyAddress, stem: str) -> list[tuple[str, tuple[int, ...]]]:
    """(column, index) of every element a dispersion of ``a`` sets: the one it names, or all
    of them (a matrix: its upper triangle; [j][i] follows [i][j])."""
    if a.spec.kind == "matrix":
        if a.index:
            i, j = sorted(a.index)
            return [(f"{stem}[{i}][{j}]", (i, j))]
        return [(f"{stem}[{i}][{j}]", (i, j)) for i in range(3) for j in range(i, 3)]
    if a.index:
        return [(stem + "".join(f"[{i}]" for i in a.index), a.index)]
    if isinstance(a.value, (tuple, list)):
        return [(f"{stem}[{i}]", (i,)) for i in range(len(a.value))]
    return [(stem, ())]


def _targets(entry: _Entry, base: ScenarioConfig) -> tuple[list[str], list[tuple], list[float]]:
    """The element columns, their places in the file (table, key, index) and nominal values."""
    try:
        a = key_address(base, entry.key)
    except ConfigError as exc:
        raise CampaignError(f"{entry.where('key')}: [[disperse]] key: {exc}") from None
    if not a.spec.numeric:
        raise entry.error("key", "not a real-valued key")
    if a.value is None:
        raise entry.bad("key", f"a key the base scenario has a value for ({a.label} {a.key} is "
                               f"not set in {base.source}; set it there first)")
    stem = re.sub(r"(\[\d+\])+$", "", entry.key)
    elements = _element_names(a, stem)
    nominal = []
    for _, idx in elements:
        v = a.value
        for i in idx:
            v = v[i]
        nominal.append(float(v))
    return ([name for name, _ in elements], [(a.table, a.key, idx) for _, idx in elements],
            nominal)


def _per_element(entry: _Entry, name: str, n: int, default: list[float] | None = None
                 ) -> tuple[float, ...]:
    v = entry.e.get(name)
    if v is None:
        if default is None:
            raise entry.bad(name, "a number")
        return tuple(default)
    vals = v if isinstance(v, list) else [v] * n
    if len(vals) != n or not all(_is_real(x) for x in vals):
        raise entry.bad(name, f"a finite number or a list of {n} (one per element of "
                              f"{entry.key})")
    return tuple(float(x) for x in vals)


def _choice(entry: _Entry, n: int) -> tuple[tuple[float, ...], ...]:
    v = entry.e["values"]
    if not isinstance(v, list) or not v:
        raise entry.bad("values", "a non-empty list of options")
    opts = []
    for o in v:
        o = o if isinstance(o, list) else [o]
        if n > 1 and len(o) == 1:
            raise entry.bad("values", f"options of {n} numbers each (one per element)")
        if len(o) != n or not all(_is_real(x) for x in o):
            raise entry.bad("values", f"options of {n} finite number(s) each")
        opts.append(tuple(float(x) for x in o))
    return tuple(opts)


def _normal_mass(mean: float, std: float, low: float, high: float) -> float:
    """The probability a normal (mean, std) gives to [low, high]; a point mass for std = 0."""
    if std == 0.0:
        return 1.0 if low <= mean <= high else 0.0
    r = std * math.sqrt(2.0)
    return 0.5 * (math.erf((high - mean) / r) - math.erf((low - mean) / r))


def _params(entry: _Entry, dist: str, n: int, nominal: list[float]) -> dict[str, Any]:
    if dist == "choice":
        return {"values": _choice(entry, n)}
    params: dict[str, Any] = {}
    if "std" in _PARAMS[dist][0]:
        params["mean"] = _per_element(entry, "mean", n, nominal)
        params["std"] = _per_element(entry, "std", n)
        if any(x < 0.0 for x in params["std"]):
            raise entry.bad("std", "standard deviations >= 0")
    if "low" in _PARAMS[dist][0]:
        params["low"] = _per_element(entry, "low", n)
        params["high"] = _per_element(entry, "high", n)
        if any(lo > hi for lo, hi in zip(params["low"], params["high"])):
            raise entry.bad("high", "high >= low for every element")
    if dist == "truncnormal":
        for m, sd, lo, hi in zip(params["mean"], params["std"], params["low"], params["high"]):
            mass = _normal_mass(m, sd, lo, hi)
            if mass < kMinTruncMass:
                raise entry.bad("low", f"an interval [low, high] holding at least "
                                       f"{kMinTruncMass:g} of the normal's probability "
                                       f"(mean {m:g}, std {sd:g}: {mass:.3g})")
    return params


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
