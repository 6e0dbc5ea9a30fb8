"""Where hitmem writes: output paths checked before any work, files replaced atomically, disk errors as one line.

Every command that writes checks its ``--out`` (and the cache folder) here first, so a path under a file, an
unwritable place or an existing file where a folder is wanted ends the command in one line before any episode,
render or table. The check writes and removes a probe file in the nearest folder that exists (a permission bit
says nothing to root, a read-only mount or /proc answers only to a real write). Files that a reader must see
whole or not at all (``config.json``, tables, figures, images) go to a temp file beside them and are
``os.replace``-d into place, so a kill or a full disk never leaves half a file. :func:`disk_error` turns the
``OSError`` of a failed write into the one-line error the CLI prints. Imports nothing of hitmem but its errors.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .errors import HitmemError

# the errors that say "this place cannot take the write", as opposed to a bug
DISK_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM, errno.ENOTDIR, errno.EISDIR,
               errno.EEXIST, errno.ENOENT, errno.EIO, errno.EFBIG}


def _reason(e: OSError) -> str:
    return e.strerror or type(e).__name__


def _probe(folder: Path, what: str) -> None:
    """Create and remove a file in ``folder``; a failure is the one-line error for ``what``."""
    try:
        fd, name = tempfile.mkstemp(dir=folder, prefix=".hitmem-probe-")
        os.close(fd)
        os.unlink(name)
    except OSError as e:
        raise HitmemError(f"{what}: {folder}: cannot write there ({_reason(e)})") from None


def _nearest_existing(path: Path, what: str) -> Path:
    """The deepest existing ancestor of ``path`` (itself included); a file on the way is an error."""
    for p in (path, *path.parents):
        if p.exists():
            if not p.is_dir():
                raise HitmemError(f"{what}: {p} is a file, not a folder" + ("" if p == path else f" (in {path})"))
            return p
    return Path.cwd()


def check_out_dir(path: Path | str, what: str = "--out") -> Path:
    """``path`` is a folder, or can be made one, and takes writes; returns it. Creates nothing."""
    path = Path(path).expanduser()
    _probe(_nearest_existing(path, what), what)
    return path


def check_out_file(path: Path | str, what: str = "--out", suffixes: tuple[str, ...] = ()) -> Path:
    """``path`` can be written as a file (not a folder; its folder can be made and takes writes)."""
    path = Path(path).expanduser()
    if suffixes and path.suffix.lower() not in suffixes:
        raise HitmemError(f"{what}: '{path}' must end in {' or '.join(suffixes)}")
    if path.is_dir():
        raise HitmemError(f"{what}: {path} is a folder; give a file name")
    check_out_dir(path.parent, what)
    return path


@contextlib.contextmanager
def atomic_path(path: Path | str) -> Iterator[Path]:
    """A temp path beside ``path`` (same suffix, so writers that go by it pick the format) that becomes ``path``
    when the block ends without an exception; on one the temp file is removed and ``path`` is as it was."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic(path: Path | str, data: str | bytes, fsync: bool = False) -> Path:
    """Replace ``path`` with ``data`` (text as UTF-8) in one step: readers see the old file or the new one."""
    path = Path(path)
    with atomic_path(path) as tmp, tmp.open("wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
        if fsync:
            f.flush()
            os.fsync(f.fileno())
    return path


def is_disk_error(e: BaseException) -> bool:
    return isinstance(e, OSError) and e.errno in DISK_ERRNOS


def disk_error(e: OSError, hint: str = "", where: Path | str | None = None) -> HitmemError:
    """The one-line error for a failed write: the file (the error's, else ``where``), the system's reason, and
    ``hint`` (what to do now)."""
    where = e.filename or where or "a file"
    return HitmemError(f"{where}: {_reason(e)}" + (f"; {hint}" if hint else ""))


__all__ = ["check_out_dir", "check_out_file", "atomic_path", "write_atomic", "disk_error", "is_disk_error"]
