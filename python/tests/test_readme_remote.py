"""The README's Python remote example, run as written against a server started as the README starts it: no
--dds-config and no $EYEPLANT_DDS_CONFIG, so that both find the shipped loopback configuration from where they lie
(the build tree), as a newcomer's fresh clone would."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

DOMAIN = 190  # the README's default (42) is moved to this test's own domain, the only change made to the example


def readme_remote_example(source_dir):
    """The `>>>` lines of the README's block that starts `eyeplant-server`."""
    readme = open(os.path.join(source_dir, "README.md")).read()
    block = re.search(r"\n    \$ build/bin/eyeplant-server &[^\n]*\n((?:    .*\n)+)", readme)
    assert block, "the README has no remote example starting build/bin/eyeplant-server"
    return [line[8:] for line in block.group(1).splitlines() if line.startswith("    >>> ")]


def without_dds_config():
    env = {k: v for k, v in os.environ.items() if k != "EYEPLANT_DDS_CONFIG"}
    return env


@pytest.fixture()
def readme_server(tmp_path, source_dir):
    server_bin = os.environ["EYEPLANT_SERVER_BIN"]
    log = open(tmp_path / "server.log", "w")
    proc = subprocess.Popen([server_bin, "--domain", str(DOMAIN), "--workers", "1", "--surrogate", os.environ["EYEPLANT_TEST_SURROGATE"]],
                            stdout=log, stderr=subprocess.STDOUT, env=without_dds_config())
    try:
        yield
    finally:
        proc.terminate()
        proc.wait(timeout=30)
        log.close()


# The interactive interpreter's own rules (code.InteractiveConsole): each line as typed, expression values printed,
# and any exception fails the run.
CONSOLE = """
import code, json, sys
class Console(code.InteractiveConsole):
    def showtraceback(self):
        super().showtraceback()
        sys.exit(1)
    showsyntaxerror = showtraceback
console = Console()
for line in json.loads(sys.argv[1]):
    if console.push(line):
        sys.exit("incomplete line: " + line)
"""


def test_the_readme_remote_example_finds_the_server(readme_server, source_dir, tmp_path):
    lines = readme_remote_example(source_dir)
    assert any("remote.Client()" in line for line in lines)
    lines = [line.replace("remote.Client()", f"remote.Client(domain={DOMAIN}, discovery_timeout_s=20)") for line in lines]
    out = subprocess.run([sys.executable, "-c", CONSOLE, json.dumps(lines)], capture_output=True, text=True, timeout=120,
                         env=without_dds_config(), cwd=tmp_path)
    assert out.returncode == 0, "\n".join(lines) + "\n" + out.stdout + out.stderr
    loopback = os.path.join(os.path.dirname(os.environ["PYTHONPATH"]), "share", "eyeplant", "dds", "loopback.xml")
    assert f"({DOMAIN}, {os.path.realpath(loopback)!r})" in out.stdout, out.stdout
    assert "('ok', 'eyeplant-" in out.stdout or out.stdout.count("('ok', ") == 2, out.stdout
    assert "('ok', (" in out.stdout, out.stdout


def test_one_default_domain_and_no_silent_fallback(eyeplant_bin, tmp_path):
    import eyeplant

    server_help = subprocess.run([os.environ["EYEPLANT_SERVER_BIN"], "--help"], capture_output=True, text=True).stdout
    cli_help = subprocess.run([eyeplant_bin, "status", "--help"], capture_output=True, text=True).stdout
    for text in (server_help, cli_help):
        assert re.search(r"--domain [^\n]*=42\b", text), text
    assert eyeplant.remote.DEFAULT_DOMAIN == 42
    assert "domain: int = 42" in eyeplant.remote.Client.__init__.__doc__
    env = without_dds_config()
    found = subprocess.run([sys.executable, "-c", "import eyeplant; print(eyeplant.remote.default_dds_config())"], capture_output=True,
                           text=True, env=env)
    assert found.stdout.strip().endswith("share/eyeplant/dds/loopback.xml"), found.stdout + found.stderr
    # the module copied where no configuration lies beside it says so, instead of falling back to Cyclone's defaults
    package = os.path.dirname(eyeplant.__file__)
    alone = tmp_path / "a" / "b" / "eyeplant"
    alone.mkdir(parents=True)
    for f in os.listdir(package):
        if f.endswith(".py") or f.endswith(".so"):
            shutil.copy(os.path.join(package, f), alone / f)
    env["PYTHONPATH"] = str(alone.parent)
    refused = subprocess.run([sys.executable, "-c", "import eyeplant; eyeplant.remote.Client(discovery_timeout_s=1)"], capture_output=True,
                             text=True, env=env, cwd=tmp_path)
    assert refused.returncode != 0
    assert "RuntimeError: no DDS configuration" in refused.stderr and "pass dds_config=FILE" in refused.stderr, refused.stderr
