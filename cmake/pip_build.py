"""The CMake build behind setup.py and swig/setup.py: a build directory that a later pip install
reuses, and progress lines a user sees.

pip builds a local project in its own tree (build/temp.*), but in a new isolated environment each
time: the build requirements' headers sit under a fresh /tmp/pip-build-env-* path, so every
compile command changed and ninja recompiled everything. Here those headers are copied once into
the build directory, under a name keyed by their content, so that an unchanged source tree
configures to the same commands and ninja has nothing to do.
"""
import hashlib
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path


def progress(message: str) -> None:
    """One line for the user. pip captures a build's output and shows it only with -v or on
    failure, so the line goes to the controlling terminal when there is one, else to stderr."""
    line = f"gimbalkit: {message}\n"
    try:
        with open("/dev/tty", "w") as tty:
            # \r: over the spinner character pip may have left at the start of the line.
            tty.write("\r" + line)
            return
    except OSError:
        pass
    sys.stderr.write(line)
    sys.stderr.flush()


def _content_hash(root: Path, entries) -> str:
    digest = hashlib.sha256()
    for entry in entries:
        top = root / entry
        for path in sorted(top.rglob("*")) if top.is_dir() else [top]:
            if path.is_file():
                digest.update(str(path.relative_to(root)).encode() + b"\0")
                digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def stable_copy(name: str, root: Path, entries, dest_parent: Path) -> Path:
    """Copies root's entries (folders or files) to dest_parent/<name>-<content hash> unless that
    copy exists (its files keep their first timestamps) and removes older copies of name.
    Returns the copy."""
    dest = dest_parent / f"{name}-{_content_hash(root, entries)}"
    if not dest.is_dir():
        tmp = dest_parent / f".{dest.name}.tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        for entry in entries:
            if (root / entry).is_dir():
                shutil.copytree(root / entry, tmp / entry, symlinks=True)
            else:
                shutil.copy2(root / entry, tmp / entry)
        tmp.rename(dest)
    for old in dest_parent.glob(f"{name}-*"):
        if old != dest:
            shutil.rmtree(old, ignore_errors=True)
    return dest


_OUTPUT_SUFFIXES = {".o", ".a", ".so", ".pyd", ".dll"}


def _snapshot(build_dir: Path) -> dict:
    files = {}
    for path in build_dir.rglob("*"):
        if path.is_file() and not path.is_symlink() and path.suffix not in _OUTPUT_SUFFIXES \
                and not path.name.startswith(".ninja_"):
            st = path.stat()
            files[path] = (st.st_mtime_ns, hashlib.sha256(path.read_bytes()).digest())
    return files


def configure(source_dir: Path, build_dir: Path, args) -> None:
    """Runs cmake afresh (the cache may name a deleted isolated environment's tools). Files the
    configure step rewrites with the same content (bsk-sdk's file(WRITE) headers) get their old
    timestamps back, so nothing that includes them is rebuilt."""
    build_dir.mkdir(parents=True, exist_ok=True)
    (build_dir / "CMakeCache.txt").unlink(missing_ok=True)
    before = _snapshot(build_dir)
    subprocess.run(["cmake", "-S", str(source_dir), "-B", str(build_dir), *args], check=True)
    for path, (mtime, digest) in before.items():
        if path.is_file():
            st = path.stat()
            if st.st_mtime_ns != mtime and hashlib.sha256(path.read_bytes()).digest() == digest:
                os.utime(path, ns=(st.st_atime_ns, mtime))


def _minutes(seconds: float) -> str:
    return f"{int(seconds // 60)} min {int(seconds % 60)} s" if seconds >= 60 else f"{seconds:.0f} s"


def build(build_dir: Path, targets, jobs: str, what: str, estimate: str) -> None:
    """cmake --build with ninja's output passed on (pip -v shows it) and a progress line about
    every quarter of the steps."""
    dry = subprocess.run(["cmake", "--build", str(build_dir), "--parallel", jobs, *targets, "--",
                          "-n"], capture_output=True, text=True, check=True).stdout
    compiles = len(re.findall(r"^\[\d+/\d+\] Building", dry, flags=re.M))
    if compiles == 0:
        progress(f"{what}: reusing the earlier build in {build_dir}")
    else:
        progress(f"building {what}: {compiles} files to compile ({estimate}); pip install -v "
                 "shows each step")
    start = time.monotonic()
    proc = subprocess.Popen(["cmake", "--build", str(build_dir), "--parallel", jobs, *targets],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    quarter = 1
    for line in proc.stdout:
        sys.stdout.write(line)
        sys.stdout.flush()
        m = re.match(r"\[(\d+)/(\d+)\]", line)
        if compiles and m and int(m.group(1)) >= quarter * int(m.group(2)) / 4 and quarter < 4:
            quarter += 1
            progress(f"  step {m.group(1)}/{m.group(2)} after {_minutes(time.monotonic() - start)}")
    if proc.wait() != 0:
        raise subprocess.CalledProcessError(proc.returncode, proc.args)
    progress(f"built {what} in {_minutes(time.monotonic() - start)}")
