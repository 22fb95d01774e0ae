#!/usr/bin/python3
"""`dambreak serve --log-format json`: every line its log writes is one JSON object, and the
events a log collector looks for carry their fields: each request (method, path, status, bytes,
client, ms), each change of a job's state (job, status; at the end steps, simulated time and
seconds), every line naming the server.

Usage: json_logs.py DAMBREAK"""
import json
import os
import sys
import tempfile
import time
import urllib.request

from local_server import serving


def call(port, method, path, body=None):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", method=method,
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return r.status, json.loads(r.read())


def main():
    dambreak = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        log_path = os.path.join(work, "server.log")
        with open(log_path, "w") as log:
            with serving(dambreak, os.path.join(work, "data"), "--log-format", "json", "--server-name", "logs-test", stdout=log) as (port, _):
                status, doc = call(port, "POST", "/jobs", {"preset": "martin-moyce", "set": {"time.end": 0.05}})
                assert status == 201, doc
                job = doc["jobID"]
                for _ in range(600):
                    if call(port, "GET", "/jobs/" + job)[1]["status"] == "successful":
                        break
                    time.sleep(0.05)
                else:
                    raise SystemExit("the job did not finish")
        with open(log_path) as f:
            lines = f.read().splitlines()

    events = [json.loads(line) for line in lines]  # each line one object, or this fails
    assert events, "no log lines"
    for e in events:
        assert e["server"] == "logs-test" and e["logger"] == "dambreak" and e["level"] and e["time"].endswith("Z"), e
        assert isinstance(e["message"], str), e
    posts = [e for e in events if e.get("event") == "request" and e["method"] == "POST" and e["path"] == "/jobs"]
    assert len(posts) == 1 and posts[0]["status"] == 201 and posts[0]["ms"] >= 0 and posts[0]["client"] == "127.0.0.1", posts
    states = [e["status"] for e in events if e.get("event") == "job" and e["job"] == job]
    assert states == ["accepted", "running", "successful"], states
    end = [e for e in events if e.get("event") == "job" and e["status"] == "successful"][0]
    assert end["steps"] > 0 and end["simulated_time"] > 0.04 and end["seconds"] > 0, end
    print(f"json logs: {len(events)} lines parsed; {len(posts)} POST /jobs event, job states {states}, run {end['seconds']:.3f} s")


if __name__ == "__main__":
    main()
