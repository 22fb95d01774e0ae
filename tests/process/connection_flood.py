#!/usr/bin/python3
"""Idle and trickling connections lock nobody out (issue 36). From one address (127.0.0.1): 2,000
connections that send nothing and 200 that send a request a byte a second, each opened again a
second after the server closes it. Meanwhile another address (127.0.0.2) asks GET /health every
50 ms over a new connection, and a job runs that ran once before the flood.

Checks: every /health answered, 99 % of them within --health-ms and the slowest within five times
that (a shared machine may stall one; the lock-out this guards against lasted seconds);
connections past the per-client cap refused with a 429 problem; the server's threads and memory
bounded; the job's wall time beside its run before the flood, within --slowdown. Prints the
figures.

Usage: connection_flood.py DAMBREAK [--seconds 12] [--health-ms 100] [--slowdown 1.25]"""
import argparse
import http.client
import json
import os
import resource
import select
import socket
import sys
import tempfile
import threading
import time

from local_server import serving

IDLE, TRICKLING = 2000, 200
PER_CLIENT = 256  # the server's --max-connections-per-client here
TRICKLED = b"GET /health HTTP/1.1\r\nHost: flood\r\nUser-Agent: a-byte-a-second\r\n\r\n"
JOB = {"preset": "ritter", "set": {"resolution.dx": 0.01}}  # a few seconds of work


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def request(port, method, path, body=None, source="127.0.0.2"):
    """One request over a new connection from `source`; (status, body, seconds)."""
    start = time.monotonic()
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30, source_address=(source, 0))
    try:
        c.request(method, path, body=None if body is None else json.dumps(body),
                  headers={"Content-Type": "application/json"})
        r = c.getresponse()
        data = r.read()
        return r.status, data, time.monotonic() - start
    finally:
        c.close()


def run_job(port):
    status, body, _ = request(port, "POST", "/jobs", JOB)
    assert status == 201, body
    return json.loads(body)["jobID"]


def wait_job(port, job, timeout=300):
    until = time.monotonic() + timeout
    while time.monotonic() < until:
        doc = json.loads(request(port, "GET", "/jobs/" + job)[1])
        if doc["status"] in ("successful", "failed", "dismissed"):
            assert doc["status"] == "successful", doc
            return json.loads(request(port, "GET", f"/jobs/{job}/results/stats")[1])["wall_seconds"]
        time.sleep(0.1)
    raise SystemExit(f"job {job} did not end in {timeout} s")


def proc_status(pid):
    fields = {}
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            fields[key] = value.split()[0] if value.split() else ""
    return int(fields["Threads"]), int(fields["VmRSS"]) / 1024.0  # MiB


