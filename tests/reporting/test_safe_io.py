"""Safe writes of the report and errata: symlinks refused, a killed run resumable,
no byte outside the output directory changed."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from aircraft_ss.reporting._safe_io import UnsafeWriteError, write_file
from aircraft_ss.reporting.cli import main
from aircraft_ss.reporting.report import MANIFEST, ReportError, _Writer, write_report


def _tree_hash(root):
    """Hash of every name, link target and byte under ``root`` (links not followed)."""
    h = hashlib.sha256()
    for dirpath, dirnames, filenames in sorted(os.walk(root)):
        dirnames.sort()
        for name in sorted(dirnames + filenames):
            p = os.path.join(dirpath, name)
            h.update(p.encode())
            if os.path.islink(p):
                h.update(b"->" + os.readlink(p).encode())
            elif os.path.isfile(p):
                with open(p, "rb") as fh:
                    h.update(fh.read())
    return h.hexdigest()


@pytest.fixture
def sentinel(tmp_path):
    """A tree outside the output directory whose bytes must never change."""
    s = tmp_path / "sentinel"
    s.mkdir()
    (s / "victim.md").write_text("precious")
    (s / "victim.json").write_text(json.dumps({"files": ["x"], "generator": "someone"}))
    return s


def _quick_sections(monkeypatch):
    """The report cut down to its cheap sections (the writer is what is tested)."""
    from aircraft_ss.reporting import report as report_module

    monkeypatch.setattr(report_module, "SECTIONS",
                        [report_module._section_table2, report_module._section_errata])


@pytest.mark.parametrize("name", ["index.md", "table2.md", "errata.md"])
@pytest.mark.parametrize("dangling", [False, True])
def test_report_refuses_a_symlinked_report_file(tmp_path, sentinel, monkeypatch, name, dangling):
    _quick_sections(monkeypatch)
    out = tmp_path / "out"
    write_report(out)                                    # an earlier report of ours
    target = sentinel / ("nowhere.md" if dangling else "victim.md")
    before = _tree_hash(sentinel)
    (out / name).unlink()
    (out / name).symlink_to(target)
    for force in (False, True):
        with pytest.raises(ReportError, match=f"{name} is a symlink"):
            write_report(out, force=force)
        assert main(["report", "--out", str(out)] + (["--force"] if force else [])) == 2
    assert _tree_hash(sentinel) == before and not (sentinel / "nowhere.md").exists()
    (out / name).unlink()
    write_report(out)                                    # the link removed, a rerun succeeds
    assert (out / "index.md").is_file() and not (out / "index.md").is_symlink()


@pytest.mark.parametrize("dangling", [False, True])
def test_report_refuses_a_symlinked_manifest(tmp_path, sentinel, dangling):
    out = tmp_path / "out"
    out.mkdir()
    before = _tree_hash(sentinel)
    (out / MANIFEST).symlink_to(sentinel / ("gone.json" if dangling else "victim.json"))
    with pytest.raises(ReportError, match="symlink"):
        write_report(out, force=True)
    assert _tree_hash(sentinel) == before
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST]


def test_report_refuses_a_foreign_manifest(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / MANIFEST).write_text(json.dumps({"files": ["a"], "generator": "someone"}))
    with pytest.raises(ReportError, match="not a report manifest"):
        write_report(out, force=True)


def test_report_refuses_a_symlinked_output_directory(tmp_path, sentinel):
    link = tmp_path / "out"
    link.symlink_to(sentinel, target_is_directory=True)
    before = _tree_hash(sentinel)
    with pytest.raises(ReportError, match="is a symlink"):
        write_report(link, force=True)
    assert _tree_hash(sentinel) == before


def test_force_checks_every_name_before_writing_anything(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "index.md").write_text("my index")
    with pytest.raises(ReportError, match="index.md exists and was not written by a report"):
        write_report(out, force=True)
    assert sorted(p.name for p in out.iterdir()) == ["index.md"]    # nothing written, no manifest


def test_manifest_lists_each_file_before_it_exists(tmp_path):
    out = tmp_path / "out"
    w = _Writer(out, force=False)
    first = json.loads((out / MANIFEST).read_text())
    assert first["complete"] is False and first["files"] == []
    w.text("table2.md", "x\n")
    assert json.loads((out / MANIFEST).read_text())["files"] == ["table2.md"]
    w.close()
    assert json.loads((out / MANIFEST).read_text())["complete"] is True
    assert sorted(p.name for p in out.iterdir()) == sorted([MANIFEST, "table2.md"])  # no temp left


def _processes_with(text):
    """Pids of the running processes whose command line holds ``text`` (Linux /proc; none elsewhere)."""
    found = []
    for entry in Path("/proc").glob("[0-9]*") if Path("/proc/self/cmdline").exists() else ():
        try:
            cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            state = (entry / "stat").read_text().split(") ", 1)[1][:1]
        except OSError:
            continue
        if text in cmd and state != "Z":
            found.append(int(entry.name))
    return found


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_a_killed_report_run_can_be_rerun(tmp_path, sentinel, monkeypatch, sig):
    out = tmp_path / "out"
    before = _tree_hash(sentinel)
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, "-m", "aircraft_ss.reporting.cli", "report", "--out", str(out)],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "fig5_nose_tyre.png").exists():
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the report finished before it could be killed"
        proc.send_signal(sig)
        proc.wait(30)
    finally:
        if proc.poll() is None:
            proc.kill()
    # no worker of the killed report lives on (forked with its command line, they die with it:
    # a section takes seconds, so a worker left to finish its own would still be found here)
    deadline = time.monotonic() + 1.0
    while time.monotonic() < deadline and _processes_with(str(out)):
        time.sleep(0.05)
    assert not _processes_with(str(out)), "a worker of the killed report is still running"
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["complete"] is False
    real = {p.name for p in out.iterdir() if not p.name.endswith(".tmp")}
    assert real - {MANIFEST} <= set(manifest["files"])     # every file left is recorded
    assert "index.md" not in real
    _quick_sections(monkeypatch)
    for force in (False, True):            # a rerun succeeds, with and without force
        write_report(out, force=force)
        assert json.loads((out / MANIFEST).read_text())["complete"] is True
    assert _tree_hash(sentinel) == before


def test_errata_out_refuses_symlinks_and_bad_places(tmp_path, sentinel, capsys):
    before = _tree_hash(sentinel)
    link = tmp_path / "errata.md"
    link.symlink_to(sentinel / "victim.md")
    dangling = tmp_path / "dangling.md"
    dangling.symlink_to(sentinel / "new.md")
    for target in (link, dangling):
        for force in ([], ["--force"]):
            assert main(["errata", "--out", str(target), *force]) == 2
            err = capsys.readouterr().err
            assert "symlink" in err and err.count("\n") == 1
    assert _tree_hash(sentinel) == before and not (sentinel / "new.md").exists()
    assert main(["errata", "--out", str(tmp_path / "missing" / "e.md")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["errata", "--out", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err
    assert main(["errata", "--out", str(tmp_path / "ok.md")]) == 0
    assert (tmp_path / "ok.md").read_text().startswith("# Errata")


def test_report_out_under_a_file_or_read_only_is_one_line(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["report", "--out", str(f / "sub")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("aircraft-ss: error:") and err.count("\n") == 1 and "Traceback" not in err
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):
            pytest.skip("running as a user who can write anywhere")
        assert main(["report", "--out", str(ro / "rep")]) == 2
        err = capsys.readouterr().err
        assert "cannot create" in err and err.count("\n") == 1
    finally:
        ro.chmod(0o700)


def test_write_file_never_follows_a_link(tmp_path, sentinel):
    before = _tree_hash(sentinel)
    (tmp_path / "l").symlink_to(sentinel / "victim.md")
    with pytest.raises(UnsafeWriteError, match="symlink"):
        write_file(tmp_path / "l", "x", overwrite=True)
    with pytest.raises(FileExistsError):
        write_file(sentinel / "victim.md", "x")
    assert _tree_hash(sentinel) == before


def test_report_in_a_place_that_refuses_writes_is_one_line(tmp_path, capsys, monkeypatch):
    # the read-only case for a user who can write anywhere: the directory cannot be made
    from pathlib import Path

    def refuse(self, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "mkdir", refuse)
    assert main(["report", "--out", str(tmp_path / "new")]) == 2
    err = capsys.readouterr().err
    assert "cannot create directory" in err and "Permission denied" in err and err.count("\n") == 1


def test_debug_shows_the_traceback(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(ReportError):
        main(["--debug", "report", "--out", str(f)])
