"""The shipped type stubs of gimbalkit._core list exactly what the extension defines."""
import ast
from pathlib import Path

import gimbalkit
from gimbalkit import _core

STUB = Path(gimbalkit.__file__).resolve().parent / "_core" / "__init__.pyi"


def test_stubs_are_installed_and_current():
    assert STUB.is_file(), "run scripts/gen_stubs.sh"
    tree = ast.parse(STUB.read_text())
    stub_all = next(ast.literal_eval(node.value) for node in tree.body
                    if isinstance(node, ast.AnnAssign) and node.target.id == "__all__")
    public = sorted(n for n in dir(_core) if not n.startswith("_"))
    assert sorted(stub_all) == public, "stubs are stale: run scripts/gen_stubs.sh"
    classes = {node.name for node in tree.body if isinstance(node, ast.ClassDef)}
    for name in public:
        if isinstance(getattr(_core, name), type):
            assert name in classes, name
