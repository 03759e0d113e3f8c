"""Suite files: expansion, ids, and bad suites (one line, exit code 2)."""

import pytest

from cosim.batch.suite import load_suite
from cosim.cli import main
from cosim.errors import InputError


def _suite(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    return str(p)


def test_expansion_and_ids(nets, tmp_path):
    (tmp_path / "r.rou.xml").write_text('<routes><route id="ego" edges="w_in c_e"/></routes>')
    s = load_suite(_suite(tmp_path, f"""
seeds = [3, 4]
planners = ["pdm", {{spec = "momadv2:ssmq=off", label = "w/o SSM-Q", group = "components"}}]
[[scenarios]]
nets = ["{nets['cross']}", "{nets['straight']}"]
routes = "generated"
seconds = [5, 10]
[[scenarios]]
net = "{nets['cross']}"
routes = ["r.rou.xml", "generated"]
seeds = [3]
planners = ["idm"]
"""))
    assert len(s.tasks) == 2 * 2 * 2 * 2 + 2
    ids = [t.id for t in s.tasks]
    assert len(set(ids)) == len(ids)
    assert "cross-gen-s3-5s/pdm" in ids and "straight-gen-s4-10s/momadv2__ssmq=off" in ids
    assert "cross-r-s3-60s/idm" in ids and "cross-gen-s3-60s/idm" in ids
    assert [p.label for p in s.planners] == ["pdm", "w/o SSM-Q", "idm"]
    assert s.planners[1].group == "components" and s.human and s.timeout_s == 600


@pytest.mark.parametrize("text, expect", [
    ("seeds = [1", "malformed suite TOML"),
    ("planners = ['pdm']", "[[scenarios]]"),
    ("[[scenarios]]\nnet = 'absent.net.xml'", "network file not found"),
    ("[[scenarios]]\nnet = '{net}'\nroutes = 'none.rou.xml'", "routes file not found"),
    ("planners = ['nope']\n[[scenarios]]\nnet = '{net}'", "unknown planner 'nope'"),
    ("planners = ['missing.py:X']\n[[scenarios]]\nnet = '{net}'", "planner file not found"),
    ("seed = [1]\n[[scenarios]]\nnet = '{net}'", "unknown key(s) seed"),
    ("seeds = [-1]\n[[scenarios]]\nnet = '{net}'", "non-negative integers"),
    ("seconds = 0\n[[scenarios]]\nnet = '{net}'", "positive"),
])
def test_bad_suite(nets, tmp_path, text, expect):
    path = _suite(tmp_path, text.format(net=nets["cross"]))
    with pytest.raises(InputError, match=None) as e:
        load_suite(path)
    assert expect in str(e.value)


def test_bad_suite_is_one_line_exit_2(tmp_path, capsys):
    rc = main(["batch", "--suite", str(tmp_path / "absent.toml"), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "suite file not found" in err[0]


@pytest.mark.parametrize("name", ["default", "ablations", "consistency", "hard", "dev", "unseen", "unseen_fresh"])
def test_shipped_suites_load_and_their_planners_exist(name):
    import os

    from cosim.planners import make_planner

    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    s = load_suite(os.path.join(root, "suites", f"{name}.toml"))
    assert s.tasks
    for spec in sorted({t.planner.spec for t in s.tasks}):
        make_planner(spec)  # an unknown planner or option would be an InputError
