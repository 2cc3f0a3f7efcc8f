"""Monte Carlo campaigns of the gimbal thruster pointing scenario on Dask's distributed scheduler.

A campaign file names a base scenario config, a number of runs, a seed and the dispersions (see
docs/montecarlo.md). Run ``i`` draws its values from ``SeedSequence(seed, spawn_key=(i, ...))``
alone, so a campaign gives the same table bit for bit on any number of workers and in any
completion order. Each finished run is appended to ``DIR/manifest.jsonl`` and fsynced before the
next result is taken; ``resume`` runs only what the manifest lacks. ``DIR/runs.parquet`` is
written (to a temporary file, then renamed) only once every run is in the manifest.

    table = run_campaign("scenarios/gimbalCampaign.toml", "out_mc")            # a LocalCluster
    table = run_campaign(campaign, "out_mc", client=distributed.Client(addr))  # any cluster
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import re
import sys
import time
import tomllib
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .config import (ConfigError, ScenarioConfig, _toml_value, keys_of, load_config, split_key,
                     SECTIONS)

__all__ = ["CampaignError", "Campaign", "Dispersion", "RunSpec", "load_campaign", "run_campaign",
           "run_one", "run_values", "summarize", "summary_text", "summary_figures",
           "OUTPUT_COLUMNS", "SUMMARY_COLUMNS", "TABLE_NOISE_KEY"]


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
kMaxChunk = 16  # runs per Dask task at most
kChunksPerWorker = 4  # tasks per worker at least (load balance, progress)
MANIFEST = "manifest.jsonl"
RESULTS = "runs.parquet"
RESOLVED = "campaign.resolved.toml"
#: Outputs of every run besides the final states.csv row.
OUTPUT_COLUMNS = ("max_P_drift_kg_m_s", "max_H_drift_kg_m2_s", "pointing_error_deg")
#: The outputs the summary reports.
SUMMARY_COLUMNS = ("pointing_error_deg", "max_H_drift_kg_m2_s", "max_P_drift_kg_m_s", "tip_deg",
                   "tilt_deg", "sigma_BN_1", "sigma_BN_2", "sigma_BN_3")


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
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise CampaignError(f"{p}: cannot read the campaign file: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise CampaignError(f"{p}:{line}: not UTF-8 text: expected a UTF-8 TOML file") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        m = re.search(r"at line (\d+)", str(exc))
        raise CampaignError(f"{p}{':' + m.group(1) if m else ''}: not valid TOML: {exc}") from None
    return _parse_campaign(data, p, text)


def _parse_campaign(data: dict, p: Path, text: str) -> Campaign:
    lines = _Lines(text)

    def at(header: str, k: int = 0, name: str | None = None) -> str:
        n = lines.key(header, k, name) if name else (lines.block(header, k) or (None,))[0]
        return f"{p}:{n}" if n else str(p)

    for top in data:
        if top not in ("campaign", "disperse"):
            raise CampaignError(f"{at('[' + top + ']')}: unknown table [{top}]: expected [campaign] "
                                "and [[disperse]] entries")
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

    centres = {name: x for d in camp.dispersions for name, x in zip(d.elements, centre(d))}
    try:
        run_values(camp.base, centres)
    except ConfigError as exc:
        raise CampaignError(f"{camp.source}: the dispersions at their means give an invalid "
                            f"config: {exc}") from None
    for d in camp.dispersions:
        cases = ([("low", d.params["low"]), ("high", d.params["high"])] if "low" in d.params
                 else [("values", o) for o in d.params.get("values", ())])
        for name, vals in cases:
            try:
                run_values(camp.base, dict(zip(d.elements, vals)))
            except ConfigError as exc:
                where = f"{camp.source}:{d.line}" if d.line else camp.source
                raise CampaignError(f"{where}: [[disperse]] key = {d.key!r}: {name} = "
                                    f"{_written(list(vals))} gives an invalid config: "
                                    f"{exc}") from None


def run_values(base: ScenarioConfig, values: dict[str, float]) -> ScenarioConfig:
    """The base config with dispersed values, validated; an off-diagonal inertia element sets
    its mirror too."""
    full = dict(values)
    for name, x in values.items():
        m = re.fullmatch(r"(.*)\[(\d)\]\[(\d)\]", name)
        if m and m.group(2) != m.group(3):
            full[f"{m.group(1)}[{m.group(3)}][{m.group(2)}]"] = x
    return base.with_values(full) if full else base


# ---- one run, on a worker ----------------------------------------------------------------------

@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs for run ``index`` besides the base config."""

    index: int
    values: dict
    keep: str
    seed: int
    table_noise_deg: float


