#!/usr/bin/env python3
"""Runs every ImageNets benchmark and writes docs/performance.md from what they measured.

  tests/bench/perfpage.py run [--build build/ci] [--repetitions 3] [--min-time 0.5] [--pairs 10]
      Runs each benchmark executable of the build (Google Benchmark, JSON output) with
      repetitions, and the whole-process figures (a one-shot inet-run, the Designer's start-up)
      beside their baselines, interleaved A B A B. Writes every figure to docs/performance.json,
      then renders docs/performance.md from it.
  tests/bench/perfpage.py render
      Renders docs/performance.md from docs/performance.json and the page's template
      (tests/bench/performance.md.in), without measuring anything.
  tests/bench/perfpage.py check
      Fails if docs/performance.md is not what `render` writes (the test Docs.PerformancePage).
  tests/bench/perfpage.py compare OLD_BUILD NEW_BUILD [--exe inet_bench] [--filter REGEX]
      Runs one benchmark executable of two build folders alternately and prints each
      benchmark's median same-run ratio in both: what a change did to the figures.

Every figure of the page is the median over the repetitions (each repetition's own figure is
the ratio of the medians of its iterations, framework and baseline interleaved in one process);
the range over the repetitions follows in brackets. Nothing in the page is typed by hand.
"""

import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TEMPLATE = os.path.join(SOURCE, "tests", "bench", "performance.md.in")
PAGE = os.path.join(SOURCE, "docs", "performance.md")
DATA = os.path.join(SOURCE, "docs", "performance.json")
FRUITS = "/usr/share/doc/opencv-doc/examples/data/fruits.jpg"

# The benchmark executables, in the order they run; gui ones need a display (an Xvfb of our own).
# An executable whose iterations take long gets more time per repetition (a median of a few
# iterations is noise).
MIN_TIME_FACTOR = {"inet_bench_calib": 4}

BENCHMARKS = [
    ("inet_bench", False),
    ("inet_bench_calib", False),
    ("inet_bench_stereo", False),
    ("inet_bench_pointcloud", False),
    ("inet_robot_bench", False),
    ("inet_bag_bench", False),
    ("inet_remote_bench", False),
    ("inet_ros_bench", False),
    ("inet_bench_designer", True),
    ("inet_bench_view3d", True),
]


# ----------------------------------------------------------------------------------------------
# Measuring


def log(*a):
    print("perfpage:", *a, file=sys.stderr, flush=True)


