"""The walls of the house (docs/architecture.md): pure modules never load the simulator, plain data
imports nothing of the project, one module touches libsumo and one touches fcl."""

import ast
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PURE = ("cosim.scoring", "cosim.evaluation", "cosim.evaluation.frames", "cosim.evaluation.report",
        "cosim.evaluation.openloop", "cosim.evaluation.closedloop", "cosim.recording.reader", "cosim.recording.cli",
        "cosim.recording.render", "cosim.batch.report", "planner.agent", "cosim.scenarios", "cosim.rollout_log")


def _loaded_after_import(module: str) -> set[str]:
    code = (f"import importlib, sys; importlib.import_module({module!r}); "
            "print(','.join(sorted({m.split('.')[0] if m.split('.')[0] in ('libsumo', 'traci') else m for m in sys.modules}"
            " & {'libsumo', 'traci', 'cosim.world', 'cosim.session'})))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    return set(filter(None, out.stdout.strip().split(",")))


@pytest.mark.parametrize("module", PURE)
def test_pure_modules_do_not_load_the_world(module):
    assert _loaded_after_import(module) == set(), f"importing {module} loads the simulator"


def _imports(path: str) -> set[str]:
    tree = ast.parse(open(path).read(), path)
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def _sources():
    for pkg in ("cosim", "planner"):
        for d, _, files in os.walk(os.path.join(ROOT, pkg)):
            for f in files:
                if f.endswith(".py"):
                    p = os.path.join(d, f)
                    yield os.path.relpath(p, ROOT), _imports(p)


def test_only_the_world_imports_libsumo_and_only_collision_imports_fcl():
    sumo = sorted(p for p, names in _sources() if any(n.split(".")[0] in ("libsumo", "traci") for n in names))
    fcl = sorted(p for p, names in _sources() if any(n.split(".")[0] == "fcl" for n in names))
    assert sumo == ["cosim/world.py"]
    assert fcl == ["cosim/geometry/collision.py"]


def test_nothing_but_the_world_reaches_into_it_for_libsumo():
    """The libsumo handle never leaves cosim/world.py: nobody imports `traci` from it."""
    for p, _ in _sources():
        tree = ast.parse(open(os.path.join(ROOT, p)).read())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module == "cosim.world":
                assert not {a.name for a in node.names} & {"traci", "tc"}, p


def test_the_plain_data_types_import_nothing_of_the_project():
    for p in ("cosim/types.py",):
        assert not {n for n in _imports(os.path.join(ROOT, p)) if n.split(".")[0] in ("cosim", "planner")}, p


def test_replay_rescore_runs_without_libsumo(nets, tmp_path):
    out = tmp_path / "run"
    subprocess.run([sys.executable, "-m", "cosim", "sim", "--net", nets["cross"], "--planner", "idm", "--seconds", "6",
                    "--warmup", "2", "--out", str(out), "--quiet", "--no-human"], cwd=ROOT, check=True, capture_output=True)
    code = ("import sys; from cosim.cli import main; rc = main(['replay', sys.argv[1], '--rescore']); "
            "print('LOADED', ','.join(m for m in sys.modules if m.split('.')[0] == 'libsumo' or m == 'cosim.world') or 'none'); "
            "sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code, str(out / "rollout.mcap")], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "identical" in r.stdout and "LOADED none" in r.stdout
