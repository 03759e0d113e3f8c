"""Bad input to `cosim replay`: one line saying what is wrong and what to do, exit status 2."""

import os
import shutil

import pytest
from mcap.writer import Writer

from cosim.cli import main


def _run(args, capsys):
    capsys.readouterr()
    rc = main(["replay"] + args)
    return rc, capsys.readouterr().err.strip().splitlines()


def _mcap(path, metadata=None):
    with open(path, "wb") as f:
        w = Writer(f)
        w.start()
        if metadata:
            w.add_metadata(*metadata)
        sid = w.register_schema("x", "jsonschema", b"{}")
        cid = w.register_channel("/x", "json", sid)
        w.add_message(cid, 1, b"{}", 1)
        w.finish()
    return str(path)


@pytest.mark.parametrize("case", ["missing", "empty", "not_mcap", "foreign_mcap", "newer_format", "truncated"])
def test_bad_file(case, recorded, tmp_path, capsys):
    p = tmp_path / "x.mcap"
    expect = {"missing": "recording not found", "empty": "is empty", "not_mcap": "not an MCAP file",
              "foreign_mcap": "not a cosim recording", "newer_format": "upgrade cosim",
              "truncated": "truncated"}[case]
    if case == "empty":
        p.write_bytes(b"")
    elif case == "not_mcap":
        p.write_text("<net/>\n")
    elif case == "foreign_mcap":
        _mcap(p)
    elif case == "newer_format":
        _mcap(p, ("cosim.recording", {"format_version": "2", "writer": "cosim-recorder/2"}))
    elif case == "truncated":
        with open(recorded[0], "rb") as f:
            p.write_bytes(f.read(os.path.getsize(recorded[0]) // 2))
    rc, err = _run([str(p), "--rescore"], capsys)
    assert rc == 2 and len(err) == 1 and expect in err[0], err
    if case == "truncated":
        assert "--salvage" in err[0]


def test_missing_or_changed_network(nets, sim_run, tmp_path, capsys):
    """The net is looked up at its recorded path; --net gives another copy, checked by sha256."""
    run = tmp_path / "run"
    shutil.copytree(sim_run, run)
    mcap = str(run / "rollout.mcap")
    rc, err = _run([mcap, "--rescore", "--net", str(tmp_path / "gone.net.xml")], capsys)
    assert rc == 2 and len(err) == 1 and "missing; pass --net" in err[0]
    changed = tmp_path / "changed.net.xml"
    changed.write_text(open(nets["cross"]).read().replace("13.89", "13.90"))
    rc, err = _run([mcap, "--rescore", "--net", str(changed)], capsys)
    assert rc == 2 and len(err) == 1 and "differs from the one" in err[0]
    copy = tmp_path / "copy.net.xml"
    shutil.copy(nets["cross"], copy)
    assert main(["replay", mcap, "--rescore", "--net", str(copy)]) == 0


def test_salvage_of_nothing(tmp_path, capsys):
    p = tmp_path / "x.mcap"
    p.write_bytes(b"\x89MCAP0\r\n\x01")  # the magic and one byte of a record
    rc, err = _run([str(p), "--salvage"], capsys)
    assert rc == 2 and len(err) == 1 and "nothing to salvage" in err[0]
