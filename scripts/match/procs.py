"""Processes of a game: each started in its own session, stopped by process group.

Every process a game starts also carries SS2D_MATCH_TOKEN=<token> in its environment, so a
final sweep can find by pid any descendant that left the group (a script that calls setsid or
daemonizes) and stop it too. Nothing here looks processes up by name.
"""

import os
import signal
import socket
import subprocess
import time
from typing import Dict, Iterable, List, Optional

TOKEN_VAR = "SS2D_MATCH_TOKEN"


class Proc:
    """One process started in a new session (its pid is its process group id)."""

    def __init__(self, name: str, argv: List[str], cwd: str, env: Dict[str, str],
                 out_path: str) -> None:
        self.name = name
        self.argv = argv
        self.out_path = out_path
        self._out = open(out_path, "ab", buffering=0)
        try:
            self.popen = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                          stdout=self._out, stderr=subprocess.STDOUT,
                                          start_new_session=True)
        except OSError:
            self._out.close()
            raise
        self.pid = self.popen.pid
        self.start_time = time.monotonic()

    def poll(self) -> Optional[int]:
        return self.popen.poll()

    @property
    def returncode(self) -> Optional[int]:
        return self.popen.returncode

    def group_alive(self) -> bool:
        try:
            os.killpg(self.pid, 0)
            return True
        except ProcessLookupError:
            return False
        except PermissionError:
            return True

    def signal_group(self, sig: int) -> None:
        try:
            os.killpg(self.pid, sig)
        except (ProcessLookupError, PermissionError):
            pass

    def stop(self, first: int = signal.SIGTERM, grace: float = 3.0) -> None:
        """Sends `first` to the group, then SIGKILL to whatever is left after `grace` seconds."""
        self.poll()
        if self.group_alive():
            self.signal_group(first)
            deadline = time.monotonic() + grace
            while time.monotonic() < deadline:
                self.poll()
                if not self.group_alive():
                    break
                time.sleep(0.05)
            if self.group_alive():
                self.signal_group(signal.SIGKILL)
        try:
            self.popen.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
        self.close()

    def close(self) -> None:
        if not self._out.closed:
            self._out.close()


def pids_with_token(token: str, prefix: bool = False) -> List[int]:
    """Pids of live processes whose environment has SS2D_MATCH_TOKEN=token (or token*)."""
    found = []
    want = ("%s=%s" % (TOKEN_VAR, token)).encode()
    me = os.getpid()
    try:
        entries = os.listdir("/proc")
    except OSError:
        return found
    for e in entries:
        if not e.isdigit() or int(e) == me:
            continue
        try:
            with open("/proc/%s/environ" % e, "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        for item in env:
            if item == want or (prefix and item.startswith(want)):
                found.append(int(e))
                break
    return found


def sweep(token: str, prefix: bool = False, grace: float = 2.0) -> List[int]:
    """Stops every process carrying the token: SIGTERM, then SIGKILL. Returns the pids hit."""
    pids = pids_with_token(token, prefix)
    for p in pids:
        try:
            os.kill(p, signal.SIGTERM)
        except (ProcessLookupError, PermissionError):
            pass
    deadline = time.monotonic() + grace
    left = pids
    while left and time.monotonic() < deadline:
        time.sleep(0.1)
        left = [p for p in left if pid_alive(p)]
    for p in left:
        try:
            os.kill(p, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    return pids


def pid_alive(pid: int) -> bool:
    try:
        with open("/proc/%d/stat" % pid) as f:
            # A zombie is dead for our purpose: it only waits for its parent to reap it.
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


def udp_ports_free(ports: Iterable[int], host: str = "") -> bool:
    """True when every UDP port can be bound now (the server binds them on all addresses)."""
    socks = []
    try:
        for p in ports:
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            socks.append(s)
            try:
                s.bind((host, p))
            except OSError:
                return False
        return True
    finally:
        for s in socks:
            s.close()
