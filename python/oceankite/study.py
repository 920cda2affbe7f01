"""``python -m oceankite.study FILE --out DIR --scheduler local:N | tcp://HOST:PORT``

The runs of a study file on a dask.distributed cluster, writing what
``kitesim study FILE --out DIR`` writes (the protocol between the two;
the layout of DIR is in kitesim/README.md, "Studies"):

0. the client holds DIR/study.lock (flock) for the whole study and tells
   the kitesim it starts so (``KITESIM_STUDY_LOCK``): a second study on
   the same DIR, here or by ``kitesim study``, stops with an error;

1. ``kitesim study FILE --out DIR --plan`` checks and expands the study
   and writes DIR/study.json: every run's ``kitesim run`` arguments and
   the files it reads;
2. each run whose DIR/runs/<run_id>/summary.json is missing, unreadable
   or "interrupted" is submitted to the cluster: a worker writes the
   run's files (which travel with the tasks: no shared file system) into
   a fresh temporary directory, runs ``kitesim run`` there (with
   ``--no-results`` unless ``--keep-results``) and returns its
   summary.json and log.txt (and results.csv with ``--keep-results``);
   a constant-flow run waits for its turbulent partner and flies at the
   mean flow it measured;
3. the client writes each run's files into DIR/runs/<run_id>/ as results
   come back, summary.json last and through a temporary name, so that a
   summary.json that exists is a finished run (resume: the same command
   runs only what is missing);
4. ``kitesim study FILE --out DIR`` then finds every run done and writes
   runs.csv, ratios.csv and the figures, the same code as the local path.

A worker lost mid-run (killed, its machine gone) is Dask's to handle:
the scheduler gives its tasks to another worker; a task whose kitesim
did not finish (a signal) raises, and Dask retries it (``--retries``).
Each run's result is written once, by the client.
"""

import argparse
import hashlib
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

from ._paths import kitesim_env, kitesim_path

#: A run's summary.json whose status says it has to run again.
RERUN = "interrupted"


