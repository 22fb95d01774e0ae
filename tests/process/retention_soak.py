#!/usr/bin/python3
"""Retention under load (issue 36): a server with --retain-bytes runs 1,000 small jobs from four
clients. Meanwhile the files under its data folder are summed every 100 ms (an independent
measure: the server's own accounting is not read). At the end its JSON log tells every job's
states in order: a job may be deleted only after it ended.

Checks: once the jobs first fill the limit, the folder stays within --within of it; no job was
deleted before it ended; every job ended successfully. Prints the figures.

Usage: retention_soak.py DAMBREAK [--jobs 1000] [--limit-bytes 1e6] [--within 0.10]"""
import argparse
import json
import os
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

from local_server import serving

JOB = {"preset": "martin-moyce", "set": {"time.end": 0.01}}
TERMINAL = {"successful", "failed", "dismissed"}


def call(port, method, path, body=None):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", method=method,
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, json.loads(r.read() or b"null")
    except urllib.error.HTTPError as e:
        return e.code, None


def folder_bytes(root):
    total = 0
    for folder, _, files in os.walk(root):
        for f in files:
            try:
                total += os.path.getsize(os.path.join(folder, f))
            except OSError:  # deleted meanwhile
                pass
    return total


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dambreak")
    p.add_argument("--jobs", type=int, default=1000)
    p.add_argument("--limit-bytes", type=float, default=1e6)
    p.add_argument("--within", type=float, default=0.10)
    a = p.parse_args()

    with tempfile.TemporaryDirectory() as work:
        data = os.path.join(work, "data")
        log_path = os.path.join(work, "server.log")
        sizes, outcomes, errors = [], [], []
        with open(log_path, "w") as log, \
                serving(a.dambreak, data, "--workers", "2", "--retain-bytes", str(int(a.limit_bytes)), "--log-format", "json",
                        stdout=log) as (port, _):
            left = [a.jobs]
            lock = threading.Lock()
            done = threading.Event()

            def client():
                while True:
                    with lock:
                        if left[0] == 0:
                            return
                        left[0] -= 1
                    status, doc = call(port, "POST", "/jobs", JOB)
                    if status != 201:
                        errors.append(f"POST {status}")
                        continue
                    job = doc["jobID"]
                    while True:
                        status, doc = call(port, "GET", "/jobs/" + job)
                        if status == 404:  # ended and already expired: the log says which
                            outcomes.append((job, "gone"))
                            break
                        if doc["status"] in TERMINAL:
                            outcomes.append((job, doc["status"]))
                            break
                        time.sleep(0.02)

            def measure():
                while not done.is_set():
                    sizes.append(folder_bytes(os.path.join(data, "jobs")))
                    done.wait(0.1)

            meter = threading.Thread(target=measure)
            meter.start()
            start = time.monotonic()
            clients = [threading.Thread(target=client) for _ in range(4)]
            for t in clients:
                t.start()
            for t in clients:
                t.join()
            seconds = time.monotonic() - start
            time.sleep(1.0)  # a last sweep
            done.set()
            meter.join()
            final = folder_bytes(os.path.join(data, "jobs"))
        with open(log_path) as f:
            events = [json.loads(line) for line in f]

    states = {}
    for e in events:
        if e.get("event") == "job":
            states.setdefault(e["job"], []).append(e["status"])
    early = {j: s for j, s in states.items() if "deleted" in s and not TERMINAL & set(s[:s.index("deleted")])}
    deleted = sum("deleted" in s for s in states.values())
    ended_ok = sum("successful" in s for s in states.values())
    filled = next((k for k, b in enumerate(sizes) if b >= a.limit_bytes), None)
    worst = max(sizes[filled:]) if filled is not None else max(sizes)
    print(f"retention soak: {a.jobs} jobs in {seconds:.1f} s from 4 clients, {ended_ok} successful, {deleted} deleted by retention")
    print(f"jobs folder: limit {a.limit_bytes / 1e6:.2f} MB; {len(sizes)} samples; filled after {filled} samples; "
          f"at most {worst / 1e6:.3f} MB after ({worst / a.limit_bytes:.3f} of the limit); {final / 1e6:.3f} MB at the end")
    assert not errors, errors[:5]
    assert not early, list(early.items())[:5]
    assert ended_ok == a.jobs, (ended_ok, a.jobs)
    assert filled is not None, "the jobs never filled the limit: raise --jobs or lower --limit-bytes"
    assert deleted > 0
    assert worst <= (1 + a.within) * a.limit_bytes, worst
    assert final <= a.limit_bytes, final


if __name__ == "__main__":
    main()