_TABLES: dict[tuple, Any] = {}  # per worker process: (path, i, j) -> LookupTable
TABLE_LOADS = 0  # tables this process has loaded (the tests check it is one per worker)


def _worker_table(cfg: ScenarioConfig):
    global TABLE_LOADS
    from .scenario import _load_table, resolve_table_path

    path = resolve_table_path(cfg)
    try:  # a file changed since it was cached (a long-lived cluster) is loaded again
        st = os.stat(path)
        stamp = (st.st_mtime_ns, st.st_size)
    except OSError:
        stamp = None  # _load_table names the missing file
    k = (path, tuple(cfg.gimbal.euler_sequence), stamp)
    t = _TABLES.get(k)
    if t is None:
        t = _TABLES[k] = _load_table(cfg)
        TABLE_LOADS += 1
    return t


def _noisy_table(table, std_deg: float, seed: int, index: int):
    """The table with N(0, std_deg) added to every tip and tilt entry, from (seed, index)."""
    from . import _core as gk

    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(index, 1)))
    tip = np.degrees(table.tipGrid)
    tilt = np.degrees(table.tiltGrid)
    tip = tip + rng.normal(0.0, std_deg, size=tip.shape)
    tilt = tilt + rng.normal(0.0, std_deg, size=tilt.shape)
    return gk.LookupTable.fromGrid(np.degrees(table.motor1Nodes), np.degrees(table.motor2Nodes),
                                   tip, tilt, eulerI=table.eulerI, eulerJ=table.eulerJ,
                                   clamp=table.clamps)


def run_one(spec: RunSpec, base: ScenarioConfig) -> dict:
    """Run one dispersed scenario; never raises for a bad run (the error is recorded)."""
    from .scenario import CSV_COLUMNS, EXTRA_COLUMNS, run_scenario

    out: dict[str, Any] = {"index": spec.index, "status": "ok", "error": "", "outputs": {}}
    try:
        cfg = run_values(base, spec.values)
        nominal = _worker_table(cfg)
        table = (_noisy_table(nominal, spec.table_noise_deg, spec.seed, spec.index)
                 if spec.table_noise_deg else nominal)
        res = run_scenario(cfg, None, plots=False, quiet=True, table=table)
        d = res.data
        outputs = {c: float(d[c][-1]) for c in CSV_COLUMNS + EXTRA_COLUMNS}
        for stem, name in (("P_N", "max_P_drift_kg_m_s"), ("H_N", "max_H_drift_kg_m2_s")):
            v = np.column_stack([d[f"{stem}_{i}"] for i in (1, 2, 3)])
            outputs[name] = float(np.max(np.linalg.norm(v - v[0], axis=1)))
        outputs["pointing_error_deg"] = _pointing_error_deg(cfg, nominal, res)
        out["outputs"] = outputs
        out["loop_s"] = res.wall_time_s
        if spec.keep == "states":
            out["states"] = d
    except Exception as exc:  # noqa: BLE001 - a run that raises is recorded; the campaign goes on
        out["status"] = "error"
        out["error"] = f"{type(exc).__name__}: {exc}"
        out["outputs"] = {}
    return out


def run_chunk(specs: list[RunSpec], base: ScenarioConfig, runner: Callable) -> list[dict]:
    """One Dask task: consecutive runs on one worker; a run that raises is recorded alone."""
    out = []
    for spec in specs:
        try:
            out.append(runner(spec, base))
        except Exception as exc:  # noqa: BLE001 - recorded; the other runs go on
            out.append({"index": spec.index, "status": "error",
                        "error": f"{type(exc).__name__}: {exc}", "outputs": {}})
    return out


