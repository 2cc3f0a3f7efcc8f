"""The command line the scenario scripts share: ``--config``, ``--out DIR``, ``--no-plots``.

A script run with ``--out DIR`` writes what ``gimbalkit run`` writes there; without it nothing is
written and the figures are shown when there is a display. Either way it prints the run's
summary, so that a script on a headless machine never ends silently.
"""
from __future__ import annotations

import argparse
import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType
from typing import Callable, Optional

__all__ = ["can_show", "figure_main", "load_script", "parser", "run_config", "scenario_main"]


def can_show() -> bool:
    """A window can be opened: an interactive matplotlib backend and, on Linux, a display."""
    import matplotlib

    if matplotlib.get_backend().lower() in ("agg", "pdf", "ps", "svg", "cairo", "template"):
        return False
    if sys.platform.startswith("linux"):
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def parser(doc: str, config: Optional[str]) -> argparse.ArgumentParser:
    """The scripts' parser; ``config``: the default of ``--config`` (None: no such option)."""
    p = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    if config is not None:
        p.add_argument("--config", default=config,
                       help="scenario config (TOML), as gimbalkit run takes (default: %(default)s)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="write the outputs (states.csv, figures, manifest) to DIR")
    p.add_argument("--no-plots", action="store_true",
                   help="draw no figures (neither shown nor written)")
    return p


def _show_or_say(figures: dict, out: Optional[str]) -> None:
    """Show the figures when nothing was written and a window can open; else say where they are."""
    if not figures:
        return
    if out is None and can_show():
        import matplotlib.pyplot as plt

        plt.show()
    elif out is None:
        print("no display: the figures were not shown; pass --out DIR to write them")


def scenario_main(doc: str, config: str, argv: Optional[list] = None,
                  name: str = "scenario") -> int:
    """A scenario script's main: run ``--config`` as ``gimbalkit run`` does and print its summary."""
    from .cli import summary_text
    from .scenario import run_scenario

    args = parser(doc, config).parse_args(argv)
    out = args.out
    if out is not None or not can_show():
        import matplotlib

        matplotlib.use("Agg")
    try:
        res = run_scenario(args.config, out, plots=not args.no_plots, quiet=True)
    except (ValueError, RuntimeError, OSError) as exc:  # ConfigError is a ValueError
        unchanged = f"; {out} is unchanged" if out is not None else ""
        print(f"{name}: error: {exc}{unchanged}", file=sys.stderr)
        return 2
    lines = summary_text(res, out or "").splitlines()
    if out is None:
        lines[-1] = "nothing written (pass --out DIR to keep states.csv and the figures)"
    print("\n".join(lines))
    _show_or_say(res.figures, out)
    return 0


def run_config(config: Optional[str], out_dir: Optional[str], show_plots: bool) -> tuple:
    """A config-driven scenario script's ``run``: ``run_scenario`` with the figures (drawn on
    matplotlib's Agg backend unless ``show_plots``, then shown); returns ``(data, figures)``."""
    from .scenario import run_scenario

    if not show_plots:
        import matplotlib

        matplotlib.use("Agg")
    result = run_scenario(config, out_dir, plots=True, quiet=True)
    if show_plots:
        import matplotlib.pyplot as plt

        plt.show()
    return result.data, result.figures


def load_script(path: str | Path) -> ModuleType:
    """The script at ``path`` as the module named after its file, executed once and kept in
    ``sys.modules`` (a dataclass in it needs to find its module)."""
    name = Path(path).stem
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def figure_main(doc: str, run: Callable[..., tuple], summary: Callable[[dict], list],
                argv: Optional[list] = None) -> int:
    """A script whose ``run(show_plots, out_dir, plots)`` returns ``(data, figures)``: runs it,
    prints ``summary(data)`` and the files written."""
    args = parser(doc, None).parse_args(argv)
    if args.out is not None or not can_show():
        import matplotlib

        matplotlib.use("Agg")
    data, figures = run(show_plots=False, out_dir=args.out, plots=not args.no_plots)
    lines = list(summary(data))
    if args.out is not None:
        written = sorted(f for f in os.listdir(args.out))
        lines.append(f"output written to {args.out}/: " + ", ".join(written))
    else:
        lines.append("nothing written (pass --out DIR to keep the figure)")
    print("\n".join(lines))
    _show_or_say(figures, args.out)
    return 0
