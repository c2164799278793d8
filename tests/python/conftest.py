"""Fixtures that more than one test module shares, computed once a session."""

import pytest

import capsize
from cli_fixtures import ROOT

#: The second-generation criteria's box barge (two conditions, limiting KG).
SGISC_BOX = ROOT / "examples/sgisc/box.toml"


@pytest.fixture(scope="session")
def sgisc_box():
    """capsize.sgisc of the box barge: the serial assessment that test_sgisc
    compares with the CLI and test_sgisc_distributed with Dask."""
    return capsize.sgisc(SGISC_BOX)
