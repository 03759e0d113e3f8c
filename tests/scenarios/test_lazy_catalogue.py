"""The scenario catalogue loads on first use: a plain scored run (which imports cosim.scenarios.outcome) does not
pay for the eight types' modules, and the package's names still resolve."""

import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TYPE_MODULES = ("cosim.scenarios.catalogue", "cosim.scenarios.base", "cosim.scenarios.road", "cosim.scenarios.vehicles")


def _loaded(code: str) -> list[str]:
    code += f"; import sys; print('loaded:' + ','.join(m for m in {TYPE_MODULES!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    return list(filter(None, out.stdout.strip().splitlines()[-1].removeprefix("loaded:").split(",")))


def test_a_scored_run_does_not_load_the_catalogue():
    # what `cosim sim` imports before its rollout, the scoring's scenario verdict included
    assert _loaded("import cosim.session, cosim.evaluation.report, cosim.expert_reference, cosim.cli") == []


def test_the_catalogue_loads_on_first_use():
    assert _loaded("from cosim.scenarios import CATALOGUE; assert len(CATALOGUE) == 8") == list(TYPE_MODULES)


def test_an_unknown_name_is_an_attribute_error():
    import cosim.scenarios

    with pytest.raises(AttributeError, match="no attribute 'CATALOG'"):
        cosim.scenarios.CATALOG  # noqa: B018
