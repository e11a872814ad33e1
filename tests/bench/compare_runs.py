#!/usr/bin/env python3
"""The ratio of two Google Benchmark runs, benchmark by benchmark: B's median over A's.

    compare_runs.py A.json B.json [A2.json B2.json ...]

Each file is the output of `bench_* --benchmark_repetitions=N --benchmark_format=json` (or
--benchmark_out=FILE). Pairs given as several rounds (A then B, interleaved in one sitting, as
the machine's drift asks) are pooled: each benchmark's ratio is reported as the median over the
rounds with its smallest and largest. CPU time is compared; counters (cycles, ratios) are shown
for B. The stored baselines in tests/bench/baseline/ are such runs of the commit before a
change, with the commit named in the file.
"""
import json
import statistics
import sys


def medians(path):
    with open(path) as f:
        data = json.load(f)
    times, counters = {}, {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        times.setdefault(name, []).append(b["cpu_time"])
        skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
                "iterations", "real_time", "cpu_time", "time_unit", "family_index",
                "per_family_instance_index", "aggregate_name", "aggregate_unit", "error_occurred",
                "error_message", "items_per_second", "label"}
        counters[name] = {k: v for k, v in b.items() if k not in skip}
    return {k: statistics.median(v) for k, v in times.items()}, counters


def main(args):
    if len(args) < 2 or len(args) % 2:
        sys.exit(__doc__)
    ratios, last_counters = {}, {}
    for a_path, b_path in zip(args[0::2], args[1::2]):
        a, _ = medians(a_path)
        b, counters = medians(b_path)
        for name in a:
            if name in b and a[name] > 0:
                ratios.setdefault(name, []).append(b[name] / a[name])
        last_counters.update(counters)
    width = max(len(n) for n in ratios)
    print(f"{'benchmark':<{width}}  B/A median  [min, max]  rounds  B's counters")
    for name, r in ratios.items():
        extra = ", ".join(f"{k} {v:.4g}" for k, v in last_counters.get(name, {}).items())
        print(f"{name:<{width}}  {statistics.median(r):10.3f}  [{min(r):.3f}, {max(r):.3f}]"
              f"  {len(r):6d}  {extra}")


if __name__ == "__main__":
    main(sys.argv[1:])
