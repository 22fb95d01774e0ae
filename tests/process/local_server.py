"""What the process tests share: a `dambreak serve` on a free loopback port, waited for until its
/health answers, and stopped (SIGTERM) at the end."""
import contextlib
import os
import socket
import subprocess
import time
import urllib.request


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def serving(dambreak, data_dir, *args, env=None, stdout=subprocess.DEVNULL):
    """Yields (port, process) once GET /health answers 200; the server's log goes to stdout."""
    port = free_port()
    server = subprocess.Popen([dambreak, "serve", "--port", str(port), "--data-dir", data_dir, *args],
                              stdout=stdout, stderr=subprocess.DEVNULL, env=env)
    try:
        for _ in range(200):
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/health", timeout=5) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            time.sleep(0.05)
        else:
            raise SystemExit("server did not come up")
        yield port, server
    finally:
        server.terminate()
        server.wait(timeout=30)
