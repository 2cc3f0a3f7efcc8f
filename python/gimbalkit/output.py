"""All-or-nothing output folders: a run writes into a temporary folder beside the output folder
and renames it into place only when every file is complete.

Guarantee (Linux, and any system where ``renameat2(RENAME_EXCHANGE)`` works on the file system):
the output folder holds either the complete previous result or the complete new one at every
instant; the new folder and the old one are swapped by one rename. Elsewhere (or on a file system
that refuses the exchange) the old folder is first renamed aside, then the new one into place:
between those two renames the folder is briefly absent, never mixed. A run that fails or is
interrupted removes its temporary folder and leaves the previous result as it was (or nothing).

An existing output folder is replaced only when it is empty or holds nothing but the files
gimbalkit writes (``OUTPUT_NAMES``, regular files, no symbolic links): a folder with anything
else in it is refused, so a run never deletes files it did not write. The output folder itself
must not be a symbolic link, and nothing is ever written through one.
"""
from __future__ import annotations

import ctypes
import errno
import json
import os
import re
import shutil
import signal
import tempfile
import threading
from pathlib import Path
from typing import Iterable

__all__ = ["OutputError", "OutputFolder", "OUTPUT_NAMES", "MANIFEST_NAME"]

MANIFEST_NAME = "manifest.json"
_TMP_TAG = ".gimbalkit-tmp-"
_OLD_TAG = ".gimbalkit-old-"


class OutputError(ValueError):
    """The output folder cannot be used (it names the folder and why)."""


def _figure_names() -> tuple[str, ...]:
    from .plots import FIGURE_STEMS, TREE_FIGURE_STEMS

    return tuple(f"{stem}.png" for stem in FIGURE_STEMS + TREE_FIGURE_STEMS)


#: Every file name a run may write into its output folder; and a gimbal body's figures,
#: "<stem>_<body name>.png" (is_output_name).
OUTPUT_NAMES = ("states.csv", "events.csv", "config.resolved.toml", MANIFEST_NAME) + _figure_names()
_BODY_FIGURE = re.compile(r"(?:" + "|".join(re.escape(n[:-4]) for n in _figure_names())
                          + r")_[A-Za-z0-9_.-]+\.png")


