"""Shared helpers: the checkout, the tat-sumo command line built from it, and the SUMO
processes this test process started."""

import os
import subprocess

import pytest

import tat_sumo

ROOT = tat_sumo.project_root()


def sumo_children(pid=None):
    """Live (not zombie) `sumo` processes whose parent is `pid` (default: this one)."""
    pid = os.getpid() if pid is None else pid
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        # pid (comm) state ppid ...: comm may hold spaces, so split after its ')'.
        comm = stat[stat.index("(") + 1:stat.rindex(")")]
        state, ppid = stat[stat.rindex(")") + 2:].split()[:2]
        if comm == "sumo" and int(ppid) == pid and state != "Z":
            found.append(int(entry))
    return found


def pid_alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


@pytest.fixture(scope="session")
def cli():
    """The `tat-sumo` binary built from this checkout (scripts/test.sh names it in
    TAT_SUMO_BIN after `cargo test` built it)."""
    candidates = [os.environ.get("TAT_SUMO_BIN")]
    target = os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")
    candidates += [os.path.join(target, "debug", "tat-sumo"), os.path.join(target, "release", "tat-sumo")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    pytest.fail("no tat-sumo binary: build one (cargo build) or set TAT_SUMO_BIN; "
                f"looked at {[c for c in candidates if c]}")


def run_cli(cli, *args):
    out = subprocess.run([cli, *args], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    return out


def first_routes(src, n, dst):
    """A route file holding the first `n` routes of `src`."""
    import xml.etree.ElementTree as ET

    tree = ET.parse(os.path.join(ROOT, src))
    root = tree.getroot()
    for r in root.findall("route")[n:]:
        root.remove(r)
    tree.write(dst)
    return str(dst)
