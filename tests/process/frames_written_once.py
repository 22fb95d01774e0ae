#!/usr/bin/python3
"""Frames are written once (issue 36): a job of 301 frames runs on a server with the file store,
and the bytes the server process writes meanwhile (/proc/PID/io wchar: every write(2), the store's
files, its log and its answers alike) are set against the bytes its job folder holds at the end.
Written whole with each snapshot, results of a few hundred frames were written many times over.

Checks: written / stored below --ratio. Prints the figures.

Usage: frames_written_once.py DAMBREAK [--ratio 1.2]"""
import argparse
import json
import os
import tempfile
import time
import urllib.request

from local_server import serving

# 2,500 particles for 6 s, a frame every 0.02 s: 301 frames, several seconds of work.
JOB = {"preset": "ritter", "set": {"time.end": 6.0, "validation.times": [0.3, 0.6],
                                    "outputs.frames": {"every": 0.02, "fields": ["x", "y", "p"]}}}


def call(port, method, path, body=None):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", method=method,
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


def written(pid):
    with open(f"/proc/{pid}/io") as f:
        return int(next(line for line in f if line.startswith("wchar:")).split()[1])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dambreak")
    p.add_argument("--ratio", type=float, default=1.2)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        data = os.path.join(work, "data")
        with serving(a.dambreak, data) as (port, server):
            before = written(server.pid)
            start = time.monotonic()
            job = call(port, "POST", "/jobs", JOB)["jobID"]
            while call(port, "GET", "/jobs/" + job)["status"] not in ("successful", "failed", "dismissed"):
                time.sleep(0.5)
            seconds = time.monotonic() - start
            wrote = written(server.pid) - before
            assert call(port, "GET", "/jobs/" + job)["status"] == "successful"
            frames = len(call(port, "GET", f"/jobs/{job}/results/frames")["times"])
            stored = sum(os.path.getsize(os.path.join(d, f)) for d, _, files in os.walk(os.path.join(data, "jobs", job)) for f in files)
    ratio = wrote / stored
    print(f"frames: a job of {frames} frames ran {seconds:.1f} s; the server wrote {wrote / 1e6:.2f} MB, "
          f"its folder holds {stored / 1e6:.2f} MB at the end: x{ratio:.3f}")
    assert frames == 301, frames
    assert ratio < a.ratio, ratio


if __name__ == "__main__":
    main()
