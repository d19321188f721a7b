# The paths the Python tests use, from the environment ctest gives them (tests/CMakeLists.txt).
import os
import pathlib

import pytest

DATA = pathlib.Path(os.environ["HEXDOM_DATA_DIR"])
EXE = os.environ["HEXDOM_EXE"]


@pytest.fixture
def data():
    return DATA


@pytest.fixture
def exe():
    return EXE
