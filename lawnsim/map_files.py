"""Reading a map file's bytes safely, and its text: the helpers every map reader shares.

Only regular files of at most :data:`MAX_FILE_BYTES` are read: a directory, a
device (``/dev/zero``), a FIFO or a socket is refused before it is opened for
reading, and never blocks. This module imports no map reader.
"""

from __future__ import annotations

import os
import stat

from .ground import MapError

__all__ = ["MAX_FILE_BYTES", "check_map_file", "decode_text", "read_map_bytes"]

MAX_FILE_BYTES = 50 * 2**20
"""Largest map file read [bytes] (50 MiB); larger files are refused before reading."""


def read_map_bytes(path: str | os.PathLike, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a map file, read only if it is a regular file of at most ``limit`` bytes.

    The file is checked with ``stat`` before it is opened, opened without
    blocking (``O_NONBLOCK``: a FIFO swapped in after the check cannot hang the
    read) and checked again on the open descriptor.

    Raises
    ------
    MapError
        ``"<path>: cannot read the map: <reason>"`` if the file is missing,
        unreadable, a directory, not a regular file or larger than ``limit``.
    """
    source = str(path)
    refuse = _refusal(source)
    check_map_file(path, limit)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as err:
        raise refuse(err.strerror or type(err).__name__) from None
    try:
        _check_regular(os.fstat(fd), limit, refuse)
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as err:
        raise refuse(err.strerror or type(err).__name__) from None
    finally:
        os.close(fd)
    if size > limit:
        raise refuse(f"it grew beyond {_megabytes(limit)} while being read")
    return b"".join(chunks)


def check_map_file(path: str | os.PathLike, limit: int = MAX_FILE_BYTES) -> None:
    """Raise MapError unless ``path`` is a regular file of at most ``limit`` bytes (``stat``, no ``open``)."""
    refuse = _refusal(str(path))
    try:
        info = os.stat(path)
    except OSError as err:
        raise refuse(err.strerror or type(err).__name__) from None
    _check_regular(info, limit, refuse)


def _refusal(source: str):
    def refuse(reason: str) -> MapError:
        return MapError(f"{source}: cannot read the map: {reason}")

    return refuse


def _check_regular(info: os.stat_result, limit: int, refuse) -> None:
    """Raise ``refuse(reason)`` unless ``info`` is a regular file of at most ``limit`` bytes."""
    mode = info.st_mode
    if stat.S_ISDIR(mode):
        raise refuse("it is a directory, not a map file")
    if not stat.S_ISREG(mode):
        kinds = ((stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
                 (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))
        kind = next((name for test, name in kinds if test(mode)), "a special file")
        raise refuse(f"it is {kind}, not a regular file")
    if info.st_size > limit:
        raise refuse(f"it is {_megabytes(info.st_size)}, more than the {_megabytes(limit)} a map file may have")


def _megabytes(size: int) -> str:
    return f"{size / 2**20:.3g} MB"


def decode_text(data: bytes, source: str) -> str:
    """``data`` as UTF-8 text (a BOM dropped), or MapError naming the line of the first bad byte."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise MapError(f"{source}:{line}: not UTF-8 text (byte {err.start})") from None
    return text