def _pointing_error_deg(cfg: ScenarioConfig, nominal, res) -> float:
    """[deg] angle between the thrust axis (in M) at the end of the run and the commanded one:
    the tip/tilt reference, or the nominal (undispersed) table at the commanded motor angles."""
    from . import _core as gk

    d = res.data
    sigma = np.array([d[f"sigma_PM_{i}"][-1] for i in (1, 2, 3)])
    dcm_PM = gk.mrpToDcm(sigma)
    if cfg.command.tip_tilt_deg is not None:
        i, j = cfg.gimbal.euler_sequence
        ref_PM = gk.euler2ToDcm(i, j, *np.radians(cfg.command.tip_tilt_deg))
    else:
        step = math.radians(cfg.motors.step_angle_deg)
        th = [math.radians(a) + s * step for a, s in zip(cfg.motors.initial_angles_deg,
                                                          res.steps)]
        ref_PM = nominal.dcm(th[0], th[1])
    axis = np.asarray(cfg.thruster.direction_P)
    a, b = dcm_PM.T @ axis, ref_PM.T @ axis
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), float(a @ b)))


# ---- the manifest ------------------------------------------------------------------------------

def _read_manifest(path: Path, fingerprint: str) -> dict[int, dict]:
    """Finished runs by index. A torn last line (no newline, or not JSON) is cut off so that run
    is redone; damage anywhere else is an error."""
    raw = path.read_bytes()
    if not raw:
        return {}
    keep_upto = len(raw) if raw.endswith(b"\n") else raw.rfind(b"\n") + 1
    lines = raw[:keep_upto].split(b"\n")[:-1]
    records: dict[int, dict] = {}
    for n, line in enumerate(lines, start=1):
        try:
            r = json.loads(line)
        except ValueError:
            if n == len(lines):  # torn final line that happens to end in a newline
                keep_upto -= len(line) + 1
                break
            raise CampaignError(f"{path}:{n}: not a manifest record: the manifest is damaged "
                                "before its last line; start a new campaign directory") from None
        if n == 1:
            if r.get("campaign") != fingerprint:
                raise CampaignError(
                    f"{path}:1: written by a different campaign (fingerprint "
                    f"{r.get('campaign')!r}, this one is {fingerprint!r}): resume only the "
                    "campaign that wrote it, or choose a new --out")
            continue
        records.setdefault(int(r["index"]), r)
    if keep_upto != len(raw):
        with open(path, "r+b") as f:
            f.truncate(keep_upto)
            f.flush()
            os.fsync(f.fileno())
    return records


class _Manifest:
    def __init__(self, path: Path, fingerprint: str, runs: int, fresh: bool) -> None:
        self.f = open(path, "ab")
        if fresh:
            self.append({"campaign": fingerprint, "runs": runs})

    def append(self, record: dict) -> None:
        self.append_many([record])

    def append_many(self, records: list[dict]) -> None:
        """Append whole lines, then fsync: a crash leaves at most a torn last line."""
        self.f.write("".join(json.dumps(r, allow_nan=False) + "\n" for r in records).encode())
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()


def _record(index: int, values: dict, result: dict) -> dict:
    return {"index": index, "status": result["status"], "error": result["error"],
            "values": values, "outputs": result["outputs"]}


# ---- the campaign ------------------------------------------------------------------------------

