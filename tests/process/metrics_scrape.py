#!/usr/bin/python3
"""GET /metrics read by an independent parser (Debian's python3-prometheus-client): it is behind
the token like every route but /health, it parses as the Prometheus text format, and its counts
move as a job runs and requests are answered.

Usage: metrics_scrape.py DAMBREAK"""
import json
import os
import sys
import tempfile
import time
import urllib.error
import urllib.request

from prometheus_client.parser import text_string_to_metric_families

from local_server import serving

TOKEN = "metrics-test-token-0123456789abcdef"


def request(port, method, path, body=None, token=TOKEN):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", method=method,
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"})
    if token:
        req.add_header("Authorization", "Bearer " + token)
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, r.headers.get("Content-Type", ""), r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("Content-Type", ""), e.read().decode()


def scrape(port):
    status, content_type, text = request(port, "GET", "/metrics")
    assert status == 200, (status, text)
    assert content_type.startswith("text/plain; version=0.0.4"), content_type
    samples = {}
    families = {}
    for family in text_string_to_metric_families(text):
        families[family.name] = family.type
        for s in family.samples:
            samples[(s.name, tuple(sorted(s.labels.items())))] = s.value
    return families, samples


def value(samples, name, **labels):
    return samples.get((name, tuple(sorted(labels.items()))), 0.0)


def main():
    dambreak = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        tokens = os.path.join(work, "tokens")
        with open(tokens, "w") as f:
            f.write(TOKEN + "\n")
        with serving(dambreak, os.path.join(work, "data"), "--token-file", tokens) as (port, _):
            assert request(port, "GET", "/metrics", token=None)[0] == 401, "metrics without a token"
            families, before = scrape(port)
            assert families["dambreak_jobs"] == "gauge" and families["dambreak_http_requests"] == "counter", families
            assert families["dambreak_job_run_seconds"] == "histogram", families
            build = [v for (n, _), v in before.items() if n == "dambreak_build_info"]
            assert build == [1.0], build
            assert value(before, "dambreak_jobs", status="successful") == 0
            assert value(before, "dambreak_job_run_seconds_count") == 0
            assert value(before, "dambreak_http_requests_total", method="GET", route="/metrics", status="401") == 1

            status, _, body = request(port, "POST", "/jobs", {"preset": "martin-moyce", "set": {"time.end": 0.05}})
            assert status == 201, body
            job = json.loads(body)["jobID"]
            assert request(port, "POST", "/jobs", {"preset": "martin-moyce", "set": {"resolution.dx": -1}})[0] == 422
            for _ in range(600):
                if json.loads(request(port, "GET", "/jobs/" + job)[2])["status"] == "successful":
                    break
                time.sleep(0.05)
            else:
                raise SystemExit("the job did not finish")

            _, after = scrape(port)
            assert value(after, "dambreak_jobs", status="successful") == 1, after
            assert value(after, "dambreak_jobs", status="accepted") == 0 and value(after, "dambreak_queue_length") == 0
            assert value(after, "dambreak_workers") >= 1
            assert value(after, "dambreak_http_requests_total", method="POST", route="/jobs", status="201") == 1
            assert value(after, "dambreak_http_requests_total", method="POST", route="/jobs", status="422") == 1
            assert value(after, "dambreak_http_requests_total", method="GET", route="/jobs/{id}", status="200") >= 1
            assert value(after, "dambreak_http_requests_total", method="GET", route="/metrics", status="200") == 1
            assert value(after, "dambreak_job_run_seconds_count") == 1 and value(after, "dambreak_job_run_seconds_sum") > 0
            assert value(after, "dambreak_job_particle_steps_per_second_count") == 1
            for histogram in ("dambreak_job_run_seconds", "dambreak_job_particle_steps_per_second"):
                buckets = sorted((float(dict(labels)["le"]), v) for (n, labels), v in after.items() if n == histogram + "_bucket")
                counts = [v for _, v in buckets]
                assert counts == sorted(counts) and buckets[-1] == (float("inf"), 1.0), (histogram, buckets)
            assert value(after, "dambreak_store_errors_total") == 0
            print(f"metrics: {len(after)} samples parsed; one job and {int(sum(v for (n, _), v in after.items() if n == 'dambreak_http_requests_total'))} requests counted")


if __name__ == "__main__":
    main()
