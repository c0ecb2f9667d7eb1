"""Atomic install of a staged build into a target directory T.

A build is staged in T/.derive-<pid>-XXXX/ (generated/ and docs/), then:
  1. the journal T/.derive-journal.json is written atomically (the commit
     point): the staging tree's name and the inode of its generated/;
  2. swap: T/generated and the staged generated/ are exchanged in one
     renameat2(RENAME_EXCHANGE) where the OS has it, else by two renames
     (T/generated -> staging/generated-old, staged -> T/generated);
  3. the generated docs are moved into T/docs, one os.replace per file;
  4. the journal is removed, then the staging tree.
Every step is idempotent and judged from the disk (is T/generated the staged
inode? is the staged doc still there?), so a run that finds a journal
finishes the install (recover); a staging tree without a journal is simply
discarded.  A kill before the journal leaves T as it was; after it, the next
run completes the install, so T ends with one generated/ and docs that match
it.  Staging trees of dead processes and .generated-old-* trees (older
versions of this tool) are removed.  Two runs must not install into the same
T at the same time.
"""
import ctypes
import ctypes.util
import json
import os
import re
import shutil
import tempfile
import time
from pathlib import Path

JOURNAL = ".derive-journal.json"
STAGING_PREFIX = ".derive-"
DOCS = ("derivations.md", "seed-audit.md")


def hook(step):
    """Called after each install step; tests replace it to inject kills."""


def new_staging(target):
    target.mkdir(parents=True, exist_ok=True)
    return Path(tempfile.mkdtemp(prefix=f"{STAGING_PREFIX}{os.getpid()}-", dir=target))


def _write_atomic(path, text):
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def _fsync_dir(d):
    if os.name == "posix":
        fd = os.open(d, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


_RENAME_EXCHANGE, _AT_FDCWD = 2, -100


def exchange(a, b):
    """Swap two directory entries atomically (Linux renameat2). False if unsupported."""
    libc_name = ctypes.util.find_library("c")
    if os.name != "posix" or not libc_name:
        return False
    libc = ctypes.CDLL(libc_name, use_errno=True)
    fn = getattr(libc, "renameat2", None)
    if fn is None:
        return False
    rc = fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE)
    return rc == 0


def _swap(target, staging, new_ino):
    cur, new = target / "generated", staging / "generated"
    if cur.exists() and cur.stat().st_ino == new_ino:
        return
    if cur.exists():
        if exchange(new, cur):
            hook("swapped")
            return
        os.rename(cur, staging / "generated-old")
        hook("old moved aside")
    os.rename(new, cur)
    hook("swapped")


def _finish(target, staging, new_ino):
    _swap(target, staging, new_ino)
    docs = target / "docs"
    docs.mkdir(exist_ok=True)
    for name in DOCS:
        src = staging / "docs" / name
        if src.exists():
            os.replace(src, docs / name)
            hook(f"docs/{name}")
    _fsync_dir(target)
    (target / JOURNAL).unlink()
    hook("journal removed")
    shutil.rmtree(staging, ignore_errors=True)


def install(target, staging):
    """Swap staging/generated and staging/docs/* into target (see module doc)."""
    new_ino = (staging / "generated").stat().st_ino
    _write_atomic(target / JOURNAL, json.dumps({"staging": staging.name, "new_ino": new_ino}) + "\n")
    hook("journal")
    _finish(target, staging, new_ino)


def _owner_alive(path):
    """Does the process that made this staging tree still run?"""
    m = re.match(r"\.(?:derive|generated-old)-(\d+)(?:-|$)", path.name)
    if not m:
        return False
    pid = int(m.group(1))
    if pid == os.getpid():
        return True
    if os.name != "posix":
        return time.time() - path.stat().st_mtime < 3600
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def recover(target, log=print):
    """Finish an interrupted install, then remove stale temporary trees."""
    journal = target / JOURNAL
    if journal.exists():
        data = json.loads(journal.read_text())
        log(f"[derive] finishing the install interrupted in {data['staging']}")
        _finish(target, target / data["staging"], data["new_ino"])
    for p in list(target.glob(f"{STAGING_PREFIX}*")) + list(target.glob(".generated-old-*")):
        if p.is_dir() and not _owner_alive(p):
            log(f"[derive] removing stale {p.name}/")
            shutil.rmtree(p, ignore_errors=True)
    for p in [target / (JOURNAL + ".tmp"), *(target / "docs").glob(".*.tmp")]:
        if p.is_file():
            p.unlink()


def discard(target, staging):
    """Remove a staging tree unless a journal still refers to it."""
    journal = target / JOURNAL
    if journal.exists() and json.loads(journal.read_text()).get("staging") == staging.name:
        return
    shutil.rmtree(staging, ignore_errors=True)
