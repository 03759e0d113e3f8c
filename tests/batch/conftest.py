"""The batch tests' shared reference run (see batch_helpers for the tiny suites)."""

import pytest

from batch_helpers import batch, records, stable, write_suite


@pytest.fixture(scope="session")
def tiny(nets, tmp_path_factory):
    """The standard tiny suite (cross net x 2 seeds x idm/cv/expert, with the human reference) and its
    results from an uninterrupted 2-worker local batch: what every other run must reproduce."""
    d = tmp_path_factory.mktemp("tiny")
    suite = write_suite(d, nets, ["idm", "cv", "expert"])
    out = d / "ref"
    assert batch(suite, out, "--workers", "2") == 0
    return suite, out, stable(records(out))
