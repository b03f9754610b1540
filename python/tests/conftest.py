"""What the tests of the Python module get from CTest (tests/CMakeLists.txt): the programs, the loopback DDS
configuration, the shared quick surrogate and the source tree."""
import os
import subprocess
import time

import pytest


def env(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run these tests through ctest (the README's test command)")
    return value


@pytest.fixture(scope="session")
def eyeplant_bin():
    return env("EYEPLANT_BIN")


@pytest.fixture(scope="session")
def test_surrogate():
    return env("EYEPLANT_TEST_SURROGATE")


@pytest.fixture(scope="session")
def source_dir():
    return env("EYEPLANT_SOURCE_DIR")


@pytest.fixture()
def server(tmp_path):
    """An eyeplant-server on a domain of its own (170), loopback only; yields (domain, dds_config)."""
    domain, config = 170, env("EYEPLANT_DDS_CONFIG")
    log = open(tmp_path / "server.log", "w")
    proc = subprocess.Popen(
        [env("EYEPLANT_SERVER_BIN"), "--domain", str(domain), "--dds-config", config, "--workers", "1",
         "--surrogate", env("EYEPLANT_TEST_SURROGATE")],
        stdout=log, stderr=subprocess.STDOUT)
    time.sleep(0.2)
    try:
        yield domain, config
    finally:
        proc.terminate()
        proc.wait(timeout=30)
        log.close()
