"""Fixtures that more than one test module shares, computed once a session."""

import pytest

import capsize
from cli_fixtures import SGISC_BOX


@pytest.fixture(scope="session")
def sgisc_box():
    """capsize.sgisc of the box barge: the serial assessment that test_sgisc
    compares with the CLI and test_sgisc_distributed with Dask."""
    return capsize.sgisc(SGISC_BOX)
