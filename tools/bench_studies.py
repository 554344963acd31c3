#!/usr/bin/env python3
"""Wall time of the `hassan` and `truck` studies as a user runs them (default Dask
LocalCluster, its start-up included), next to the C API's throughput measured in the same
session so both see the same load.

  hassan   the paper's full Monte Carlo: 11,200 runs and one nominal run per drawn frequency
           (280), 5 s each at 10 ms communication steps, five signals recorded
           (`--sobol-samples 0`: the Sobol runs are another 10,240, timed apart with --sobol);
  truck    the 13 x 3 x 5 map of J-turns;
  C API    `native-bench throughput --mode reset --workers 2` before, between and after.

Prints a Markdown table with the load average at each step and the CPU time of the study's
processes (this one and its Dask workers, from getrusage once the cluster is closed), and
writes JSON to --out. `--samples`/`--frequencies` run a smaller hassan (per parameter) when
the machine is too busy for the full one.
Usage: bench_studies.py [--fmu FMU] [--native-bench EXE] [--out FILE] [--sobol] [--samples N --frequencies M]"""
import argparse
import json
import os
import resource
import subprocess
import tempfile
import time


def native(exe, fmu, workers=2, seconds=3):
    out = subprocess.run([exe, "throughput", "--fmu", fmu, "--mode", "reset", "--seconds", str(seconds),
                          "--workers", str(workers)], capture_output=True, text=True, check=True).stdout
    kv = dict(line.split("=", 1) for line in out.splitlines() if "=" in line)
    return {"runs_per_s": float(kv["runs_per_s"]), "load": os.getloadavg()[0]}


def cpu_s():
    """CPU seconds of this process and of its finished children (the Dask workers)."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fmu", default="fmu/Chassis.fmu")
    p.add_argument("--native-bench", default="target/release/native-bench")
    p.add_argument("--out", default="target/bench/studies.json")
    p.add_argument("--sobol", action="store_true", help="also time the Sobol runs (10,240)")
    p.add_argument("--samples", type=int, default=40, help="hassan: parameter samples per parameter (default 40)")
    p.add_argument("--frequencies", type=int, default=40, help="hassan: frequencies per parameter (default 40)")
    a = p.parse_args()
    from chassis_toolkit.studies import hassan, truck

    fig = {"cpus": os.cpu_count()}
    fig["native_before"] = native(a.native_bench, a.fmu)
    with tempfile.TemporaryDirectory() as out:
        fig["load_hassan"] = os.getloadavg()[0]
        t0, c0 = time.perf_counter(), cpu_s()
        s = hassan.run(fmu=a.fmu, out=out, sobol_samples=0, progress=False, samples=a.samples,
                       frequencies=a.frequencies)
        fig["hassan"] = {"runs": s["runs"], "wall_s": time.perf_counter() - t0, "batch_s": s["wall_s"],
                         "cpu_s": cpu_s() - c0}
        fig["native_between"] = native(a.native_bench, a.fmu)
        fig["load_truck"] = os.getloadavg()[0]
        t0, c0 = time.perf_counter(), cpu_s()
        s = truck.run(fmu=a.fmu, out=out, progress=False)
        fig["truck"] = {"runs": s["runs"], "wall_s": time.perf_counter() - t0, "batch_s": s["wall_s"],
                        "cpu_s": cpu_s() - c0}
        if a.sobol:
            t0 = time.perf_counter()
            s = hassan.run(fmu=a.fmu, out=out, samples=2, frequencies=2, progress=False, figures=False)
            fig["sobol"] = {"runs": s["sobol_runs"], "wall_s": time.perf_counter() - t0}
    fig["native_after"] = native(a.native_bench, a.fmu)
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(fig, f, indent=2)
    nat = (fig["native_before"]["runs_per_s"] + fig["native_between"]["runs_per_s"] + fig["native_after"]["runs_per_s"]) / 3
    print("| study | runs | wall time | runs per s | C API (2 workers) runs per s, same session | C API / study | "
          "CPU time, all processes | CPU per run | load average |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    hassan_name = (f"hassan Monte Carlo ({7 * a.samples * a.frequencies:,} + nominal)")
    for key, name, load in (("hassan", hassan_name, "load_hassan"), ("truck", "truck map 13 x 3 x 5", "load_truck")):
        r = fig[key]
        rate = r["runs"] / r["wall_s"]
        print(f"| {name} | {r['runs']} | {r['wall_s']:.1f} s | {rate:.1f} | {nat:.1f} | {nat / rate:.2f} | "
              f"{r['cpu_s']:.1f} s | {1e3 * r['cpu_s'] / r['runs']:.1f} ms | {fig[load]:.1f} |")
    if "sobol" in fig:
        r = fig["sobol"]
        print(f"| hassan Sobol runs (10,240 + 64) | {r['runs']} | {r['wall_s']:.1f} s | {r['runs'] / r['wall_s']:.1f} | | | |")
    print(f"\nC API 2 workers: {fig['native_before']['runs_per_s']:.1f} / {fig['native_between']['runs_per_s']:.1f} / "
          f"{fig['native_after']['runs_per_s']:.1f} runs per s before / between / after (load "
          f"{fig['native_before']['load']:.1f} / {fig['native_between']['load']:.1f} / {fig['native_after']['load']:.1f}); "
          f"{fig['cpus']} CPUs.")


if __name__ == "__main__":
    main()
