"""Import Basilisk and the gimbalkit_bsk extension for the cross-validation tests, or skip them
with the install command; GIMBALKIT_REQUIRE_BASILISK=1 (CI) turns the skip into a failure."""
import importlib
import os
from pathlib import Path

import pytest


def require(module: str, how: str):
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        if os.environ.get("GIMBALKIT_REQUIRE_BASILISK") == "1":
            raise
        pytest.skip(f"{module} is not importable ({exc}); install it with {how}",
                    allow_module_level=True)


def basilisk_scenario():
    """scenarios/scenarioBasiliskGimbal.py as the module scenarioBasiliskGimbal, loaded once."""
    from gimbalkit.script import load_script

    scenarios = Path(__file__).resolve().parents[2] / "scenarios"
    return load_script(scenarios / "scenarioBasiliskGimbal.py")


def require_basilisk_and_extension():
    require("Basilisk", "pip install '.[basilisk]' (bsk==2.12.1)")
    return require("gimbalkit_bsk", "pip install ./swig (the gimbalkit-basilisk extension)")
