"""What the Python tests share: paths from ctest's environment, and DDS settings that keep these
tests' participants apart from every other suite's and run's (their own domain and topic
prefix, named after this build)."""
import hashlib
import json
import os

import pytest

SOURCE = os.environ["SUBTASK_SOURCE_DIR"]
BIN = os.environ["SUBTASK_BIN_DIR"]
CLI = os.path.join(BIN, "subtask")


def config(n):
    return os.path.join(SOURCE, "configs", f"paper_sim{n}.json")


def dds_overrides(name):
    """{key: value} overrides for a DDS run of `name` alone: this file's domain, and topics
    named after this build and `name`."""
    suite = hashlib.md5(BIN.encode()).hexdigest()[:8]
    return {"dds.domain": int(os.environ["SUBTASK_TEST_DDS_DOMAIN"]), "dds.prefix": f"test_{suite}_py_{name}/"}


@pytest.fixture
def dds(request):
    """dds_overrides() for this test."""
    return dds_overrides(request.node.name)


def set_args(overrides):
    """The same overrides as the CLI's --set arguments."""
    out = []
    for key, value in overrides.items():
        out += ["--set", f"{key}={value if isinstance(value, str) else json.dumps(value)}"]
    return out
