"""The server as systemd runs it: the shipped unit passes `systemd-analyze verify` (with ExecStart pointing at this
build), the server speaks the sd_notify protocol to a socket of the test's own (READY=1 once it serves, WATCHDOG=1
at half the interval, STOPPING=1), and its log has timestamps, a debug line per request and a summary per period."""
import os
import re
import shutil
import signal
import socket
import subprocess
import time

import pytest


def env(name):
    return os.environ[name]


def test_the_shipped_unit_verifies(tmp_path):
    analyze = shutil.which("systemd-analyze")
    assert analyze, "systemd-analyze is not installed (Debian's systemd)"
    unit = open(os.path.join(env("EYEPLANT_SOURCE_DIR"), "deploy", "eyeplant-server.service")).read()
    assert "Type=notify" in unit and "DynamicUser=yes" in unit and "WatchdogSec=" in unit
    path = tmp_path / "eyeplant-server.service"
    path.write_text(unit.replace("/usr/bin/eyeplant-server", env("EYEPLANT_SERVER_BIN")))
    out = subprocess.run([analyze, "verify", str(path)], capture_output=True, text=True)
    mine = [line for line in (out.stdout + out.stderr).splitlines() if "eyeplant-server.service" in line]
    assert out.returncode == 0 and not mine, out.stdout + out.stderr


def received(sock, seconds, until=None):
    """The datagrams the server sent within `seconds` (up to the first that starts with `until`, if given)."""
    messages, end = [], time.monotonic() + seconds
    while time.monotonic() < end:
        sock.settimeout(max(0.01, end - time.monotonic()))
        try:
            messages.append(sock.recv(4096).decode())
        except socket.timeout:
            break
        if until and messages[-1].startswith(until):
            break
    return messages


def test_the_server_notifies_systemd_and_logs_each_request(tmp_path):
    notify = str(tmp_path / "notify.sock")
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.bind(notify)
    domain, config = "171", env("EYEPLANT_DDS_CONFIG")
    log = open(tmp_path / "server.log", "w")
    server = subprocess.Popen(
        [env("EYEPLANT_SERVER_BIN"), "--domain", domain, "--dds-config", config, "--surrogate", env("EYEPLANT_TEST_SURROGATE"),
         "--id", "sd1", "--log-level", "debug", "--log-summary-s", "1"],
        stdout=log, stderr=subprocess.STDOUT, env={**os.environ, "NOTIFY_SOCKET": notify, "WATCHDOG_USEC": "400000"})
    try:
        start = received(sock, 30, until="READY=1")
        assert start and start[-1].startswith("READY=1\nSTATUS=serving in domain 171 as sd1"), start
        assert any(m.startswith("STATUS=loading") for m in start), start  # said before it was ready
        serving = received(sock, 1.5)
        assert sum(m == "WATCHDOG=1" for m in serving) >= 4, serving  # every 200 ms of the 400 ms interval
        plan = subprocess.run([env("EYEPLANT_BIN"), "plan", "--remote", "--planner", "linear", "--goal-deg", "10,5", "--domain", domain,
                               "--dds-config", config], capture_output=True, text=True, timeout=120)
        assert plan.returncode == 0, plan.stdout + plan.stderr
        time.sleep(1.5)  # a summary period
        server.send_signal(signal.SIGTERM)
        assert any(m.startswith("STOPPING=1") for m in received(sock, 5, until="STOPPING=1"))
        assert server.wait(timeout=60) == 0
    finally:
        if server.poll() is None:
            server.kill()
        log.close()
    text = (tmp_path / "server.log").read_text()
    assert re.search(r"(?m)^\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3} info: server sd1 ready", text), text
    assert re.search(r"debug: server sd1: client [0-9a-f]{16} request \d+: plan linear -> ok in [0-9.]+ ms", text), text
    assert re.search(r"info: server sd1: in the last \d+ s served 1, failed 0, plan time p50 [0-9.]+ ms over 1 plan\(s\), 0 queued", text), text