def summary(out, run_id):
    """The run's summary.json if it is there and readable, else None."""
    try:
        v = json.loads((out / "runs" / run_id / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    return v if isinstance(v, dict) and isinstance(v.get("status"), str) else None


def is_done(out, run_id):
    s = summary(out, run_id)
    return s is not None and s["status"] != RERUN


def write_atomic(path, data):
    """Write through a temporary name, so that a file that exists is
    complete."""
    tmp = path.with_name(path.name + ".partial")
    with open(tmp, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    os.replace(tmp, path)


def failure(message):
    """The summary.json of a run that could not run (kitesim's
    run::record_failure)."""
    return json.dumps({"message": message, "status": "failed"})


def constant_from(needs, partner, label):
    """(the --set argument, None) for a run that flies at its partner's
    measured value, or (None, the failure summary) if the partner did not
    complete."""
    st = partner.get("status")
    x = partner.get(needs["from"])
    if st == "completed" and isinstance(x, (int, float)) and not isinstance(x, bool) and x == x \
            and abs(x) != float("inf"):
        # repr: the shortest text that reads back as the same double.
        return f"{needs['set']}={float(x)!r}", None
    return None, failure(f"its partner {needs['run_id']} ({label}) did not complete "
                         f"(status {st!r}), so it has no {needs['from']}")


def _die_with_parent():
    """In the kitesim child: end with the worker that started it (a
    killed worker leaves no run behind)."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:
        pass


def file_bytes(data):
    """A file's bytes, as a task: Dask keeps the task, so that a worker
    lost with the result makes the scheduler compute it again elsewhere
    (scattered data would be lost with it)."""
    return data


class RunFailed(RuntimeError):
    """kitesim did not finish a run (a signal, a crash): Dask retries it."""


def run_on_worker(run_id, argv, files, needs, partner, label, keep_results):
    """One run on a worker: its files into a temporary directory, then
    ``kitesim <argv> --out out`` there. Returns the run's summary.json
    text, log.txt and (with keep_results) results.csv, and how long it
    took."""
    t0 = time.perf_counter()
    argv = list(argv)
    if needs is not None:
        extra, failed = constant_from(needs, json.loads(partner["summary"]), label)
        if failed is not None:
            return {"run_id": run_id, "summary": failed, "log": None, "results": None, "wall_s": 0.0}
        argv += ["--set", extra]
    try:
        from distributed import get_worker
        base = get_worker().local_directory
    except Exception:
        base = None
    with tempfile.TemporaryDirectory(prefix=f"run-{run_id}-", dir=base) as d:
        root = pathlib.Path(d).resolve()
        for rel, data in files.items():
            p = (root / rel).resolve()
            if root not in p.parents:
                raise ValueError(f"study.json: file {rel!r} is outside the run's directory")
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(data)
        out = root / "out"
        # kitesim records a failure into an existing output directory.
        out.mkdir()
        exe = kitesim_path()
        # kitesim unpacks the FMUs under TMPDIR: here, so that a run
        # killed with its worker leaves them in the worker's directory,
        # which Dask removes.
        env = {**kitesim_env(), "TMPDIR": str(root)}
        # results.csv, unless kept, is not written at all (a fifth of a
        # run's time at the standard output interval).
        tail = ["--out", "out"] + ([] if keep_results else ["--no-results"])
        r = subprocess.run([exe, *argv, *tail], cwd=root, env=env,
                           stdin=subprocess.DEVNULL, capture_output=True, text=True,
                           preexec_fn=_die_with_parent)
        try:
            text = (out / "summary.json").read_text()
            status = json.loads(text)["status"]
        except (OSError, ValueError, KeyError, TypeError):
            raise RunFailed(f"run {run_id}: {exe} exited with {r.returncode} and no summary.json: "
                            f"{r.stderr.strip()[-2000:]}") from None
        if status == RERUN:
            raise RunFailed(f"run {run_id}: kitesim was interrupted: {r.stderr.strip()[-500:]}")

        def read(name, binary=False):
            p = out / name
            return (p.read_bytes() if binary else p.read_text()) if p.is_file() else None
        return {"run_id": run_id, "summary": text, "log": read("log.txt"),
                "results": read("results.csv", True) if keep_results else None,
                "wall_s": time.perf_counter() - t0}


def label(run):
    """A run for the terminal: scenario, controller, seed, values."""
    s = f"{run['scenario']} {run['controller']}"
    if run.get("seed") is not None:
        s += f" seed {run['seed']}"
    for k, v in run.get("values", {}).items():
        s += f" {k}={v}"
    return s


def scheduler_arg(text):
    """``local:N`` as ("local", N), an address as ("address", text)."""
    if text.startswith("local:"):
        n = text[len("local:"):]
        if not n.isdigit() or int(n) < 1:
            raise argparse.ArgumentTypeError(f"{text}: expected local:N with N >= 1 workers")
        return "local", int(n)
    if "://" not in text:
        raise argparse.ArgumentTypeError(f"{text}: expected local:N or tcp://HOST:PORT")
    return "address", text


def connect(scheduler):
    """A dask.distributed Client for ("local", N) (a LocalCluster of N
    single-threaded worker processes, its scratch space in Dask's
    temporary-directory) or ("address", a scheduler's address)."""
    from distributed import Client, LocalCluster
    kind, arg = scheduler
    if kind == "local":
        cluster = LocalCluster(n_workers=arg, threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        return Client(cluster), cluster
    return Client(arg), None


class Client:
    """The study's runs on a cluster, written into DIR as they finish."""

    def __init__(self, out, plan, keep_results, retries, log=print):
        self.out = out
        self.runs = {r["run_id"]: r for r in plan["runs"]}
        self.keep_results = keep_results
        self.retries = retries
        self.log = log
        self.written = set()
        self.errors = {}

    def todo(self):
        return [rid for rid in sorted(self.runs) if not is_done(self.out, rid)]

    def write(self, res):
        rid = res["run_id"]
        if rid in self.written:
            raise RuntimeError(f"run {rid} came back twice")
        d = self.out / "runs" / rid
        d.mkdir(parents=True, exist_ok=True)
        if res.get("results") is not None:
            write_atomic(d / "results.csv", res["results"])
        if res.get("log") is not None:
            write_atomic(d / "log.txt", res["log"])
        # Last: a summary.json that exists marks the run done.
        write_atomic(d / "summary.json", res["summary"])
        self.written.add(rid)
        with open(self.out / "study.log", "a") as f:
            f.write(f"end {rid} {json.loads(res['summary']).get('status')} (dask)\n")

    def submit_all(self, client, todo):
        """Submit `todo`: one task per file (by content), one per run."""
        from distributed import as_completed
        contents = {}
        files = {}
        for rid in todo:
            for rel, path in self.runs[rid]["files"].items():
                if path not in contents:
                    data = pathlib.Path(path).read_bytes()
                    key = f"oceankite-file-{hashlib.sha256(data).hexdigest()[:32]}"
                    contents[path] = client.submit(file_bytes, data, key=key, pure=False)
                files.setdefault(rid, {})[rel] = contents[path]
        futures = {}
        pending = set(todo)
        # Partners before the runs that need them.
        order = sorted(todo, key=lambda rid: self.runs[rid].get("needs") is not None)
        for rid in order:
            run = self.runs[rid]
            needs = run.get("needs")
            partner = None
            if needs is not None:
                p = needs["run_id"]
                if p in pending:
                    partner = futures[p]
                else:
                    s = summary(self.out, p)
                    if s is None or s["status"] == RERUN:
                        self.errors[rid] = f"its partner {p} has no summary.json"
                        continue
                    partner = {"summary": json.dumps(s)}
            futures[rid] = client.submit(
                run_on_worker, rid, run["argv"], files[rid], needs, partner,
                label(self.runs[needs["run_id"]]) if needs else "", self.keep_results,
                key=f"oceankite-run-{rid}", retries=self.retries, pure=False)
        by_key = {f.key: rid for rid, f in futures.items()}
        n, k, sim = len(futures), 0, 0.0
        for fut in as_completed(list(futures.values())):
            rid = by_key[fut.key]
            k += 1
            if fut.status != "finished":
                self.errors[rid] = f"{type(fut.exception()).__name__}: {fut.exception()}"
                self.log(f"[{k}/{n}] {rid} {label(self.runs[rid])}: NOT RUN: {self.errors[rid]}")
                continue
            res = fut.result()
            self.write(res)
            s = json.loads(res["summary"])
            sim += s.get("end_time") or 0.0
            power = s.get("mean_power_kw")
            what = s["status"] + (f", mean power {power:.2f} kW" if isinstance(power, (int, float)) else "")
            if s["status"] != "completed" and s.get("message"):
                what += f": {s['message']}"
            self.log(f"[{k}/{n}] {rid} {label(self.runs[rid])}: {what}")
        return sim


def _interrupt(*_):
    raise KeyboardInterrupt


# kitesim's lock on a study's directory (kitesim/src/study/mod.rs): held
# for the whole study, so that two studies on one DIR do not run the same
# missing runs; the kernel lets go of it when the process ends.
LOCK_FILE, LOCK_HELD = "study.lock", "KITESIM_STUDY_LOCK"


def _lock(out):
    """DIR/study.lock, open and locked; None (with the message) when
    another study holds it."""
    import fcntl
    out.mkdir(parents=True, exist_ok=True)
    f = open(out / LOCK_FILE, "w")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        f.close()
        print(f"oceankite.study: {out / LOCK_FILE}: another study is running in {out} (it holds "
              f"{LOCK_FILE}); wait for it to end, or give another --out", file=sys.stderr)
        return None
    return f


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="python -m oceankite.study",
        description="Run a kitesim study file on a dask.distributed cluster: the same DIR "
                    "(runs.csv value for value) as `kitesim study FILE --out DIR`.")
    ap.add_argument("file", help="the study file (TOML)")
    ap.add_argument("--out", required=True, help="output directory (resumable)")
    ap.add_argument("--scheduler", required=True, type=scheduler_arg,
                    help="local:N (N worker processes here) or tcp://HOST:PORT")
    ap.add_argument("--keep-results", action="store_true", help="keep each run's results.csv")
    ap.add_argument("--retries", type=int, default=3, help="retries of a run whose kitesim did not finish")
    ap.add_argument("--fmu-dir", help="FMU directory of kitesim (default: the packaged FMUs or $KITE_FMU_DIR)")
    ap.add_argument("--scenarios", help="scenario directory of kitesim (default: the packaged ones or $KITESIM_SCENARIOS)")
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    try:
        exe = kitesim_path()
    except FileNotFoundError as e:
        print(f"oceankite.study: {e}", file=sys.stderr)
        return 2
    lock = _lock(out)
    if lock is None:
        return 2
    # The kitesim runs started here plan and write under this lock.
    env = {**kitesim_env(), LOCK_HELD: str(pathlib.Path(lock.name).resolve())}
    common = [x for k, v in (("--fmu-dir", a.fmu_dir), ("--scenarios", a.scenarios)) if v for x in (k, v)]
    plan = subprocess.run([exe, "study", a.file, "--out", str(out), "--plan", *common], env=env,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if plan.returncode != 0:
        sys.stderr.write(plan.stderr)
        return plan.returncode
    study = json.loads((out / "study.json").read_text())
    c = Client(out, study, a.keep_results, a.retries, log=lambda s: print(s, file=sys.stderr, flush=True))
    todo = c.todo()
    total = len(c.runs)
    where = f"local:{a.scheduler[1]}" if a.scheduler[0] == "local" else a.scheduler[1]
    print(f"{total} runs: {total - len(todo)} done before, {len(todo)} to run on {where}", flush=True)
    sim, wall = 0.0, 0.0
    if todo:
        # SIGTERM ends the study like Ctrl-C: what came back is written.
        signal.signal(signal.SIGTERM, _interrupt)
        t0 = time.perf_counter()
        client, cluster = connect(a.scheduler)
        print(f"cluster of {len(client.scheduler_info()['workers'])} workers ready in "
              f"{time.perf_counter() - t0:.1f} s", flush=True)
        t0 = time.perf_counter()
        try:
            sim = c.submit_all(client, todo)
            wall = time.perf_counter() - t0
        except KeyboardInterrupt:
            print(f"INTERRUPTED: {len(c.written)} runs written; run the same command again to run the rest",
                  file=sys.stderr)
            return 130
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    print(f"{len(c.written)} runs ran on the cluster in {wall:.1f} s, "
          f"{sim / wall if wall > 0 else 0:.0f} simulated s per wall s", flush=True)
    missing = c.todo()
    if missing:
        for rid in missing:
            print(f"{rid} {label(c.runs[rid])}: not done: {c.errors.get(rid, 'no result')}", file=sys.stderr)
        print(f"{len(missing)} runs not done; run the same command again to run them", file=sys.stderr)
        return 1
    # Every run is done: kitesim study runs nothing and writes runs.csv,
    # ratios.csv and the figures.
    final = subprocess.run([exe, "study", a.file, "--out", str(out), "--threads", "1", *common],
                           env=env, stdin=subprocess.DEVNULL)
    return final.returncode


if __name__ == "__main__":
    # The tasks' functions by their module's name, not pickled by value
    # from __main__: the workers import them from their own oceankite.
    from oceankite.study import main as _main
    sys.exit(_main())
