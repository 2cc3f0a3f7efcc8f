"""A campaign's output folder: the ownership rules of `gimbalkit run` (gimbalkit.output) for a
folder a campaign keeps writing into, and its all-or-nothing outputs.

- The folder holds nothing but the campaign's own files (``CAMPAIGN_FILES``, the per-run states
  under ``runs/`` and its temporary files): anything else (a `gimbalkit run` output, a stray
  file, a link) is refused, so a campaign never deletes or mixes with files it did not write.
  Neither the folder nor any of its files may be a symbolic link.
- One campaign at a time: the folder is locked (flock) while a campaign uses it.
- The results (runs.parquet, summary.txt, mc_summary.png, campaign.resolved.toml) are written to
  temporary files and renamed into place only when every run is recorded, runs.parquet last: a
  failed or interrupted campaign never leaves a runs.parquet that looks complete. The manifest
  is the one file that grows as runs finish (gimbalkit.mc_manifest).
- A campaign that recorded nothing leaves nothing: the folder is removed again when it created
  it and it is still empty.
"""
from __future__ import annotations

import errno
import fcntl
import os
import re
import secrets
from pathlib import Path

from .campaign import CampaignError
from .mc_manifest import MANIFEST, check_manifest_path
from .output import _fsync_dir, _pid_alive

__all__ = ["CampaignFolder", "RESULTS", "RESOLVED", "SUMMARY", "FIGURE", "STATES_DIR",
           "CAMPAIGN_FILES"]

RESULTS = "runs.parquet"
RESOLVED = "campaign.resolved.toml"
SUMMARY = "summary.txt"
FIGURE = "mc_summary.png"
STATES_DIR = "runs"
#: Every file a campaign writes into its folder (besides runs/<index>.parquet).
CAMPAIGN_FILES = (MANIFEST, RESULTS, RESOLVED, SUMMARY, FIGURE)
#: The results, in the order they are renamed into place (runs.parquet, the sign of a complete
#: campaign, last).
_RESULT_FILES = (RESOLVED, SUMMARY, FIGURE, RESULTS)
_TMP_RE = re.compile(r"\.(?P<name>.+)\.tmp-(?P<pid>\d+)-[0-9a-f]+")
_STATES_RE = re.compile(r"\d+\.parquet")


class CampaignFolder:
    """The output folder of a campaign, checked and locked for as long as it is used."""

    def __init__(self, out: str | os.PathLike) -> None:
        text = os.fsdecode(os.fspath(out))
        if text.strip() == "":
            raise CampaignError(f"--out {text!r} is empty: give the folder to write into, "
                                "e.g. --out out_mc")
        self.shown = text
        self.path = Path(os.path.abspath(text))
        if self.path.is_symlink():
            raise CampaignError(f"output folder {text!r} is a symbolic link (to "
                                f"{os.readlink(self.path)!r}); give the folder itself")
        if self.path.exists() and not self.path.is_dir():
            raise CampaignError(f"output folder {text!r} exists and is not a folder")
        self._made = [p for p in [self.path, *self.path.parents] if not p.exists()][::-1]
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise CampaignError(f"cannot create the output folder {text!r}: "
                                f"{exc.strerror or exc}") from None
        self._lock()
        self.temps: list[Path] = []
        try:
            check_manifest_path(self.manifest)
            self._check_own()
        except BaseException:
            self.close()
            self._remove_if_made()
            raise

    @property
    def manifest(self) -> Path:
        return self.path / MANIFEST

    def _lock(self) -> None:
        self.fd = os.open(self.path, os.O_RDONLY | os.O_DIRECTORY)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            os.close(self.fd)
            self.fd = None
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise CampaignError(f"output folder {self.shown!r} is in use by another "
                                    "campaign (gimbalkit mc holds its lock): wait for it to "
                                    "end, or choose another --out") from None
            raise

    def _stale(self, folder: Path, name: str) -> bool:
        """A temporary file of a campaign process that is gone: removed. True for any of ours."""
        m = _TMP_RE.fullmatch(name)
        if not m:
            return False
        if not _pid_alive(int(m.group("pid"))) or int(m.group("pid")) == os.getpid():
            (folder / name).unlink(missing_ok=True)
        return True

    def _foreign(self) -> list[str]:
        out = []
        for name in sorted(os.listdir(self.path)):
            p = self.path / name
            if self._stale(self.path, name):
                continue
            if name == STATES_DIR and p.is_dir() and not p.is_symlink():
                out += [f"{STATES_DIR}/{n}" for n in sorted(os.listdir(p))
                        if not self._stale(p, n) and not (_STATES_RE.fullmatch(n) and
                                                          (p / n).is_file() and
                                                          not (p / n).is_symlink())]
            elif name not in CAMPAIGN_FILES or not p.is_file() or p.is_symlink():
                out.append(name)
        return out

    def _check_own(self) -> None:
        foreign = self._foreign()
        if foreign:
            listed = ", ".join(repr(e) for e in foreign[:5]) + (" ..." if len(foreign) > 5
                                                                else "")
            raise CampaignError(
                f"output folder {self.shown!r} holds {listed}, which gimbalkit mc does not "
                "write (or a link or folder of that name); a campaign never deletes or mixes "
                "with files it did not write: give an empty or new folder, or the folder of "
                "this campaign (with --resume)")

    # ---- writing ----------------------------------------------------------------------------
    def tmp(self, name: str, folder: Path | None = None) -> Path:
        """A temporary file beside ``name`` (removed by :meth:`abort`)."""
        p = (folder or self.path) / f".{name}.tmp-{os.getpid()}-{secrets.token_hex(4)}"
        self.temps.append(p)
        return p

    def clear_results(self) -> None:
        """Remove the results of an earlier run of the campaign: they are about to change."""
        for name in _RESULT_FILES[::-1]:
            (self.path / name).unlink(missing_ok=True)

    def write_atomic(self, path: Path, data: bytes) -> None:
        """A file written whole (temporary file, fsync, rename)."""
        path.parent.mkdir(exist_ok=True)
        tmp = self.tmp(path.name, path.parent)
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
        self.temps.remove(tmp)

    def commit(self, files: dict[str, Path]) -> list[Path]:
        """Rename the results' temporary files into place, runs.parquet last."""
        done = []
        for name in _RESULT_FILES:
            if name in files:
                with open(files[name], "rb") as f:
                    os.fsync(f.fileno())
                os.replace(files[name], self.path / name)
                self.temps.remove(files[name])
                done.append(self.path / name)
        _fsync_dir(self.path)
        return done

    def abort(self) -> None:
        """Remove every temporary file; the folder too when this campaign made it and it is
        still empty (a campaign that recorded nothing leaves nothing)."""
        for p in self.temps:
            p.unlink(missing_ok=True)
        self.temps = []
        states = self.path / STATES_DIR
        if states.is_dir() and not any(states.iterdir()):
            states.rmdir()
        self._remove_if_made()

    def _remove_if_made(self) -> None:
        for p in reversed(self._made):
            try:
                p.rmdir()  # only if empty
            except OSError:
                break

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