class Xvfb:
    """A private X server for the GUI benchmarks and the Designer's start-up."""

    def __init__(self):
        self.proc = None
        self.display = None
        self.runtime = tempfile.mkdtemp(prefix="inet-perf-xdg-")
        os.chmod(self.runtime, 0o700)

    def __enter__(self):
        if not shutil.which("Xvfb"):
            return self
        r, w = os.pipe()
        self.proc = subprocess.Popen(
            ["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(w)
        with os.fdopen(r) as f:
            number = f.readline().strip()
        if number:
            self.display = ":" + number
        return self

    def __exit__(self, *exc):
        if self.proc:
            self.proc.terminate()
            self.proc.wait(timeout=10)
        shutil.rmtree(self.runtime, ignore_errors=True)

    def env(self, build):
        e = dict(os.environ)
        e.update(DISPLAY=self.display or "", QT_QPA_PLATFORM="xcb", XDG_RUNTIME_DIR=self.runtime,
                 INET_PLUGIN_PATH=os.path.join(build, "tests", "plugins"))
        return e


def run_benchmark(build, exe, env, repetitions, min_time):
    path = os.path.join(build, "bin", exe)
    if not os.path.exists(path):
        log(exe, "is not built: its rows say 'not measured'")
        return None
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        out = f.name
    cmd = [path, f"--benchmark_repetitions={repetitions}", f"--benchmark_min_time={min_time}",
           f"--benchmark_out={out}", "--benchmark_out_format=json"]
    log("running", " ".join(cmd[0:1] + cmd[1:3]))
    t0 = time.time()
    p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        log(exe, "failed:", p.stderr[-2000:])
        return None
    with open(out) as f:
        raw = json.load(f)
    os.unlink(out)
    log(exe, "took %.0f s" % (time.time() - t0))
    runs = {}
    for b in raw["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name = b["run_name"]
        r = runs.setdefault(name, {"time_unit": b["time_unit"], "reps": {}})
        values = dict(real_time=b["real_time"], cpu_time=b["cpu_time"])
        for k, v in b.items():
            if isinstance(v, (int, float)) and k not in (
                    "family_index", "per_family_instance_index", "repetitions", "repetition_index",
                    "threads", "iterations", "real_time", "cpu_time"):
                values[k] = v
        for k, v in values.items():
            r["reps"].setdefault(k, []).append(v)
    return {"context": {k: raw["context"].get(k) for k in ("date", "num_cpus", "mhz_per_cpu", "library_build_type")},
            "runs": runs}


def time_process(cmd, env):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=120)
    t = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError("%s failed (exit %d): %s" % (" ".join(cmd), p.returncode, p.stderr[-1000:]))
    return t


def libraries_loaded(cmd, env):
    """How many shared objects the dynamic loader initialises for the program (LD_DEBUG=libs)."""
    e = dict(env, LD_DEBUG="libs")
    p = subprocess.run(cmd, env=e, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=120)
    return len(set(re.findall(r"calling init: (\S+)", p.stderr)))


def interleaved(a, b, env, pairs):
    """Times the commands a and b alternately, A B then B A, and returns both lists of seconds."""
    ta, tb = [], []
    time_process(a, env)  # warm the page cache for both
    time_process(b, env)
    for i in range(pairs):
        if i % 2 == 0:
            ta.append(time_process(a, env))
            tb.append(time_process(b, env))
        else:
            tb.append(time_process(b, env))
            ta.append(time_process(a, env))
    return ta, tb


def measure_processes(build, xvfb, pairs):
    out = {}
    env = dict(os.environ, INET_PLUGIN_PATH="")
    run = os.path.join(build, "bin", "inet-run")
    base = os.path.join(build, "bin", "inet_oneshot_baseline")
    tmp = tempfile.mkdtemp(prefix="inet-perf-")
    try:
        if os.path.exists(run) and os.path.exists(base) and os.path.exists(FRUITS):
            a = [run, os.path.join(SOURCE, "nets", "gray-threshold.inet"), "--quiet",
                 "--save", "threshold.image=" + os.path.join(tmp, "net.pgm")]
            b = [base, FRUITS, os.path.join(tmp, "hand.pgm"), "128"]
            log("timing a one-shot inet-run against the hand-written program, %d pairs" % pairs)
            ta, tb = interleaved(a, b, env, pairs)
            with open(os.path.join(tmp, "net.pgm"), "rb") as f1, open(os.path.join(tmp, "hand.pgm"), "rb") as f2:
                same = f1.read() == f2.read()
            out["oneshot"] = {"framework_s": ta, "baseline_s": tb, "same_output": same,
                              "framework_libraries": libraries_loaded(a, env),
                              "baseline_libraries": libraries_loaded(b, env)}
            # A cold plug-in cache (a plug-in new or changed since the last start): every plug-in
            # described by a process of its own, against loaded in this process, alternately.
            log("timing a one-shot inet-run with a cold plug-in cache, scanned and in-process, %d pairs" % pairs)
            scanned, inproc = [], []
            for i in range(pairs):
                for mode in (("scan", "off") if i % 2 == 0 else ("off", "scan")):
                    cold = dict(env, INET_PLUGIN_CACHE=os.path.join(tmp, "cold-%d-%s.json" % (i, mode)))
                    if mode == "off":
                        cold["INET_PLUGIN_SCANNER"] = "off"
                    (scanned if mode == "scan" else inproc).append(time_process(a, cold))
            out["oneshot_cold"] = {"framework_s": scanned, "baseline_s": inproc}
        designer = os.path.join(build, "bin", "imagenet-designer")
        floor = os.path.join(build, "bin", "inet_start_baseline")
        if xvfb.display and os.path.exists(designer) and os.path.exists(floor):
            genv = xvfb.env(build)
            genv["INET_PLUGIN_PATH"] = ""
            genv["HOME"] = tmp  # no settings, recent files or autosaves of the user's
            a = [designer, os.path.join(SOURCE, "nets", "gray-threshold.inet"), "--quit"]
            b = [floor]
            log("timing the Designer's start-up against an empty Qt window, %d pairs" % pairs)
            ta, tb = interleaved(a, b, genv, pairs)
            out["designer_start"] = {"framework_s": ta, "baseline_s": tb,
                                     "framework_libraries": libraries_loaded(a, genv),
                                     "baseline_libraries": libraries_loaded(b, genv)}
        gui = os.path.join(build, "bin", "inet_designer_gui_tests")
        if xvfb.display and os.path.exists(gui):
            genv = xvfb.env(build)
            genv["XDG_CONFIG_HOME"] = tmp
            gaps, runs, cores = [], [], []
            log("measuring the event loop's largest gap while a heavy net runs, 3 times")
            for _ in range(3):
                p = subprocess.run([gui, "guiStaysResponsiveDuringHeavyRun"], env=genv, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, timeout=300)
                m = re.search(r"heavy run (\d+) ms, ([\d.]+) cores busy.*largest gap of the event loop ([\d.]+) ms", p.stdout)
                if m:
                    runs.append(float(m.group(1)))
                    cores.append(float(m.group(2)))
                    gaps.append(float(m.group(3)))
            if gaps:
                out["heavy_run_gap"] = {"gap_ms": gaps, "run_ms": runs, "cores_busy": cores}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out


def cmake_cache(build):
    cache = {}
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(r"([A-Za-z_0-9]+):[A-Z]+=(.*)", line.strip())
                if m:
                    cache[m.group(1)] = m.group(2)
    except OSError:
        pass
    return cache


def first_line(cmd):
    try:
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        return ""


def package_version(name):
    return first_line(["dpkg-query", "-W", "-f=${Version}\n", name])


def read_text(path):
    """The text of a small system file, "" when it cannot be read."""
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return ""


def machine(build):
    cpu = next((l.split(":", 1)[1].strip() for l in read_text("/proc/cpuinfo").splitlines()
                if l.startswith("model name")), "")
    mem = re.match(r"MemTotal:\s+(\d+)", read_text("/proc/meminfo"))
    mem = int(mem.group(1)) // 1024 // 1024 if mem else 0
    clock = read_text("/sys/devices/system/clocksource/clocksource0/current_clocksource").strip()
    debian = read_text("/etc/debian_version").strip()
    cache = cmake_cache(build)
    commit = first_line(["git", "-C", SOURCE, "rev-parse", "--short", "HEAD"])
    return {
        "date": datetime.date.today().isoformat(),
        "cpu": cpu, "cores": os.cpu_count(), "memory_gib": mem, "clocksource": clock,
        "debian": debian, "kernel": platform.release(),
        "compiler": first_line([cache.get("CMAKE_CXX_COMPILER", "c++"), "--version"]),
        "build_type": cache.get("CMAKE_BUILD_TYPE", ""),
        "opencv": package_version("libopencv-dev"), "tbb": package_version("libtbb-dev"),
        "qt": package_version("qt6-base-dev"), "pcl": package_version("libpcl-dev"),
        "load_before": os.getloadavg()[0], "commit": commit,
    }


def measure(args):
    build = os.path.abspath(args.build)
    data = {"machine": machine(build), "settings": {"repetitions": args.repetitions, "min_time": args.min_time,
                                                     "pairs": args.pairs}, "benchmarks": {}, "processes": {}}
    t0 = time.time()
    with Xvfb() as xvfb:
        for exe, gui in BENCHMARKS:
            if args.only and exe not in args.only:
                continue
            if gui and not xvfb.display:
                log(exe, "needs Xvfb, which is not installed: not measured")
                continue
            env = xvfb.env(build) if gui else dict(os.environ, INET_PLUGIN_PATH=os.path.join(build, "tests", "plugins"))
            r = run_benchmark(build, exe, env, args.repetitions, args.min_time * MIN_TIME_FACTOR.get(exe, 1))
            if r:
                data["benchmarks"][exe] = r
        if not args.only or "processes" in args.only:
            data["processes"] = measure_processes(build, xvfb, args.pairs)
    data["machine"]["load_after"] = os.getloadavg()[0]
    data["machine"]["minutes"] = round((time.time() - t0) / 60, 1)
    if args.only and os.path.exists(DATA):  # keep what this run did not measure
        with open(DATA) as f:
            old = json.load(f)
        old["benchmarks"].update(data["benchmarks"])
        if data["processes"]:
            old["processes"] = data["processes"]
        old["machine"], old["settings"] = data["machine"], data["settings"]
        data = old
    with open(DATA, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
        f.write("\n")
    log("wrote", os.path.relpath(DATA, SOURCE))


# ----------------------------------------------------------------------------------------------
# Rendering


class Missing(Exception):
    pass


class Figures:
    """Looks figures up in the data; a figure that was not measured renders as 'not measured'."""

    def __init__(self, data):
        self.data = data
        self.targets = []  # (what, figure, target, holds) for the summary

    def reps(self, exe, bench, counter):
        try:
            return self.data["benchmarks"][exe]["runs"][bench]["reps"][counter]
        except KeyError:
            raise Missing()

    def median(self, exe, bench, counter):
        return statistics.median(self.reps(exe, bench, counter))

    def derived(self, exe, bench, f):
        """f applied to each repetition's counters; the median and range of the results."""
        try:
            reps = self.data["benchmarks"][exe]["runs"][bench]["reps"]
        except KeyError:
            raise Missing()
        n = len(reps["real_time"])
        values = [f({k: v[i] for k, v in reps.items()}) for i in range(n)]
        return values


def fmt_num(v, digits=3):
    """A figure with `digits` significant digits, thousands separated."""
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 10 ** digits:
        return "{:,.0f}".format(v)
    decimals = max(0, digits - 1 - int(math.floor(math.log10(a))))
    return "{:,.{}f}".format(v, decimals)


def fmt_time_us(us):
    if us >= 1e6:
        return fmt_num(us / 1e6) + " s"
    if us >= 1e3:
        return fmt_num(us / 1e3) + " ms"
    return fmt_num(us) + " µs"


def fmt_ratio(values, digits=3):
    m = statistics.median(values)
    text = fmt_num(m, digits)
    if len(values) > 1:
        text += " ({}–{})".format(fmt_num(min(values), digits), fmt_num(max(values), digits))
    return text


class Renderer:
    def __init__(self, data):
        self.f = Figures(data)
        self.data = data
        self.summary = []

    # A cell from a benchmark: fn(figures) -> text; Missing -> 'not measured'
    def cell(self, fn):
        try:
            return fn()
        except Missing:
            return "not measured"

    def target(self, what, values, op, limit, fmt=fmt_num):
        """The 'holds' cell of a row with a target, and a line of the summary."""
        if values is None:
            self.summary.append((what, "not measured", "%s %s" % (op, fmt(limit)), "not measured"))
            return "not measured"
        m = statistics.median(values)
        holds = m <= limit if op == "≤" else m >= limit
        word = "yes" if holds else "**no**"
        shown = fmt_ratio(values) if fmt is fmt_num else fmt(m) + (
            " ({}–{})".format(fmt_num(min(values)), fmt_num(max(values))) if len(values) > 1 else "")
        self.summary.append((what, shown, "%s %s" % (op, fmt(limit)), word))
        return word

    def values(self, exe, bench, counter):
        try:
            return self.f.reps(exe, bench, counter)
        except Missing:
            return None

    def speedups(self, exe, bench):
        """Baseline over framework per repetition, from the medians of the iterations."""
        try:
            return self.f.derived(exe, bench, lambda r: r["baseline_median_us"] / r["framework_median_us"])
        except Missing:
            return None

    @staticmethod
    def table(header, rows):
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for r in rows:
            lines.append("| " + " | ".join(r) + " |")
        return "\n".join(lines)

    def ratio_cell(self, values):
        return fmt_ratio(values) if values else "not measured"

    def us_cell(self, exe, bench, counter):
        return self.cell(lambda: fmt_time_us(self.f.median(exe, bench, counter)))

    def ms_cell(self, exe, bench, counter):
        """A counter in milliseconds (as the Designer's and the scaling benchmarks report)."""
        return self.cell(lambda: fmt_time_us(1000 * self.f.median(exe, bench, counter)))

    def num_cell(self, exe, bench, counter, digits=3):
        return self.cell(lambda: fmt_num(self.f.median(exe, bench, counter), digits))

    # --- the tables ------------------------------------------------------------------------------

    def t_scheduler(self):
        rows = []
        targets = {("Chain10000", 1, 1): 1.1, ("FanOut10000", 2, 1): 1.1}
        for shape, label in (("Chain10000", "10,000 blocks in a chain"), ("FanOut10000", "1 → 10,000 → 1 fan-out")):
            for timing in (0, 1):
                for threads in (1, 2):
                    b = "BM_%s/threads:%d/timing:%d/manual_time" % (shape, threads, timing)
                    ratios = self.values("inet_bench", b, "ratio_median")
                    limit = targets.get((shape, threads, timing), 1.5)
                    rows.append([label, str(threads), "on" if timing else "off",
                                 self.num_cell("inet_bench", b, "framework_ns_per_item"),
                                 self.num_cell("inet_bench", b, "baseline_ns_per_item"),
                                 self.ratio_cell(ratios), "≤ %s" % fmt_num(limit),
                                 self.target("%s, %d thread%s, timing %s" % (label, threads, "s" if threads > 1 else "",
                                                                            "on" if timing else "off"),
                                             ratios, "≤", limit)])
        return self.table(["Net", "Threads", "Timing", "LogicNet ns/block", "oneTBB ns/node", "Ratio", "Target", "Holds"], rows)

    def t_feedback(self):
        rows = []
        b = "BM_FeedbackIteration/manual_time"
        v = self.values("inet_bench", b, "per_iteration_us")
        rows.append(["`BM_FeedbackIteration`: a loop of three blocks, 10,000 iterations per pass",
                     self.cell(lambda: fmt_num(self.f.median("inet_bench", b, "per_iteration_us")) + " µs per iteration"),
                     "≤ 2 µs", self.target("a feedback iteration (µs)", v, "≤", 2.0)])
        b = "BM_Fig6EntropySweep/manual_time"
        v = self.values("inet_bench", b, "ratio_median")
        rows.append(["`BM_Fig6EntropySweep`: the Fig. 6 net (256 passes of threshold and Kapur's criterion) against the same calls in a loop",
                     "ratio " + self.ratio_cell(v), "≤ 1.05", self.target("Fig. 6 entropy sweep", v, "≤", 1.05)])
        for up in (0, 10, 1000):
            b = "BM_FeedbackOverheadWithUpstream/upstream:%d/iterations:1000/manual_time" % up
            v = self.values("inet_bench", b, "per_iteration_us")
            rows.append(["`BM_FeedbackOverheadWithUpstream`: a two-block loop below %s upstream blocks" % fmt_num(up),
                         self.cell(lambda: fmt_num(self.f.median("inet_bench", b, "per_iteration_us")) + " µs per iteration"),
                         "≤ 2 µs", self.target("feedback iteration below %d upstream blocks (µs)" % up, v, "≤", 2.0)])
        return self.table(["Benchmark", "Measured", "Target", "Holds"], rows)

    def t_table4(self):
        rows = []
        for b, label in (("BM_Table4InMemory/manual_time", "1080p colour image in memory: `cvtColor`, `threshold`"),
                         ("BM_Table4FromDisk/manual_time", "1080p JPEG from disk: `imread`, `cvtColor`, `threshold`")):
            v = self.values("inet_bench", b, "ratio_median")
            rows.append([label, self.us_cell("inet_bench", b, "framework_median_us"),
                         self.us_cell("inet_bench", b, "baseline_median_us"), self.ratio_cell(v), "≤ 1.02",
                         self.target("Table 4, " + label.split(":")[0], v, "≤", 1.02)])
        for threads, limit in ((2, 1.05), (1, None)):
            b = "BM_GStreamerTable4Latency/threads:%d/manual_time" % threads
            v = self.values("inet_bench", b, "ratio_median")
            label = "VGA frames from a GStreamer pipeline (`IO/GStreamerSource`), %d thread%s" % (
                threads, "s" if threads > 1 else "")
            rows.append([label, self.us_cell("inet_bench", b, "framework_median_us"),
                         self.us_cell("inet_bench", b, "baseline_median_us"), self.ratio_cell(v),
                         ("≤ %s" % fmt_num(limit)) if limit else "",
                         self.target("Table 4 on GStreamer frames, %d threads" % threads, v, "≤", limit) if limit else ""])
        return self.table(["Benchmark", "LogicNet", "By hand", "Ratio", "Target", "Holds"], rows)

    def t_passthrough(self):
        b = "BM_Passthrough100/manual_time"
        same = self.cell(lambda: "yes" if min(self.f.reps("inet_bench", b, "same_pointer")) == 1 else "**no**")
        return self.table(["Benchmark", "LogicNet ns/block", "`cv::Mat` header copy ns", "Same pixels at the end"],
                          [["a 1080p image through 100 pass-through blocks", self.num_cell("inet_bench", b, "framework_ns_per_item"),
                            self.num_cell("inet_bench", b, "baseline_ns_per_item"), same]])

    def t_branches(self):
        rows = []
        b = "BM_TwoBranchesByHand/manual_time"
        s = self.speedups("inet_bench", b)
        rows.append(["1, by hand: the two branches at once (`tbb::parallel_invoke`) against one after the other",
                     self.us_cell("inet_bench", b, "baseline_median_us"), self.us_cell("inet_bench", b, "framework_median_us"),
                     self.ratio_cell(s), "", ""])
        for arg, label, limit in ((0, "1 (`cv::setNumThreads(1)`)", 1.9), (1, "default (oneTBB, all cores)", None)):
            b = "BM_TwoBranches/opencv_threads:%d/manual_time" % arg
            s = self.speedups("inet_bench", b)
            rows.append([label, self.us_cell("inet_bench", b, "baseline_median_us"),
                         self.us_cell("inet_bench", b, "framework_median_us"), self.ratio_cell(s),
                         ("≥ %s" % fmt_num(limit)) if limit else "",
                         self.target("two branches, speed-up on 2 threads", s, "≥", limit) if limit else ""])
        return self.table(["OpenCV threads inside the calls", "1 executor thread", "2 executor threads", "Speed-up", "Target", "Holds"], rows)

    def t_scaling(self):
        rows = []
        for exe, fam, label in (("inet_bench_calib", "BM_DetectScaling", "the 13 detections of `calibrate-camera-fig7.inet`"),
                                ("inet_bench_calib", "BM_CalibrateScaling", "the whole calibration net"),
                                ("inet_bench", "BM_TwoBranchesScaling", "the two-branch net (OpenCV single-threaded)")):
            runs = self.data.get("benchmarks", {}).get(exe, {}).get("runs", {})
            names = sorted((n for n in runs if n.startswith(fam + "/")), key=lambda n: int(re.search(r"threads:(\d+)", n).group(1)))
            if not names:
                rows.append([label, "not measured", "", "", "", "", "", ""])
                continue
            for n in names:
                t = re.search(r"threads:(\d+)", n).group(1)
                rows.append([label if n == names[0] else "", t,
                             self.ratio_cell(self.speedups(exe, n)) if t != "1" else "1 (reference)",
                             self.ms_cell(exe, n, "work_ms"), self.ms_cell(exe, n, "span_ms"),
                             self.num_cell(exe, n, "bound_2"), self.num_cell(exe, n, "bound_4"), self.num_cell(exe, n, "bound_8")])
        return self.table(["Net", "Threads", "Speed-up measured", "Work", "Span", "Bound on 2", "on 4", "on 8"], rows)

    BLOCKS = [
        ("ConvertColor", "Color/ConvertColor", "`cvtColor` BGR→gray"),
        ("GaussianBlur", "Filter/GaussianBlur", "`GaussianBlur` 5x5, colour"),
        ("MedianBlur", "Filter/MedianBlur", "`medianBlur` 5, colour"),
        ("BoxFilter", "Filter/BoxFilter", "`boxFilter` 5x5, colour"),
        ("Threshold", "Segmentation/Threshold", "`threshold` 97, gray"),
        ("Canny", "Edges/Canny", "`Canny` 100/200, gray"),
        ("Erode", "Morphology/Erode", "`erode` 3x3 rect, gray"),
        ("Open", "Morphology/Open", "`morphologyEx` open 5x5, gray"),
        ("Resize", "Geometry/Resize", "`resize` 0.5, linear, colour"),
        ("EqualizeHist", "Color/EqualizeHist", "`equalizeHist`, gray"),
        ("CLAHE", "Color/CLAHE", "`CLAHE` clip 2, 8x8, gray"),
        ("AbsDiff", "Arithmetic/AbsDiff", "`absdiff`, colour"),
        ("WhiteBalance", "Photo/WhiteBalance", "`xphoto::GrayworldWB`, colour"),
        ("EdgePreservingFilter", "Photo/EdgePreservingFilter", "`edgePreservingFilter` recursive, colour, 640x360"),
        ("Stylization", "Photo/Stylization", "`stylization`, colour, 640x360"),
        ("Denoise", "Photo/Denoise", "`fastNlMeansDenoising` h 3, gray, 640x360"),
        ("OilPainting", "Photo/OilPainting", "`xphoto::oilPainting` 10, colour, 640x360"),
        ("GuidedFilter", "Filter/GuidedFilter", "`ximgproc::guidedFilter` r 8, colour, 640x360"),
        ("DomainTransform", "Filter/DomainTransform", "`ximgproc::dtFilter` NC, colour, 640x360"),
        ("RollingGuidance", "Filter/RollingGuidance", "`ximgproc::rollingGuidanceFilter`, colour, 640x360"),
        ("FastGlobalSmoother", "Filter/FastGlobalSmoother", "`ximgproc::fastGlobalSmootherFilter`, colour, 640x360"),
        ("JointBilateral", "Filter/JointBilateral", "`ximgproc::jointBilateralFilter`, colour, 640x360"),
        ("NiblackThreshold", "Segmentation/NiblackThreshold", "`ximgproc::niBlackThreshold` Sauvola 31, gray"),
        ("PHash", "Hash/PHash", "`img_hash::PHash`, colour"),
    ]

    def t_blocks(self):
        rows = []
        for key, block, call in self.BLOCKS:
            b = "BM_Block/%s/manual_time" % key
            v = self.values("inet_bench", b, "ratio_median")
            rows.append([block, call, self.us_cell("inet_bench", b, "baseline_median_us"),
                         self.us_cell("inet_bench", b, "framework_median_us"), self.ratio_cell(v), "≤ 1.05",
                         self.target(block + " against its OpenCV call", v, "≤", 1.05)])
        return self.table(["Block", "OpenCV call", "By hand", "LogicNet", "Ratio", "Target", "Holds"], rows)

    def t_robotvision(self):
        rows = []

        def row(exe, b, label, short, target=None, speedup=False):
            v = self.speedups(exe, b) if speedup else self.values(exe, b, "ratio_median")
            figure = ("speed-up " if speedup else "") + self.ratio_cell(v)
            if target:
                op, limit = target
                t, holds = "%s %s" % (op, fmt_num(limit)), self.target(short, v, op, limit)
            else:
                t, holds = "", ""
            rows.append(["`%s`: %s" % (exe, label), self.us_cell(exe, b, "framework_median_us"),
                         self.us_cell(exe, b, "baseline_median_us"), figure, t, holds])

        row("inet_bench_calib", "BM_DetectNetVsSerialLoop/manual_time",
            "the 13 detections (LoadImage + FindChessboard) of `calibrate-camera-fig7.inet` against the same calls in a serial loop", "calibration detections, speed-up over a serial loop",
            ("≥", 1.8), speedup=True)
        row("inet_bench_calib", "BM_DetectNetTwoThreadsVsOne/manual_time", "the detections on all cores against one thread", None, speedup=True)
        row("inet_bench_calib", "BM_DetectTbbFlowGraphVsSerialLoop/manual_time",
            "a hand-written oneTBB flow graph of the detections against the serial loop", None, speedup=True)
        row("inet_bench_calib", "BM_DetectNetVsTbbFlowGraph/manual_time", "the detections against the oneTBB flow graph", None)
        row("inet_bench_calib", "BM_CalibrateNetVsTbbFlowGraph/manual_time",
            "the whole calibration net (detections, then `cv::calibrateCamera`) against the oneTBB flow graph", "calibration net against a oneTBB flow graph", ("≤", 1.03))
        row("inet_bench_calib", "BM_CalibrateNetVsSerialLoop/manual_time", "the whole calibration net against the serial loop", None, speedup=True)
        row("inet_bench_calib", "BM_CalibrateForEachVsThirteenBlocks/manual_time",
            "`calibrate-camera.inet` (a folder, one `Net/ForEach` over the files) against the Fig. 7 net of 13 block pairs",
            "calibration with Net/ForEach against 13 block pairs", ("≤", 1.05))
        row("inet_bench_calib", "BM_CalibrateForEachVsTbbParallelFor/manual_time",
            "the same against the files detected by hand in a oneTBB `parallel_for`, then calibrated",
            "calibration with Net/ForEach against a oneTBB parallel_for", ("≤", 1.05))
        row("inet_bench_stereo", "StereoNet/memory/manual_time", "`stereo-pointcloud.inet` at VGA, images from memory", "stereo net, images from memory", ("≤", 1.03))
        row("inet_bench_stereo", "StereoNet/files/manual_time", "the same with JPEG decoding in the net", "stereo net with JPEG decoding", ("≤", 1.03))
        row("inet_bench_pointcloud", "BM_TableObjects/manual_time", "`table-objects.inet` from the depth image on", None)
        row("inet_bench_pointcloud", "BM_VoxelGrid/manual_time", "`PointCloud/VoxelGrid` alone", None)
        row("inet_robot_bench", "BM_ForwardKinematics/manual_time", "forward kinematics, one pass of a net for 15 links", None)
        row("inet_robot_bench", "BM_InverseKinematics/manual_time",
            "inverse kinematics, one pass of a net moving a simulated arm to a new pose (`Robot/MoveToPose`), against KDL's solver called by hand", None)
        row("inet_robot_bench", "BM_SceneToWorld/manual_time", "forward kinematics and a point cloud moved to the world frame", None)
        row("inet_bag_bench", "BM_ReplayVga/manual_time",
            "replay of a 300-frame VGA bag (`IO/Replay`, as fast as possible, pass by pass) against rosbag's View read by hand",
            "bag replay throughput", ("≤", 1.05))
        return self.table(["Benchmark", "LogicNet", "By hand", "Ratio", "Target", "Holds"], rows)

    def t_remote(self):
        rows = []
        r = "inet_remote_bench"
        ms_fmt = lambda x: fmt_num(x) + " ms"
        for b, label in (("BM_VgaStreamRaw/manual_time", "30 passes of a VGA stream as fast as the engine goes, each frame sent raw"),
                         ("BM_VgaStreamJpeg/manual_time", "the same, frames sent as JPEG (quality 90)"),
                         ("BM_VgaStreamRawUnix/manual_time", "the same, raw, over a Unix socket (a client on the same machine)"),
                         ("BM_VgaStreamAt30Hz/manual_time", "10 passes at a camera's 30 frames a second, frames sent raw")):
            rows.append(["`%s`: %s" % (r, label), self.us_cell(r, b, "framework_median_us"),
                         self.us_cell(r, b, "baseline_median_us"), self.ratio_cell(self.values(r, b, "ratio_median")),
                         self.num_cell(r, b, "delivered"), self.ms_cell(r, b, "latency_ms"), "", ""])
        b = "BM_EditToValue/manual_time"
        v = self.values(r, b, "framework_median_us")
        edit = [x / 1000 for x in v] if v else None
        rows.append(["`%s`: a parameter set by the client until it has the value of a pass that used it (engine running continuously)" % r,
                     self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"), "", "", "",
                     "≤ 50 ms", self.target("a remote parameter edit until its result is back", edit, "≤", 50, fmt=ms_fmt)])
        return self.table(["Benchmark", "Remote", "Local", "Ratio", "Frames delivered", "Added latency", "Target", "Holds"], rows)

    def t_ros(self):
        rows = []
        r = "inet_ros_bench"
        for b, label in (("BM_RosHop/vga/manual_time", "a 640x480 frame to the Table 4 net running as a node (`inet-ros`) and its mask back"),
                         ("BM_RosHop/1080p/manual_time", "the same with a 1920x1080 frame")):
            rows.append(["`%s`: %s" % (r, label), self.us_cell(r, b, "framework_median_us"),
                         self.us_cell(r, b, "baseline_median_us"), self.ratio_cell(self.values(r, b, "ratio_median")),
                         self.ms_cell(r, b, "hop_ms"), ""])
        for b, label in (("BM_InProcessHop/vga/manual_time", "two nets in the benchmark's process joined by a topic, on one thread (the first publishes a 640x480 frame, the second subscribes and thresholds it) against one net with the same blocks"),
                         ("BM_InProcessHop/1080p/manual_time", "the same with a 1920x1080 frame")):
            rows.append(["`%s`: %s" % (r, label), self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"),
                         self.ratio_cell(self.values(r, b, "ratio_median")), "", ""])
        for b, label, target in (("BM_NodeletHop/vga/manual_time", "the Table 4 net as a nodelet (`imagenets/NetNodelet`) loaded into the benchmark's process as a manager loads it: a 640x480 frame in and its mask out, two hops between threads; the ratio in brackets is what one hop adds to the net", None),
                                 ("BM_NodeletHop/1080p/manual_time", "the same with a 1920x1080 frame", 1.05)):
            v = self.values(r, b, "ratio_median")
            one = self.values(r, b, "one_hop_ratio")
            cell = self.ratio_cell(v) + " (one hop: %s)" % self.ratio_cell(one)
            if target:
                cell += " (target for one hop ≤ 1.05: %s)" % self.target("a nodelet hop at 1080p, against the net in one process", one, "≤", target)
            rows.append(["`%s`: %s" % (r, label), self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"),
                         cell, self.us_cell(r, b, "hop_us"), ""])
        b = "BM_TwoNodeChain/iterations:3/manual_time"
        rows.append(["`%s`: 100 frames of `vtest.avi` through a camera node and the Table 4 node into the benchmark, per frame" % r,
                     self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"),
                     self.ratio_cell(self.values(r, b, "ratio_median")), "",
                     "%s against %s" % (self.num_cell(r, b, "chain_frames_per_s"), self.num_cell(r, b, "local_frames_per_s"))])
        return self.table(["Benchmark", "Through ROS", "One process", "Ratio", "One hop adds", "Frames/s"], rows)

    def t_isolated(self):
        rows = []
        r = "inet_remote_bench"
        d = "inet_bench_designer"
        ms_fmt = lambda x: fmt_num(x) + " ms"
        b = "BM_IsolatedTable4ToViewer/iterations:200/manual_time"
        rows.append(["`%s`: the Table 4 net (`gray-threshold.inet`) computed whole and its result shown in the viewer, in a Designer that runs it in an engine process against one that runs it itself" % d,
                     self.us_cell(d, b, "framework_median_us"), self.us_cell(d, b, "baseline_median_us"),
                     self.ratio_cell(self.values(d, b, "ratio_median")), "≤ 1.1",
                     self.target("the Table 4 net with its result shown, in an engine process against in the Designer's", self.values(d, b, "ratio_median"), "≤", 1.1)])
        b = "BM_Table4Isolated/manual_time"
        rows.append(["`%s`: the same net computed whole, its image at hand, in an engine process against a `Session` called on the benchmark's own thread (no Designer on either side)" % r,
                     self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"),
                     self.ratio_cell(self.values(r, b, "ratio_median")), "", ""])
        b = "BM_ThresholdEditIsolated/manual_time"
        rows.append(["`%s`: the threshold edited alone (the other blocks reused), the same way" % r,
                     self.us_cell(r, b, "framework_median_us"), self.us_cell(r, b, "baseline_median_us"),
                     self.ratio_cell(self.values(r, b, "ratio_median")), "", ""])
        b = "BM_CrashToReady/iterations:10/manual_time"
        rows.append(["`%s`: a block segfaults the engine process: until the exit is told and a new engine serves with the net" % r,
                     self.ms_cell(r, b, "restart_ms"), "", "", "≤ 1 s",
                     self.target("a crash detected and the engine ready again", self.values(r, b, "restart_ms"), "≤", 1000, fmt=ms_fmt)])
        return self.table(["Benchmark", "Engine process", "This process", "Ratio", "Target", "Holds"], rows)

    def t_designer(self):
        rows = []
        v3 = "inet_bench_view3d"
        for b, label in (("BM_Frame/1000000/2/manual_time", "a frame of the 3D view with 1,000,000 points (2 px), llvmpipe, 1280x800"),
                         ("BM_FrameMoving/1000000/manual_time", "the same while the view moves (fewer points drawn)"),
                         ("BM_Upload/1000000/manual_time", "a new cloud of 1,000,000 points: conversion and upload")):
            rows.append(["`%s`: %s" % (v3, label), self.us_cell(v3, b, "framework_median_us"),
                         self.us_cell(v3, b, "baseline_median_us"), self.ratio_cell(self.values(v3, b, "ratio_median")), "", ""])
        d = "inet_bench_designer"
        ms_fmt = lambda x: fmt_num(x) + " ms"

        def ms(b, c):
            return self.ms_cell(d, b, c)

        def add(label, b, counter, baseline, limit, short):
            ratio = self.ratio_cell(self.values(d, b, "ratio")) if baseline else ""
            base = ms(b, baseline) if baseline else ""
            t = holds = ""
            if limit:
                t = "≤ " + (fmt_time_us(1000 * limit))
                holds = self.target(short, self.values(d, b, counter), "≤", limit, fmt=ms_fmt)
            rows.append([label, ms(b, counter), base, ratio, t, holds])

        add("`%s`: open a generated net of 500 blocks and about 600 links" % d, "BM_OpenNet", "open_ms", None, 2000,
            "the Designer opens a net of 500 blocks")
        add("redraw of the canvas with all 500 blocks in view (boxes only below 40 % zoom)", "BM_Redraw/25", "redraw_ms",
            "handdrawn_ms", 16, "a redraw of 500 blocks")
        add("redraw at 100 % zoom (every port and name)", "BM_Redraw/100", "redraw_ms", "handdrawn_ms", 16,
            "a redraw at 100 % zoom")
        add("pan step at 50 % zoom", "BM_PanStep/1", "pan_ms", "handdrawn_ms", 16, "a pan step at 50 % zoom")
        add("one parameter edited in a net of 500 blocks, against redrawing everything", "BM_EditOneParam", "edit_ms",
            "redraw_all_ms", None, None)
        b = "BM_RemoteEditToViewer/iterations:40/manual_time"
        v = self.values(d, b, "framework_median_us")
        rows.append(["a parameter edited in the Designer attached to an engine over loopback and the net run (F5), until the viewer shows the new result, against the same in a Designer that runs the net itself",
                     self.us_cell(d, b, "framework_median_us"), self.us_cell(d, b, "baseline_median_us"),
                     self.ratio_cell(self.values(d, b, "ratio_median")), "≤ 50 ms",
                     self.target("a remote parameter edit until the Designer's viewer shows it", [x / 1000 for x in v] if v else None, "≤", 50, fmt=ms_fmt)])
        g = self.data.get("processes", {}).get("heavy_run_gap")
        label = "largest gap of the Designer's event loop while a net keeps the cores busy"
        if g:
            holds = self.target("the Designer's largest event-loop gap during a heavy run ", g["gap_ms"], "≤", 50, fmt=ms_fmt)
            rows.append([label + " (%s s, %s cores busy)" % (fmt_num(statistics.median(g["run_ms"]) / 1000),
                                                             fmt_num(statistics.median(g["cores_busy"]))),
                         fmt_ratio(g["gap_ms"]) + " ms", "", "", "≤ 50 ms", holds])
        else:
            self.target("the Designer's largest event-loop gap during a heavy run ", None, "≤", 50, fmt=ms_fmt)
            rows.append([label, "not measured", "", "", "≤ 50 ms", "not measured"])
        return self.table(["Benchmark", "Designer", "By hand", "Ratio", "Target", "Holds"], rows)

    def t_processes(self):
        p = self.data.get("processes", {})
        rows = []
        for key, label, base, limit in (
                ("oneshot", "`inet-run nets/gray-threshold.inet --save threshold.image=out.pgm`, whole process",
                 "`inet_oneshot_baseline`: `imread`, `cvtColor`, `threshold`, `imwrite`", 1.3),
                ("designer_start", "`imagenet-designer nets/gray-threshold.inet --quit` under Xvfb, until it exits",
                 "`inet_start_baseline`: an empty Qt main window, shown, then quit", None)):
            r = p.get(key)
            if not r:
                rows.append([label, "not measured", base, "not measured", "", "", ""])
                if limit:
                    self.target("one-shot inet-run against the hand-written program", None, "≤", limit)
                else:
                    self.target("Designer start-up", None, "≤", 0.8, fmt=lambda x: fmt_num(x) + " s")
                continue
            a, b = statistics.median(r["framework_s"]), statistics.median(r["baseline_s"])
            libs = "%d / %d" % (r["framework_libraries"], r["baseline_libraries"])
            if limit:
                ratios = [x / y for x, y in zip(r["framework_s"], r["baseline_s"])]
                holds = self.target("one-shot inet-run against the hand-written program", ratios, "≤", limit)
                rows.append([label, fmt_num(a) + " s", base, fmt_num(b) + " s", libs, fmt_ratio(ratios) + " (target ≤ 1.3)", holds])
            else:
                holds = self.target("Designer start-up", r["framework_s"], "≤", 0.8, fmt=lambda x: fmt_num(x) + " s")
                rows.append([label, fmt_num(a) + " s (target ≤ 0.8 s)", base, fmt_num(b) + " s", libs,
                             fmt_ratio([x / y for x, y in zip(r["framework_s"], r["baseline_s"])]), holds])
        c = p.get("oneshot_cold")
        label = "the same with a cold plug-in cache (the first start after plug-ins were added or changed): each plug-in described by a process of its own"
        if c:
            a, b = statistics.median(c["framework_s"]), statistics.median(c["baseline_s"])
            rows.insert(1, [label, fmt_num(a) + " s", "each loaded in the process instead (`INET_PLUGIN_SCANNER=off`)",
                            fmt_num(b) + " s", "", fmt_ratio([x / y for x, y in zip(c["framework_s"], c["baseline_s"])]), ""])
        else:
            rows.insert(1, [label, "not measured", "", "", "", "", ""])
        if p.get("oneshot") and not p["oneshot"].get("same_output"):
            rows.append(["**the two programs wrote different images**", "", "", "", "", "", ""])
        return self.table(["Program", "Time (median)", "Baseline", "Baseline time", "Libraries loaded", "Ratio", "Holds"], rows)

    def t_summary(self):
        return self.table(["What", "Measured", "Target", "Holds"], [list(s) for s in self.summary])

    def machine_text(self):
        m = self.data.get("machine", {})
        s = self.data.get("settings", {})
        return ("**Machine**: {cores} cores, {cpu} (clock source `{clocksource}`), {memory_gib} GiB, Debian {debian}, "
                "Linux {kernel}, {compiler}, OpenCV {opencv}, oneTBB {tbb}, Qt {qt}, PCL {pcl}. Build: `{build_type}`. "
                "Measured on {date} from commit `{commit}` in {minutes} minutes, load average {lb:.2f} before and {la:.2f} after; "
                "{rep} repetitions of each benchmark (`--benchmark_min_time={mt}`), {pairs} interleaved pairs of each "
                "whole-process figure.").format(
                    rep=s.get("repetitions"), mt=s.get("min_time"), pairs=s.get("pairs"),
                    lb=m.get("load_before", 0), la=m.get("load_after", 0), **{k: m.get(k, "?") for k in (
                        "cores", "cpu", "clocksource", "memory_gib", "debian", "kernel", "compiler", "opencv", "tbb",
                        "qt", "pcl", "build_type", "date", "commit", "minutes")})

    def render(self, template):
        # The summary collects the targets of every table, so the tables render first.
        tables = {}
        for name in re.findall(r"\{\{table (\w+)\}\}", template):
            if name != "summary":
                tables[name] = getattr(self, "t_" + name)()
        tables["summary"] = self.t_summary()
        out = re.sub(r"\{\{table (\w+)\}\}", lambda m: tables[m.group(1)], template)
        out = out.replace("{{machine}}", self.machine_text())
        left = re.findall(r"\{\{[^}]*\}\}", out)
        if left:
            raise SystemExit("perfpage: unknown placeholders in the template: " + ", ".join(left))
        return out


def compare(args):
    """Runs the executable of two builds alternately (old, new, new, old, ...), each round one
    repetition, and prints each benchmark's median same-run ratio in both and the change."""
    per = {"old": {}, "new": {}}
    env = dict(os.environ)
    for i in range(args.rounds):
        for which in (("old", "new") if i % 2 == 0 else ("new", "old")):
            build = os.path.abspath(args.old_build if which == "old" else args.new_build)
            env["INET_PLUGIN_PATH"] = os.path.join(build, "tests", "plugins")
            exe = os.path.join(build, "bin", args.exe)
            with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
                out = f.name
            subprocess.run([exe, "--benchmark_filter=" + args.filter, "--benchmark_min_time=%g" % args.min_time,
                            "--benchmark_out=" + out, "--benchmark_out_format=json"], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            with open(out) as f:
                for b in json.load(f)["benchmarks"]:
                    if "ratio_median" in b:
                        per[which].setdefault(b["run_name"], []).append(b["ratio_median"])
            os.unlink(out)
    print("| benchmark | old ratio | new ratio | change |")
    print("|---|---|---|---|")
    for name in per["old"]:
        if name not in per["new"]:
            continue
        o, n = statistics.median(per["old"][name]), statistics.median(per["new"][name])
        print("| %s | %s | %s | %+.1f %% |" % (name, fmt_ratio(per["old"][name]), fmt_ratio(per["new"][name]), 100 * (n / o - 1)))
    return 0


def render_page():
    with open(TEMPLATE) as f:
        template = f.read()
    try:
        with open(DATA) as f:
            data = json.load(f)
    except OSError:
        data = {}
    return Renderer(data).render(template)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run", help="measure, then render")
    r.add_argument("--build", default=os.path.join(SOURCE, "build", "ci"))
    r.add_argument("--repetitions", type=int, default=3)
    r.add_argument("--min-time", type=float, default=0.5)
    r.add_argument("--pairs", type=int, default=10)
    r.add_argument("--only", nargs="*", help="only these executables (and 'processes'); the rest of the data is kept")
    c = sub.add_parser("compare", help="an executable of two builds, alternately: ratio medians side by side")
    c.add_argument("old_build")
    c.add_argument("new_build")
    c.add_argument("--exe", default="inet_bench")
    c.add_argument("--filter", default=".")
    c.add_argument("--rounds", type=int, default=3)
    c.add_argument("--min-time", type=float, default=0.5)
    sub.add_parser("render", help="render the page from docs/performance.json")
    sub.add_parser("check", help="fail if the page is not what render writes")
    args = ap.parse_args()
    if args.what == "compare":
        return compare(args)
    if args.what == "run":
        measure(args)
    page = render_page()
    if args.what == "check":
        with open(PAGE) as f:
            current = f.read()
        if current != page:
            import difflib
            sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), page.splitlines(True),
                                                       "docs/performance.md", "rendered"))
            print("perfpage: docs/performance.md is not what tests/bench/perfpage.py render writes "
                  "from docs/performance.json: run it (or `run` to measure again)", file=sys.stderr)
            return 1
        print("perfpage: docs/performance.md is the rendering of docs/performance.json")
        return 0
    with open(PAGE, "w") as f:
        f.write(page)
    log("wrote", os.path.relpath(PAGE, SOURCE))
    return 0


if __name__ == "__main__":
    sys.exit(main())
