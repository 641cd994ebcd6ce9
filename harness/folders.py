"""Folders the harness writes into: it marks every folder it creates, replaces (--force)
only folders it marked, never follows a path through '..' or a symlink when it deletes, and
holds a lock so that a second command cannot write the same folder at the same time.

Every command that writes (run, verify, validate, sweep, compare, report) goes through
claim() or lock(); nothing else in the harness deletes a folder it did not make.
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path
from typing import IO

from .errors import HarnessError

#: The file in every folder the harness made.
MARKER = ".harness-run"
#: The lock file a writing command holds (flock) while it writes the folder.
LOCK = ".harness-lock"
#: Locks held by this process, kept open until it exits.
_held: dict[Path, IO[str]] = {}


#: Inside `resuming()` (a command's --resume): claim() keeps a folder the harness made as it
#: is, so that finished cases are read back instead of being run again.
RESUMING: ContextVar[bool] = ContextVar("RESUMING", default=False)


@contextmanager
def resuming(on: bool = True) -> Iterator[None]:
    token = RESUMING.set(on)
    try:
        yield
    finally:
        RESUMING.reset(token)


def check_path(path: Path, what: str = "folder") -> Path:
    """A path the harness may create or write: absolute, no '..', no spaces (OpenFOAM
    cannot read a case whose path has a space)."""
    path = Path(path).expanduser()
    if ".." in path.parts:
        raise HarnessError(f"{what} {path}: write the path without '..'")
    absolute = path if path.is_absolute() else Path.cwd() / path
    if any(ord(ch) < 32 or ord(ch) == 127 for ch in str(absolute)):
        raise HarnessError(f"{what} {str(absolute)!r}: control characters in a path")
    if any(ch.isspace() for ch in str(absolute)):
        raise HarnessError(
            f"{what} {absolute}: OpenFOAM cannot handle paths with spaces; "
            "choose a path without them"
        )
    return absolute


def is_marked(path: Path) -> bool:
    return (path / MARKER).is_file()


def lock(path: Path) -> None:
    """Hold the folder's lock for the rest of this process; refuse if another holds it."""
    path = Path(path)
    key = path.resolve()
    if key in _held:
        return
    handle = open(path / LOCK, "a+")  # noqa: SIM115 (kept open: the lock lives with it)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.seek(0)
        holder = handle.read().strip() or "another process"
        handle.close()
        raise HarnessError(
            f"{path} is being written by another harness command ({holder}); "
            "wait for it to finish or choose another folder"
        ) from None
    handle.seek(0)
    handle.truncate()
    handle.write(f"pid {os.getpid()}")
    handle.flush()
    _held[key] = handle


def release(path: Path) -> None:
    """Give up the folder's lock (the end of an operation that claimed it)."""
    handle = _held.pop(Path(path).resolve(), None)
    if handle is not None:
        handle.close()


def _mark(path: Path, command: str) -> None:
    (path / MARKER).write_text(
        json.dumps(
            {
                "made_by": "proppant-harness",
                "command": command,
                "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            }
        )
        + "\n"
    )


def claim(
    path: Path,
    force: bool = False,
    command: str = "run",
    what: str = "run folder",
) -> Path:
    """Create `path` as a harness folder (marked and locked) and return it, absolute.

    An empty or missing folder is taken; a folder the harness made is replaced with
    force and refused without; anything else is refused whatever the flags."""
    path = check_path(path, what)
    if path.is_symlink():
        raise HarnessError(
            f"{what} {path} is a symbolic link; the harness does not write "
            "through links (give the folder it points to)"
        )
    if path.exists() and not path.is_dir():
        raise HarnessError(f"{what} {path} is a file, not a folder")
    if path.is_dir() and any(p.name != LOCK for p in path.iterdir()):
        if not is_marked(path):
            raise HarnessError(
                f"{what} {path} exists and was not made by the harness (no {MARKER} in it); "
                "the harness replaces only folders it made: choose another folder, or empty "
                "or remove this one yourself"
            )
        if RESUMING.get():
            lock(path)
            return path
        if not force:
            raise HarnessError(f"{what} {path} exists and is not empty; use --force to replace it")
        lock(path)
        for child in path.iterdir():
            if child.name == LOCK:
                continue
            if child.is_dir() and not child.is_symlink():
                shutil.rmtree(child)
            else:
                child.unlink()
    try:
        path.mkdir(parents=True, exist_ok=True)
        lock(path)
        _mark(path, command)
    except PermissionError:
        raise HarnessError(f"cannot write {what} {path}: permission denied") from None
    except OSError as exc:
        raise HarnessError(f"cannot write {what} {path}: {exc.strerror or exc}") from None
    return path


def existing(path: Path, what: str = "run folder") -> Path:
    """A folder the harness writes into again (rerun, report): it must exist. It is locked
    when the harness made it (it or the run folder around it holds the marker); a folder
    of someone else's gets no lock file of ours."""
    path = check_path(path, what)
    if not path.is_dir():
        raise HarnessError(
            f"{what} {path} does not exist"
            if not path.exists()
            else f"{what} {path} is not a folder"
        )
    if not os.access(path, os.W_OK):
        raise HarnessError(f"cannot write {what} {path}: permission denied")
    for folder in (path, path.parent):
        if is_marked(folder):
            lock(folder)
            break
    return path
