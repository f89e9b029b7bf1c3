"""Throughput of scripts/sweep with 1 and then 2 local workers on the same fixed cases.

Run it as scripts/sweep-bench [--cases N] [--stop S] [--discard S] [--repeat R]. The cases: LP speeds from
2000 rev/min in 150 rev/min steps (12 by default), eta = -1.7, the default clearance 1e-4 m,
2 s simulated with 1 s discarded, the sweep's defaults. For each worker count a fresh
LocalCluster is started and warmed up (every worker runs one 0.05 s case, so imports and the
first FMU load are not timed); then the clock runs from submitting the cases to the last row
written to a scratch table, exactly as scripts/sweep runs them. Reports cases/s, the ratio of
the two, the mean wall time of one case inside its worker, and the load average before each
run (the machine may be shared: other processes compete for the cores). "One case" is the
mean over the cases of the time inside the worker, wall and CPU (the worker thread's CPU time);
"cores used" is the CPU seconds of all cases over the sweep's wall time: 1 and 2 at best, less
when other processes take the cores. The two runs must give identical summaries, which is
checked. Timing numbers only: nothing here is a test.
"""
import argparse
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep  # noqa: E402


def run(cases, workers, fmu, scratch):
    client = sweep.make_client(workers)
    try:
        client.wait_for_workers(workers)
        warm = dict(cases[0], stop_s=0.05, discard_s=0.0)
        client.run(sweep.run_case, warm, fmu)
        load = os.getloadavg()[0]
        path = os.path.join(scratch, f"bench{workers}.csv")
        table = sweep.Table(path)
        t0 = time.perf_counter()
        rows = sweep.execute(client, cases, table, fmu, label=f"{workers} worker(s) ")
        wall = time.perf_counter() - t0
        table.close()
    finally:
        sweep.close_client(client)
    bad = [r for r in rows if r["status"] != "ok"]
    if bad:
        raise SystemExit(f"sweep-bench: a case failed: {bad[0]}")
    cpu = sum(r["cpu_s"] for r in rows)
    return {"wall": wall, "rate": len(cases) / wall, "load": load,
            "case_s": sum(r["wall_s"] for r in rows) / len(rows), "cpu_s": cpu / len(rows),
            "cores": cpu / wall, "rows": {sweep.key(r): r for r in rows}}


def main():
    ap = argparse.ArgumentParser(prog="scripts/sweep-bench",
                                 description=__doc__.strip().splitlines()[0])
    ap.add_argument("--cases", type=int, default=12)
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--discard", type=float, default=1.0)
    ap.add_argument("--fmu", default=sweep.common.FMU)
    ap.add_argument("--repeat", type=int, default=1,
                    help="run the pair (1 worker, 2 workers) this many times, one after another")
    a = ap.parse_args()
    cases = sweep.grid([2000.0 + 150.0 * i for i in range(a.cases)], [-1.7], [1e-4], a.stop,
                       a.discard)
    print(f"{len(cases)} cases, {a.stop:g} s simulated each; {os.cpu_count()} cores; "
          f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("| run | workers | wall (s) | cases/s | one case: wall (s) | one case: CPU (s) "
          "| cores used | load average (1 min) before |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    ratios, same = [], True
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(1, a.repeat + 1):
            res = {n: run(cases, n, a.fmu, scratch) for n in (1, 2)}
            same &= all(sweep.fmt(res[1]["rows"][k][c]) == sweep.fmt(res[2]["rows"][k][c])
                        for k in res[1]["rows"] for c in sweep.SUMMARY)
            for n, r in res.items():
                print(f"| {i} | {n} | {r['wall']:.2f} | {r['rate']:.3f} | {r['case_s']:.3f} "
                      f"| {r['cpu_s']:.3f} | {r['cores']:.2f} | {r['load']:.2f} |", flush=True)
            ratios.append(res[2]["rate"] / res[1]["rate"])
    print(f"throughput ratio 2/1 workers: {', '.join(f'{x:.2f}' for x in ratios)}; "
          f"summaries identical with 1 and 2 workers: {same}")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