class Flood:
    """The hostile client: its sockets, each opened again a second after the server closes it."""

    def __init__(self, port):
        self.port = port
        self.poll = select.poll()
        self.sockets = {}  # fd -> [socket, trickling, bytes sent]
        self.reopen = []   # (when, trickling)
        self.opened = self.closed_by_server = 0
        self.statuses = {}  # first line of each answer the server gave before closing

    def open(self, trickling):
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        s.setblocking(False)
        s.connect_ex(("127.0.0.1", self.port))
        self.sockets[s.fileno()] = [s, trickling, 0]
        self.poll.register(s.fileno(), select.POLLIN | select.POLLHUP | select.POLLERR)
        self.opened += 1

    def start(self):
        for k in range(IDLE + TRICKLING):  # the trickling ones first, so that they find room under the cap
            self.open(k < TRICKLING)

    def step(self, now, send_bytes):
        for fd, _ in self.poll.poll(0):
            s, trickling, _ = self.sockets.pop(fd)
            self.poll.unregister(fd)
            try:
                data = s.recv(4096)
            except OSError:
                data = b""
            if data:
                line = data.split(b"\r\n", 1)[0].decode(errors="replace")
                self.statuses[line] = self.statuses.get(line, 0) + 1
            s.close()
            self.closed_by_server += 1
            self.reopen.append((now + 1.0, trickling))
        due = [r for r in self.reopen if r[0] <= now]
        self.reopen = [r for r in self.reopen if r[0] > now]
        for _, trickling in due:
            self.open(trickling)
        if send_bytes:
            for entry in self.sockets.values():
                s, trickling, sent = entry
                if trickling and sent < len(TRICKLED):
                    try:
                        entry[2] += s.send(TRICKLED[sent:sent + 1])
                    except OSError:
                        pass

    def close(self):
        for s, _, _ in self.sockets.values():
            s.close()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dambreak")
    p.add_argument("--seconds", type=float, default=12)
    p.add_argument("--health-ms", type=float, default=100)
    p.add_argument("--slowdown", type=float, default=1.25)
    a = p.parse_args()

    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    need = IDLE + TRICKLING + 256
    if hard != resource.RLIM_INFINITY and hard < need:
        print(f"skipped: {need} open files needed, the hard limit is {hard}")
        sys.exit(77)
    resource.setrlimit(resource.RLIMIT_NOFILE, (max(soft, need), hard))

    with tempfile.TemporaryDirectory() as work, \
            serving(a.dambreak, os.path.join(work, "data"), "--max-connections-per-client", str(PER_CLIENT),
                    env=dict(os.environ, OMP_NUM_THREADS="1")) as (port, server):  # the job on one core, this client on the other
        base = wait_job(port, run_job(port))
        threads_before, rss_before = proc_status(server.pid)
        latencies, failures, samples = [], [], []
        stop = threading.Event()

        def probe():
            while not stop.is_set():
                try:
                    status, body, seconds = request(port, "GET", "/health")
                    latencies.append(seconds)
                    if status != 200:
                        failures.append(f"{status} {body[:200]!r}")
                except OSError as e:
                    failures.append(repr(e))
                stop.wait(0.05)

        flood = Flood(port)
        try:
            flood.start()
            time.sleep(0.5)  # every connection accepted, the excess refused, before the job and the probe
            job = run_job(port)
            prober = threading.Thread(target=probe)
            prober.start()
            start = time.monotonic()
            last_byte = 0.0
            done = {}
            waiter = threading.Thread(target=lambda: done.setdefault("wall", wait_job(port, job)))
            waiter.start()
            while time.monotonic() - start < a.seconds or waiter.is_alive():
                now = time.monotonic()
                flood.step(now, now - last_byte >= 1.0)
                if now - last_byte >= 1.0:
                    last_byte = now
                    samples.append(proc_status(server.pid))
                time.sleep(0.02)
            stop.set()
            prober.join()
            waiter.join()
            _, metrics, _ = request(port, "GET", "/metrics")
        finally:
            stop.set()
            flood.close()

    latencies.sort()
    worst = latencies[-1] * 1e3
    p99 = latencies[int(0.99 * (len(latencies) - 1))] * 1e3
    threads = max(t for t, _ in samples)
    rss = max(m for _, m in samples)
    ratio = done["wall"] / base
    refused = sum(n for line, n in flood.statuses.items() if " 429 " in line + " ")
    timed_out = sum(n for line, n in flood.statuses.items() if " 408 " in line + " ")
    print(f"flood: {IDLE} idle + {TRICKLING} trickling connections from 127.0.0.1 for {time.monotonic() - start:.1f} s, "
          f"{flood.opened} opened, {flood.closed_by_server} closed by the server ({refused} with 429, {timed_out} with 408)")
    print(f"/health from 127.0.0.2: {len(latencies)} answered, median {latencies[len(latencies) // 2] * 1e3:.1f} ms, "
          f"p99 {p99:.1f} ms, slowest {worst:.1f} ms; {len(failures)} failed")
    print(f"server: threads {threads_before} before, at most {threads} during; RSS {rss_before:.1f} MiB before, at most {rss:.1f} MiB")
    print(f"job: {base:.3f} s before the flood, {done['wall']:.3f} s during it (x{ratio:.3f})")
    for line in metrics.decode().splitlines():
        if line.startswith("dambreak_http_connections"):
            print("  " + line)

    assert not failures, failures[:5]
    assert len(latencies) >= 10, len(latencies)
    assert p99 < a.health_ms, f"99th percentile of /health {p99:.1f} ms"
    assert worst < 5 * a.health_ms, f"slowest /health {worst:.1f} ms"
    assert refused > 0, flood.statuses
    assert threads <= threads_before + 8, (threads_before, threads)
    assert rss <= rss_before + 64, (rss_before, rss)
    assert ratio < a.slowdown, ratio


if __name__ == "__main__":
    main()
