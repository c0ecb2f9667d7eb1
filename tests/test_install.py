"""Atomic install (issue 9 item 10): a process killed (SIGKILL) after any step
of derive/install.py leaves one generated/ (the old or the new tree), and
the next run's recover() finishes the install (or, before the journal,
discards it) so that generated/ and the generated docs agree; stale staging
trees are removed.  Runs on fake trees in tmp, never on the repo."""
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from derive import install

ROOT = Path(__file__).resolve().parents[1]
STEPS = {"exchange": ["staged", "journal", "swapped", "docs/derivations.md", "docs/seed-audit.md",
                      "journal removed"],
         "renames": ["staged", "journal", "old moved aside", "swapped", "docs/derivations.md",
                     "docs/seed-audit.md", "journal removed"]}
CHILD = """
import os, signal, sys
from pathlib import Path
from derive import install
target, kill_at, mode = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
if mode == "renames":
    install.exchange = lambda a, b: False
def hook(step):
    if step == kill_at:
        os.kill(os.getpid(), signal.SIGKILL)
install.hook = hook
staging = install.new_staging(target)
for rel in ("generated/a.txt", "generated/sub/b.txt", "docs/derivations.md", "docs/seed-audit.md"):
    (staging / rel).parent.mkdir(parents=True, exist_ok=True)
    (staging / rel).write_text("new " + rel)
hook("staged")
install.install(target, staging)
"""


def _old_target(tmp_path):
    t = tmp_path / "target"
    for rel in ("generated/a.txt", "generated/old-only.txt", "docs/derivations.md", "docs/seed-audit.md",
                "docs/conventions.md"):
        (t / rel).parent.mkdir(parents=True, exist_ok=True)
        (t / rel).write_text("old " + rel)
    return t


def _version(t):
    """'old' or 'new' for generated/ (must be one whole tree) and for the docs."""
    files = sorted(p.relative_to(t / "generated").as_posix() for p in (t / "generated").rglob("*") if p.is_file())
    gen = {("a.txt", "old-only.txt"): "old", ("a.txt", "sub/b.txt"): "new"}[tuple(files)]
    assert all((t / "generated" / f).read_text().startswith(gen) for f in files)
    docs = {(t / "docs" / d).read_text().split()[0] for d in install.DOCS}
    return gen, docs


def _leftovers(t):
    return sorted(p.name for p in t.iterdir() if p.name.startswith((".derive", ".generated-old")))


@pytest.mark.parametrize("mode, step", [(m, s) for m in sorted(STEPS) for s in STEPS[m]])
def test_kill_at_each_step_is_recovered(tmp_path, mode, step):
    t = _old_target(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    res = subprocess.run([sys.executable, "-c", CHILD, str(t), step, mode], env=env, capture_output=True, text=True)
    assert res.returncode == -signal.SIGKILL, res.stderr
    if mode == "exchange" or step != "old moved aside":
        assert _version(t)[0] in ("old", "new")          # never without generated/
    logs = []
    install.recover(t, log=logs.append)
    gen, docs = _version(t)
    expect = "old" if step == "staged" else "new"
    assert gen == expect and docs == {expect}
    assert (t / "docs" / "conventions.md").read_text() == "old docs/conventions.md"
    assert _leftovers(t) == []
    assert logs, "recover() says what it did"


def test_uninterrupted_install_and_exchange_keeps_no_old_tree(tmp_path):
    t = _old_target(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    res = subprocess.run([sys.executable, "-c", CHILD, str(t), "never", "exchange"], env=env,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert _version(t) == ("new", {"new"}) and _leftovers(t) == []


def test_stale_trees_are_removed_but_not_a_live_one(tmp_path):
    t = _old_target(tmp_path)
    dead = [".derive-999999999-abc", ".generated-old-999999999", ".derive-k2j4h5g6"]
    for name in dead:
        (t / name / "generated").mkdir(parents=True)
    live = install.new_staging(t)                      # this process: alive
    (t / "docs" / ".derivations.md.tmp").write_text("half-written")
    install.recover(t, log=lambda m: None)
    assert _leftovers(t) == [live.name]
    assert not (t / "docs" / ".derivations.md.tmp").exists()
    install.discard(t, live)
    assert _leftovers(t) == []