def is_output_name(name: str) -> bool:
    """Whether a run may write a file of this name (OUTPUT_NAMES or a body's figure)."""
    return name in OUTPUT_NAMES or _BODY_FIGURE.fullmatch(name) is not None


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _exchange(a: Path, b: Path) -> bool:
    """Swap the two paths with one renameat2(RENAME_EXCHANGE); False where that is unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint]
    at_fdcwd, rename_exchange = -100, 2
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP, errno.ENOTSUP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


class OutputFolder:
    """The output folder of one run. Construct it before simulating (it checks the folder,
    creates its parent and the temporary folder), write files at :meth:`path`, then
    :meth:`commit` (rename into place) or :meth:`abort` (remove the temporary folder)."""

    def __init__(self, out: str | os.PathLike) -> None:
        text = os.fspath(out)
        if isinstance(text, bytes):
            text = os.fsdecode(text)
        if text.strip() == "":
            raise OutputError(f"output folder {text!r} is empty: give the folder to write into, "
                              "e.g. --out out")
        self.target = Path(os.path.abspath(text))
        self.shown = text  # as the user wrote it, for messages
        cwd = Path(os.getcwd())
        if self.target == cwd or self.target in cwd.parents:
            raise OutputError(f"output folder {text!r} is the current folder or contains it; "
                              "a run replaces its output folder as a whole: give a subfolder, "
                              "e.g. --out out")
        if self.target.is_symlink():
            raise OutputError(f"output folder {text!r} is a symbolic link (to "
                              f"{os.readlink(self.target)!r}); give the folder itself")
        self.previous = False
        if self.target.exists():
            if not self.target.is_dir():
                raise OutputError(f"output folder {text!r} exists and is not a folder")
            self._check_replaceable()
            self.previous = True
        parent = self.target.parent
        # Folders this run creates above the output folder: removed again when it fails.
        self._made = [p for p in [parent, *parent.parents] if not p.exists()][::-1]
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"cannot create the parent folder of {text!r}: "
                              f"{exc.strerror or exc}") from None
        self._remove_stale(parent)
        try:
            self.tmp = Path(tempfile.mkdtemp(prefix=f".{self.target.name}{_TMP_TAG}{os.getpid()}-",
                                             dir=parent))
        except OSError as exc:
            raise OutputError(f"cannot write beside the output folder {text!r} (in "
                              f"{str(parent)!r}): {exc.strerror or exc}") from None
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(self.tmp, 0o777 & ~umask)  # as mkdir would make it (mkdtemp makes it 0700)
        self.written: list[str] = []
        self.committed = False

    # ---- checks ---------------------------------------------------------------------------
    def _check_replaceable(self) -> None:
        try:
            entries = sorted(os.listdir(self.target))
        except OSError as exc:
            raise OutputError(f"cannot read the output folder {self.shown!r}: "
                              f"{exc.strerror or exc}") from None
        foreign = [e for e in entries
                   if not is_output_name(e) or not (self.target / e).is_file()
                   or (self.target / e).is_symlink()]
        if foreign:
            listed = ", ".join(repr(e) for e in foreign[:5]) + (" ..." if len(foreign) > 5 else "")
            raise OutputError(
                f"output folder {self.shown!r} holds {listed}, which gimbalkit does not write "
                "(or a link or folder of that name); a run replaces its output folder as a whole "
                "and never deletes files it did not write: give an empty or new folder, or a "
                "previous gimbalkit output folder")

    def _remove_stale(self, parent: Path) -> None:
        """Temporary and aside folders of runs of this folder that were killed."""
        pattern = re.compile(re.escape(f".{self.target.name}") + "(" + re.escape(_TMP_TAG) + "|"
                             + re.escape(_OLD_TAG) + r")(\d+)-")
        try:
            names = os.listdir(parent)
        except OSError:
            return
        for name in names:
            m = pattern.match(name)
            if m and not _pid_alive(int(m.group(2))):
                shutil.rmtree(parent / name, ignore_errors=True)

    # ---- writing --------------------------------------------------------------------------
    def path(self, name: str) -> Path:
        """Where to write output file `name` (inside the temporary folder)."""
        if not is_output_name(name):
            raise ValueError(f"{name!r} is not an output file name: expected one of "
                             + ", ".join(OUTPUT_NAMES) + " or a body's figure <stem>_<name>.png")
        if name not in self.written:
            self.written.append(name)
        return self.tmp / name

    def final_paths(self) -> list[Path]:
        return [self.target / n for n in self.written]

    def commit(self, manifest: dict) -> list[Path]:
        """Write the manifest, make the files durable and rename the folder into place (with
        SIGINT and SIGTERM held back meanwhile, so an interrupt comes before or after, never
        between the renames)."""
        held = {signal.SIGINT, signal.SIGTERM}
        in_main = threading.current_thread() is threading.main_thread()
        old = signal.pthread_sigmask(signal.SIG_BLOCK, held) if in_main else None
        try:
            return self._commit(manifest)
        finally:
            if old is not None:
                signal.pthread_sigmask(signal.SIG_SETMASK, old)

    def _commit(self, manifest: dict) -> list[Path]:
        with open(self.path(MANIFEST_NAME), "w", encoding="utf-8") as f:
            json.dump(manifest, f, indent=2, sort_keys=True)
            f.write("\n")
            f.flush()
            os.fsync(f.fileno())
        _fsync_dir(self.tmp)
        if not self.target.exists():
            try:
                os.rename(self.tmp, self.target)
                self.committed = True
            except OSError as exc:
                if exc.errno not in (errno.EEXIST, errno.ENOTEMPTY):
                    raise
        if not self.committed:  # a previous result (or one written meanwhile) is replaced
            if _exchange(self.tmp, self.target):
                self.committed = True
                shutil.rmtree(self.tmp, ignore_errors=True)  # now the old result
            else:
                aside = Path(tempfile.mkdtemp(prefix=f".{self.target.name}{_OLD_TAG}"
                                                     f"{os.getpid()}-", dir=self.target.parent))
                os.rename(self.target, aside / "old")
                os.rename(self.tmp, self.target)
                self.committed = True
                shutil.rmtree(aside, ignore_errors=True)
        _fsync_dir(self.target.parent)
        return self.final_paths()

    def abort(self) -> None:
        """Remove the temporary folder (the output folder is left as it was)."""
        if not self.committed:
            shutil.rmtree(self.tmp, ignore_errors=True)
            for p in reversed(self._made):
                try:
                    p.rmdir()  # only if still empty
                except OSError:
                    break

    def unchanged(self) -> str:
        """What a failed run left: for messages."""
        if self.previous:
            return f"the previous result in {self.shown} is unchanged"
        return f"nothing was written ({self.shown} was not created)"

    def __enter__(self) -> "OutputFolder":
        return self

    def __exit__(self, *exc: object) -> None:
        self.abort()


def file_names(paths: Iterable[Path]) -> str:
    return ", ".join(p.name for p in paths)
