"""How cosim.world loads libsumo: its API without the package's start-up imports, SUMO_HOME as the package sets it,
and the real package still importable afterwards on the same simulation."""

import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _python(code: str, env: dict | None = None) -> str:
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip().splitlines()[-1]


def test_the_world_loads_libsumo_without_traci_sumolib_or_package_metadata():
    # what libsumo's __init__ would import: 0.08-0.27 s of every process's start-up (docs/performance-log.md)
    out = _python("import sys, cosim.world; print(sorted(m for m in sys.modules if m.split('.')[0] in "
                  "('traci', 'sumolib', 'libsumo') or m == 'importlib.metadata'))")
    assert out == "['libsumo._libsumo', 'libsumo.libsumo']"


def test_sumo_home_is_set_as_the_libsumo_package_sets_it():
    env = {k: v for k, v in os.environ.items() if k not in ("SUMO_HOME", "PROJ_LIB", "PROJ_DATA")}
    show = "import os; print(os.environ.get('SUMO_HOME'), os.environ.get('PROJ_LIB'), os.environ.get('PROJ_DATA'))"
    ours = _python("import cosim.world; " + show, env)
    theirs = _python("import libsumo; " + show, env)
    assert ours == theirs and "None" not in ours


def test_the_real_package_imported_afterwards_drives_the_same_simulation(nets):
    code = f"""
import cosim.world as w
w.traci.start(w.WorldConfig({nets['straight']!r}).sumo_args([]))
for _ in range(7):
    w.traci.simulationStep()
import libsumo
print(libsumo.vehicle is w.traci.vehicle, hasattr(libsumo, 'constants'), libsumo.simulation.getTime())
libsumo.close()
"""
    assert _python(code) == "True True 0.7"