class _Bar:
    def __init__(self, total: int, done: int, enabled: bool) -> None:
        self.total, self.done, self.failed = total, done, 0
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.perf_counter()
        self.first = done

    def update(self, ok: bool) -> None:
        self.done += 1
        self.failed += 0 if ok else 1
        if not self.enabled:
            return
        frac = self.done / self.total
        rate = (self.done - self.first) / max(1e-9, time.perf_counter() - self.start)
        eta = (self.total - self.done) / rate if rate > 0 else float("nan")
        bar = "#" * int(frac * 40) + "-" * (40 - int(frac * 40))
        sys.stderr.write(f"\r[{bar}] {self.done}/{self.total} runs, {self.failed} failed, "
                         f"{rate:.2f} runs/s, eta {eta:5.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _atomic_write(path: Path, write: Callable[[Path], None]) -> None:
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    try:
        write(tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _write_states(path: Path, states: dict) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    _atomic_write(path, lambda t: pq.write_table(pa.table({k: np.asarray(v) for k, v in
                                                           states.items()}), t))


def run_campaign(campaign: Campaign | str | Path, out_dir: str | Path, client: Any = None, *,
                 workers: int | None = None, scheduler: str | None = None, resume: bool = False,
                 progress: bool = False, runner: Callable | None = None,
                 chunk: int | None = None):
    """Run a campaign and return its results table (pyarrow.Table, one row per run by index).

    client: a distributed.Client to submit to; else ``scheduler`` (an address) is connected to,
    else a LocalCluster of ``workers`` processes (default: the cores), one thread each, is
    started and closed afterwards. resume: run only what ``DIR/manifest.jsonl`` lacks.
    runner: the function run on a worker (default :func:`run_one`; tests wrap it).
    chunk: runs per Dask task (default: up to 16, at least 4 tasks per worker), so the
    scheduler's per-task cost is shared by short runs; results are recorded per task.
    A KeyboardInterrupt cancels what is running and propagates; every finished run stays in
    the manifest and runs.parquet is not written.
    """
    from distributed import Client, LocalCluster, as_completed
    from distributed.client import CancelledError

    camp = campaign if isinstance(campaign, Campaign) else load_campaign(campaign)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    manifest_path = out / MANIFEST
    fp = camp.fingerprint()
    if manifest_path.exists() and not resume:
        raise CampaignError(f"{manifest_path}: a campaign was already run in {out}: pass "
                            "--resume (resume=True) to finish it, or choose a new --out")
    done = _read_manifest(manifest_path, fp) if manifest_path.exists() else {}
    results = out / RESULTS
    if results.exists():  # about to change: never leave one that looks complete
        results.unlink()
    _atomic_write(out / RESOLVED, lambda t: t.write_text(camp.resolved_toml(), encoding="utf-8"))
    if camp.keep == "states":
        (out / "runs").mkdir(exist_ok=True)
    todo = [i for i in range(camp.runs) if i not in done]
    manifest = _Manifest(manifest_path, fp, camp.runs, fresh=not manifest_path.exists()
                         or manifest_path.stat().st_size == 0)
    bar = _Bar(camp.runs, camp.runs - len(todo), progress)
    own: list = []
    futures: list = []
    try:
        if todo:
            if client is None:
                if scheduler:
                    client = Client(scheduler)
                else:
                    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                           threads_per_worker=1, processes=True,
                                           dashboard_address=":0")
                    own.append(cluster)
                    client = Client(cluster)
                own.insert(0, client)
            base = camp.base  # a few kB, sent with each task: survives any worker's death
            fn = runner or run_one
            specs = {i: RunSpec(i, camp.values(i), camp.keep, camp.seed, camp.table_noise_deg)
                     for i in todo}
            token = uuid.uuid4().hex[:8]  # keys unique to this submission (not reused on resume)
            if chunk is None:
                n_workers = max(1, len(client.scheduler_info().get("workers", {})))
                chunk = max(1, min(kMaxChunk, len(todo) // (kChunksPerWorker * n_workers)))
            groups = {f"gimbalkit-runs-{fp}-{token}-{k}": todo[k:k + chunk]
                      for k in range(0, len(todo), chunk)}
            futures = [client.submit(run_chunk, [specs[i] for i in idx], base, fn, key=key,
                                     pure=False) for key, idx in groups.items()]
            cancelled = 0
            for fut in as_completed(futures):
                idx = groups[fut.key]
                try:
                    got = fut.result()
                except CancelledError:  # not run: stays missing from the manifest
                    cancelled += len(idx)
                    continue
                except Exception as exc:  # noqa: BLE001 - e.g. KilledWorker: recorded
                    got = [{"status": "error", "error": f"{type(exc).__name__}: {exc}",
                            "outputs": {}}] * len(idx)
                fut.release()
                for i, result in zip(idx, got):
                    if result.get("states") is not None:
                        _write_states(out / "runs" / f"{i}.parquet", result["states"])
                manifest.append_many([_record(i, specs[i].values, r)
                                      for i, r in zip(idx, got)])
                for result in got:
                    bar.update(result["status"] == "ok")
            if cancelled:
                raise CampaignError(f"{cancelled} runs were cancelled by the scheduler; every "
                                    f"finished run is in {manifest_path}: --resume runs the rest")
    except KeyboardInterrupt:
        for fut in futures:
            fut.cancel()
        raise
    finally:
        bar.close()
        manifest.close()
        for c in own:
            c.close()
    records = _read_manifest(manifest_path, fp)
    table = results_table(camp, records)
    import pyarrow.parquet as pq

    _atomic_write(results, lambda t: pq.write_table(table, t))
    return table


def results_table(camp: Campaign, records: dict[int, dict]):
    """The runs table from manifest records: one row per index, in index order."""
    import pyarrow as pa
    from .scenario import CSV_COLUMNS, EXTRA_COLUMNS

    missing = [i for i in range(camp.runs) if i not in records]
    if missing:
        raise CampaignError(f"runs {missing[:10]} are not in the manifest")
    rows = [records[i] for i in range(camp.runs)]
    cols: dict[str, Any] = {
        "index": pa.array([r["index"] for r in rows], pa.int64()),
        "status": pa.array([r["status"] for r in rows], pa.string()),
        "error": pa.array([r["error"] for r in rows], pa.string()),
    }
    for name in camp.columns:
        cols[name] = pa.array([r["values"][name] for r in rows], pa.float64())
    for name in tuple(CSV_COLUMNS) + tuple(EXTRA_COLUMNS) + OUTPUT_COLUMNS:
        cols[name] = pa.array([r["outputs"].get(name) for r in rows], pa.float64())
    return pa.table(cols)


# ---- the summary -------------------------------------------------------------------------------

def summarize(table) -> dict[str, dict[str, float]]:
    """Mean, std and percentiles (5, 50, 95) of the key outputs over the successful runs."""
    ok = np.asarray(table.column("status").to_pylist()) == "ok"
    out: dict[str, dict[str, float]] = {}
    for name in SUMMARY_COLUMNS:
        x = np.asarray(table.column(name).to_pylist(), dtype=object)[ok].astype(float)
        if x.size == 0:
            continue
        p5, p50, p95 = np.percentile(x, [5, 50, 95])
        out[name] = {"n": int(x.size), "mean": float(x.mean()),
                     "std": float(x.std(ddof=1)) if x.size > 1 else 0.0, "p5": float(p5),
                     "p50": float(p50), "p95": float(p95), "min": float(x.min()),
                     "max": float(x.max())}
    return out


def summary_text(table) -> str:
    n = table.num_rows
    failed = sum(1 for s in table.column("status").to_pylist() if s != "ok")
    lines = [f"{n} runs, {n - failed} ok, {failed} failed",
             f"{'output':<22}{'mean':>12}{'std':>12}{'p5':>12}{'p50':>12}{'p95':>12}"]
    for name, s in summarize(table).items():
        lines.append(f"{name:<22}" + "".join(f"{s[k]:>12.4g}" for k in
                                             ("mean", "std", "p5", "p50", "p95")))
    return "\n".join(lines)


def summary_figures(table) -> dict:
    """Histograms of the key outputs and the running mean of each with its 95 % band."""
    import matplotlib.pyplot as plt

    ok = np.asarray(table.column("status").to_pylist()) == "ok"
    names = [n for n in SUMMARY_COLUMNS[:4]]
    figs = {}
    fig, axes = plt.subplots(2, len(names), figsize=(4 * len(names), 6.5), squeeze=False)
    for k, name in enumerate(names):
        x = np.asarray(table.column(name).to_pylist(), dtype=object)[ok].astype(float)
        if x.size == 0:
            continue
        axes[0][k].hist(x, bins=max(5, min(50, int(np.sqrt(x.size)) + 1)))
        axes[0][k].set_title(name)
        n = np.arange(1, x.size + 1)
        mean = np.cumsum(x) / n
        c = x - x.mean()  # centred for a stable running variance
        ss = np.cumsum(c * c) - n * (np.cumsum(c) / n) ** 2
        var = np.where(n > 1, ss / np.maximum(n - 1, 1), 0.0)
        half = 1.96 * np.sqrt(np.maximum(var, 0.0) / n)
        axes[1][k].plot(n, mean)
        axes[1][k].fill_between(n, mean - half, mean + half, alpha=0.3)
        axes[1][k].set_xlabel("runs (index order)")
        axes[1][k].set_ylabel(f"running mean of {name}")
    fig.tight_layout()
    figs["mc_summary"] = fig
    return figs
