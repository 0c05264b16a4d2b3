"""Safe file writing: temporary name, rename, never through a symlink.

Every file the report and ``aircraft-ss errata --out`` write goes through
:func:`write_file`:

* the target is inspected with :func:`os.lstat`; a symlink (dangling or
  not) or anything but a regular file is refused, so no write can land
  outside the directory the user named;
* the bytes go to a new temporary file in the same directory, created with
  ``O_CREAT | O_EXCL | O_NOFOLLOW`` (it cannot exist before, and cannot be a
  link), flushed to disk, and then renamed onto the target with
  :func:`os.replace` (or hard-linked with :func:`os.link` when the target must
  not exist yet, which fails instead of overwriting). A rename replaces a
  directory entry and never follows a symlink, so even a link planted
  between the check and the rename is replaced, not followed;
* a run killed between the two steps leaves at most a hidden temporary file
  ``.<name>.<pid>.tmp`` beside the target, never a half-written target.

The directory itself is checked by :func:`check_directory`: it must be a real
directory, and its last path component must not be a symlink (the parents
may be: ``/tmp`` is a link on some systems). Everything is written relative
to a descriptor of that directory opened with ``O_NOFOLLOW``, so renaming or
replacing the directory during a run cannot redirect the writes.
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

from .._checks import flag

__all__ = ["UnsafeWriteError", "check_directory", "DirectoryHandle", "write_file"]


class UnsafeWriteError(ValueError):
    """A file or directory cannot be written without risk to other files."""


def _lstat(name, dir_fd=None):
    try:
        return os.lstat(name, dir_fd=dir_fd)
    except FileNotFoundError:
        return None


def check_directory(path: Path, create: bool = False, allow_symlink: bool = False) -> Path:
    """Check that ``path`` is a real directory (not a symlink), optionally creating it.

    Parameters
    ----------
    path : pathlib.Path
        The directory.
    create : bool, optional
        Create it (and its parents) if missing. Default False.
    allow_symlink : bool, optional
        Accept a symlink to a directory (for the directory of a single file
        the user named). Default False.

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    UnsafeWriteError
        If ``path`` is a symlink, exists and is not a directory, is missing
        (without ``create``), or cannot be created.
    """
    create = flag("create", create)
    allow_symlink = flag("allow_symlink", allow_symlink)
    st = _lstat(path)
    if st is not None and stat.S_ISLNK(st.st_mode):
        if not allow_symlink:
            raise UnsafeWriteError(f"{path} is a symlink; give the real directory it points to")
        try:
            st = os.stat(path)
        except OSError:
            raise UnsafeWriteError(f"directory {path} does not exist (dangling symlink)") from None
    if st is None:
        if not create:
            raise UnsafeWriteError(f"directory {path} does not exist")
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UnsafeWriteError(f"cannot create directory {path}: {exc.strerror or exc}") from None
        st = _lstat(path)
        if st is None or stat.S_ISLNK(st.st_mode):
            raise UnsafeWriteError(f"{path} changed while it was created; not writing into it")
    if not stat.S_ISDIR(st.st_mode):
        raise UnsafeWriteError(f"{path} exists and is not a directory")
    return path


class DirectoryHandle:
    """An open directory (``O_NOFOLLOW``) into which files are written safely.

    Parameters
    ----------
    path : pathlib.Path
        A directory accepted by :func:`check_directory`.
    follow : bool, optional
        Open it even if ``path`` is a symlink to a directory. Default False.
    """

    def __init__(self, path: Path, follow: bool = False):
        follow = flag("follow", follow)
        self.path = Path(path)
        flags = os.O_RDONLY | getattr(os, "O_DIRECTORY", 0)
        if not follow:
            flags |= getattr(os, "O_NOFOLLOW", 0)
        try:
            self.fd = os.open(self.path, flags)
        except OSError as exc:
            raise UnsafeWriteError(f"cannot open directory {self.path}: {exc.strerror or exc}") from None

    def close(self) -> None:
        """Release the directory descriptor."""
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def kind(self, name: str) -> str | None:
        """What ``name`` is in the directory: None (absent), ``"file"``,
        ``"symlink"`` or ``"other"`` (a directory, socket, ...); never follows a link."""
        st = _lstat(name, dir_fd=self.fd)
        if st is None:
            return None
        if stat.S_ISLNK(st.st_mode):
            return "symlink"
        return "file" if stat.S_ISREG(st.st_mode) else "other"

    def read_text(self, name: str) -> str:
        """The text of a regular file of the directory, opened without following links."""
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0), dir_fd=self.fd)
        with os.fdopen(fd, "rb") as fh:
            return fh.read().decode("utf-8")

    def write(self, name: str, data: bytes, overwrite: bool) -> None:
        """Write ``data`` to ``name`` through a temporary file and a rename.

        Parameters
        ----------
        name : str
            A plain file name (no directory part).
        data : bytes
            The content.
        overwrite : bool
            Replace an existing regular file; if False an existing file is an
            error (``FileExistsError``).

        Raises
        ------
        UnsafeWriteError
            If ``name`` is a symlink (dangling or not) or not a regular file.
        FileExistsError
            If it exists and ``overwrite`` is False.
        """
        if os.sep in name or (os.altsep and os.altsep in name) or name in ("", ".", ".."):
            raise UnsafeWriteError(f"{name!r} is not a plain file name")
        where = self.path / name
        kind = self.kind(name)
        if kind == "symlink":
            raise UnsafeWriteError(f"{where} is a symlink; not writing through it (remove it first)")
        if kind == "other":
            raise UnsafeWriteError(f"{where} exists and is not a regular file")
        if kind == "file" and not overwrite:
            raise FileExistsError(f"{where} exists")
        tmp = f".{name}.{os.getpid()}.tmp"
        flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0)
        try:
            fd = os.open(tmp, flags, 0o666, dir_fd=self.fd)
        except FileExistsError:
            raise UnsafeWriteError(f"{self.path / tmp} exists; remove this leftover temporary file") from None
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            if overwrite:
                os.replace(tmp, name, src_dir_fd=self.fd, dst_dir_fd=self.fd)
            else:
                try:
                    os.link(tmp, name, src_dir_fd=self.fd, dst_dir_fd=self.fd, follow_symlinks=False)
                except FileExistsError:
                    raise FileExistsError(f"{where} exists") from None
                except OSError as exc:     # no hard links on this file system
                    if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EXDEV):
                        raise
                    if self.kind(name) is not None:
                        raise FileExistsError(f"{where} exists") from None
                    os.replace(tmp, name, src_dir_fd=self.fd, dst_dir_fd=self.fd)
        finally:
            if _lstat(tmp, dir_fd=self.fd) is not None:
                os.unlink(tmp, dir_fd=self.fd)


def write_file(path, data: bytes | str, overwrite: bool = False) -> Path:
    """Write one file safely: never through a symlink, never half-written.

    Parameters
    ----------
    path : str or pathlib.Path
        The target file; its directory must exist (it may be reached through
        a symlink the user named: only the file itself is never a link).
    data : bytes or str
        The content (a str is written as UTF-8).
    overwrite : bool, optional
        Replace an existing regular file. Default False.

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    UnsafeWriteError
        If the directory is missing or not a directory, or the
        target is a symlink (dangling or not) or not a regular file.
    FileExistsError
        If the target exists and ``overwrite`` is False.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> write_file(d / "a.txt", "hello").read_text()
    'hello'
    """
    overwrite = flag("overwrite", overwrite)
    path = Path(path)
    if path.name in ("", ".", ".."):
        raise UnsafeWriteError(f"{path} is a directory, not a file name")
    if isinstance(data, str):
        data = data.encode("utf-8")
    st = _lstat(path)
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise UnsafeWriteError(f"{path} is a directory; give a file name")
    check_directory(path.parent, allow_symlink=True)
    with DirectoryHandle(path.parent, follow=True) as d:
        d.write(path.name, data, overwrite)
    return path
