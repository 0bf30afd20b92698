#!/usr/bin/python3
"""sylva under mpirun, end to end (tests/distributed/CMakeLists.txt registers each case with CTest).

Every case starts its own mpirun over loopback (shared memory between the ranks of this one node), in a
session of its own so that a hang can be ended whole, and checks that no process of it is left. Cases:

  same EXPERIMENT --ranks 1 2 3 --files F...   the files of a plain run (no mpirun) and of runs on each
                                               rank count are byte-identical; run.json equal but for timings,
                                               threads and ranks (which must be the rank count)
  kill EXPERIMENT                              SIGKILL of rank 1 in the middle of a 2-rank run
  sigint EXPERIMENT                            SIGINT to mpirun in the middle of a 2-rank run
  bad-input EXPERIMENT                         an input error on 2 ranks: exit code 1, rank 0's one message
  resume SWEEP --files F...                    a sweep SIGKILLed whole (mpirun on 2 ranks, then a plain
                                               process) after some combinations, resumed with --resume on
                                               another rank count: the files of an uninterrupted run, byte
                                               for byte

Exit code 0 when the case passes, 1 when it fails, 77 (CTest's SKIP_RETURN_CODE) without OpenMPI's mpirun.
The standard library only (the tests use /usr/bin/python3).
"""

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

SKIP = 77
RUN_TIMEOUT_S = 120     # a run of the rank-count cases; a hang fails instead of blocking CI
STOP_TIMEOUT_S = 30     # mpirun must end within this after a rank is killed or it is interrupted
START_TIMEOUT_S = 60    # the long run must be at work within this


class Failure(Exception):
    pass


def log(text):
    print(text, flush=True)


def mpirun_command(mpirun, ranks):
    # Loopback only: shared memory (vader) between the ranks and to self, no network transport; no binding
    # to cores, and more ranks than cores allowed (3 ranks on the 2 cores of CI).
    return [mpirun, "-np", str(ranks), "--oversubscribe", "--bind-to", "none", "--mca", "btl", "self,vader"]


def environment(launched=False):
    """The environment of a run; `launched`: of the ranks under mpirun."""
    env = dict(os.environ)
    if launched and "ASAN_OPTIONS" in env:
        # Under the sanitizers (scripts/sanitize): OpenMPI's components, loaded with dlopen and unloaded by
        # MPI_Finalize, keep process-lifetime allocations that LeakSanitizer can only attribute to an
        # "unknown module", so no suppression matches them. The ranks are checked for memory errors and
        # undefined behaviour; sylva's own leaks are checked by the single-process tests.
        env["ASAN_OPTIONS"] += ":detect_leaks=0"
    if os.geteuid() == 0:  # CI runs as root; OpenMPI refuses to unless told twice
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    # No launcher variables inherited from an outer job (a test run inside an allocation).
    for k in list(env):
        if k.startswith(("OMPI_COMM_WORLD", "PMIX_", "PMI_")):
            del env[k]
    return env


def sylva_command(args, experiment, out, quiet=True):
    # -j1: one worker thread a rank, so that 3 ranks fit on 2 cores.
    return [args.sylva] + (["-q"] if quiet else []) + ["-j1", "run", experiment, "-o", out]


def parent_of(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
    except OSError:
        return None
    # pid (comm) state ppid ...: comm may hold spaces and parentheses, so split after the last ')'.
    return int(stat[stat.rfind(")") + 2:].split()[1])


def ancestors():
    """This process and the ones that started it (a wrapper may carry the output path in its command line)."""
    out, pid = set(), os.getpid()
    while pid and pid not in out:
        out.add(pid)
        pid = parent_of(pid)
    return out


def processes_with(needle):
    """(pid, command line) of every process whose command line contains needle (a unique output path)."""
    if not needle or not os.path.isabs(needle):
        raise ValueError(f"processes_with({needle!r}): needs this case's absolute output path")
    found, mine = [], ancestors()
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) in mine:
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
        except OSError:
            continue
        if needle in cmd:
            found.append((int(pid), cmd))
    return found


def children(pid):
    return [int(p) for p in os.listdir("/proc") if p.isdigit() and parent_of(p) == pid]


def rank_of(pid):
    try:
        with open(f"/proc/{pid}/environ", "rb") as f:
            for v in f.read().split(b"\0"):
                if v.startswith(b"OMPI_COMM_WORLD_RANK="):
                    return int(v.split(b"=", 1)[1])
    except OSError:
        pass
    return None


def end_everything(proc, needle):
    """Last resort after a failure: SIGKILL mpirun's session and anything still naming the output path."""
    if proc.poll() is not None and not processes_with(needle):
        return
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    for pid, _ in processes_with(needle):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        pass


# The mpirun (or sylva) running now and its output path: ended by on_signal if CTest ends this script.
current = None


def on_signal(signum, frame):
    if current is not None:
        end_everything(*current)
    log(f"FAIL: ended by signal {signum} (a CTest timeout?); mpirun and its ranks killed")
    sys.exit(1)


def start(cmd, out, env, **kw):
    """Starts cmd in a session of its own, so that the whole job can be ended at once."""
    global current
    proc = subprocess.Popen(cmd, env=env, start_new_session=True, **kw)
    current = (proc, out)
    return proc


def run(cmd, out, env, timeout=RUN_TIMEOUT_S):
    """Runs cmd; (exit code, stdout, stderr, seconds). Fails on a timeout."""
    t0 = time.monotonic()
    proc = start(cmd, out, env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        stdout, stderr = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        end_everything(proc, out)
        raise Failure(f"{' '.join(cmd)}: no end after {timeout} s (a hang?); killed")
    return proc.returncode, stdout, stderr, time.monotonic() - t0


def check_no_process_left(needle, what):
    deadline = time.monotonic() + 10
    while processes_with(needle) and time.monotonic() < deadline:
        time.sleep(0.2)
    left = processes_with(needle)
    if left:
        for pid, _ in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        raise Failure(f"{what}: processes left after mpirun ended (now killed): "
                      + "; ".join(f"{pid}: {cmd}" for pid, cmd in left))


def check_no_outputs(out, what):
    if os.path.isdir(out) and os.listdir(out):
        raise Failure(f"{what}: files in {out}: {sorted(os.listdir(out))} (expected none)")


def without_run_specifics(j):
    """run.json without what may differ between equal runs: timings, memory, the threads and the ranks, and what
    rank 0 reports of its own share (its hit lists' bytes, the bytes it received), and in a sweep the scenes
    built and which one a run used (each rank builds the scenes of its own block of combinations)."""
    if isinstance(j, dict):
        return {k: without_run_specifics(v) for k, v in j.items()
                if k not in ("timing_s", "memory", "threads", "ranks", "form_factor_bytes", "exchanged_bytes", "scenes_built",
                          "solvers_made")
                and k != "seconds" and not k.endswith("_seconds") and not (k == "scene" and isinstance(v, int))}
    if isinstance(j, list):
        return [without_run_specifics(v) for v in j]
    return j


def json_differences(a, b, path="run.json"):
    if type(a) is not type(b):
        return [f"{path}: {a!r} / {b!r}"]
    if isinstance(a, dict):
        d = [f"{path}.{k}: only in one" for k in sorted(set(a) ^ set(b))]
        for k in a:
            if k in b:
                d += json_differences(a[k], b[k], f"{path}.{k}")
        return d
    if isinstance(a, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} / {len(b)} items"]
        return [x for i in range(len(a)) for x in json_differences(a[i], b[i], f"{path}[{i}]")]
    return [] if a == b else [f"{path}: {a!r} / {b!r}"]


def case_same(args):
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    runs = [("plain", None)] + [(f"np{r}", r) for r in args.ranks]
    for name, ranks in runs:
        folder = os.path.join(args.out, name)
        cmd = sylva_command(args, args.experiment, folder, quiet=False)
        if ranks is not None:
            cmd = mpirun_command(args.mpirun, ranks) + cmd
        rc, stdout, stderr, seconds = run(cmd, folder, environment(launched=ranks is not None))
        if rc != 0:
            raise Failure(f"{name}: exit code {rc}\n--- stdout\n{stdout}\n--- stderr\n{stderr}")
        check_no_process_left(folder, name)
        # Rank 0 alone reports: one summary, not one a rank (R processes that did not see the launcher would
        # each print theirs).
        if len(re.findall(r"wrote \d+ files", stdout)) != 1:
            raise Failure(f"{name}: expected one 'wrote N files' on stdout, found:\n{stdout}")
        with open(os.path.join(folder, "run.json")) as f:
            j = json.load(f)
        # A run's run.json records its ranks (a sweep's does not).
        if "ranks" in j and j["ranks"] != (ranks or 1):
            raise Failure(f"{name}: run.json says ranks = {j['ranks']!r}, expected {ranks or 1} "
                          "(sylva did not see the launcher's ranks?)")
        log(f"{name}: {seconds:.1f} s" + (f", run.json ranks {j['ranks']}" if "ranks" in j else ""))
    reference = os.path.join(args.out, "plain")
    with open(os.path.join(reference, "run.json")) as f:
        ref_json = without_run_specifics(json.load(f))
    for name, _ in runs[1:]:
        folder = os.path.join(args.out, name)
        for f in args.files:
            a, b = os.path.join(reference, f), os.path.join(folder, f)
            if not os.path.isfile(a) or not os.path.isfile(b):
                raise Failure(f"{f}: missing in {reference if not os.path.isfile(a) else folder}")
            with open(a, "rb") as fa, open(b, "rb") as fb:
                if fa.read() != fb.read():
                    diff = subprocess.run(["diff", a, b], capture_output=True, text=True).stdout
                    raise Failure(f"{f} of {name} differs from the plain run's:\n{diff[:3000]}")
        with open(os.path.join(folder, "run.json")) as f:
            d = json_differences(ref_json, without_run_specifics(json.load(f)))
        if d:
            raise Failure(f"run.json of {name} differs from the plain run's:\n" + "\n".join(d[:40]))
    # Each rank keeps the hit lists of its own receivers only: rank 0's share falls with the rank count.
    hit_lists = []
    for name, r in runs:
        with open(os.path.join(args.out, name, "run.json")) as f:
            rad = json.load(f).get("radiosity")
        if rad and r:
            hit_lists.append((r, rad["form_factor_bytes"]))
    for (r1, b1), (r2, b2) in zip(hit_lists, hit_lists[1:]):
        if r2 > r1 and not b2 < b1:
            raise Failure(f"rank 0's hit lists: {b1} bytes on {r1} ranks, {b2} on {r2}: expected fewer")
    if hit_lists:
        log("rank 0's hit lists: " + ", ".join(f"{b} bytes on {r} ranks" for r, b in hit_lists))
    log(f"identical: {', '.join(args.files)} and run.json (but for timings, threads and ranks) "
        f"over a plain run and {', '.join(str(r) for r in args.ranks)} ranks")


def start_long_run(args, ranks=2):
    """Starts the long run on `ranks` ranks and waits until every rank is at work: (process, stderr path)."""
    env = environment(launched=True)
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    err_path = args.out + ".stderr"
    cmd = mpirun_command(args.mpirun, ranks) + sylva_command(args, args.experiment, args.out, quiet=False)
    with open(err_path, "w") as err:
        proc = start(cmd, args.out, env, stdout=subprocess.DEVNULL, stderr=err)
    # At work: every rank started (children of mpirun with a rank), rank 0 made the output folder and printed
    # a progress line (the form factors, done within seconds; the sunlit fractions that follow take minutes).
    progress = re.compile(r"^[a-z][a-z ]*: \d+% \(", re.M)
    deadline = time.monotonic() + START_TIMEOUT_S
    while True:
        if proc.poll() is not None:
            raise Failure(f"mpirun ended before the test could stop it (exit code {proc.returncode}):\n"
                          + open(err_path).read())
        ranks_seen = {rank_of(p) for p in children(proc.pid)} - {None}
        if len(ranks_seen) == ranks and os.path.isdir(args.out) and progress.search(open(err_path).read()):
            break
        if time.monotonic() > deadline:
            end_everything(proc, args.out)
            raise Failure(f"the run was not at work after {START_TIMEOUT_S} s; ranks seen {sorted(ranks_seen)}:\n"
                          + open(err_path).read())
        time.sleep(0.1)
    time.sleep(1)
    if proc.poll() is not None:
        raise Failure(f"mpirun ended before the test could stop it (exit code {proc.returncode})")
    return proc, err_path


def wait_stopped(proc, out, what):
    t0 = time.monotonic()
    try:
        rc = proc.wait(timeout=STOP_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        end_everything(proc, out)
        raise Failure(f"{what}: mpirun still running {STOP_TIMEOUT_S} s later (a hang); killed")
    return rc, time.monotonic() - t0


def stop_a_long_run(args, what, stop, check_stderr=lambda stderr: None):
    """Starts the long run, stops it with stop(proc) and checks that mpirun ends non-zero, that
    check_stderr(stderr) passes, and that no output and no process are left."""
    proc, err_path = start_long_run(args)
    try:
        stop(proc)
        rc, seconds = wait_stopped(proc, args.out, what)
        stderr = open(err_path).read()
        log(f"mpirun ended {seconds:.1f} s later with exit code {rc}\n--- stderr\n{stderr}---")
        if rc == 0:
            raise Failure(f"mpirun exited 0 after {what}")
        check_stderr(stderr)
        check_no_outputs(args.out, what)
        check_no_process_left(args.out, what)
    finally:
        if proc.poll() is None:
            end_everything(proc, args.out)
    log(f"stopped cleanly: exit code {rc}, no output, no process left")


def case_kill(args):
    def kill_rank_1(proc):
        victims = [p for p in children(proc.pid) if rank_of(p) == 1]
        if not victims:
            raise Failure("no rank 1 among mpirun's children")
        log(f"SIGKILL to rank 1 (pid {victims[0]}) of mpirun (pid {proc.pid})")
        os.kill(victims[0], signal.SIGKILL)

    def names_rank_1(stderr):
        if not re.search(r"rank 1 .*(signal 9|Killed)", stderr, re.S):
            raise Failure("stderr does not name the killed rank (rank 1, signal 9)")

    stop_a_long_run(args, "rank 1 killed", kill_rank_1, names_rank_1)


def case_sigint(args):
    def interrupt(proc):
        log(f"SIGINT to mpirun (pid {proc.pid})")
        os.kill(proc.pid, signal.SIGINT)

    stop_a_long_run(args, "SIGINT to mpirun", interrupt)


def case_bad_input(args):
    env = environment(launched=True)
    shutil.rmtree(args.out, ignore_errors=True)
    cmd = mpirun_command(args.mpirun, 2) + sylva_command(args, args.experiment, args.out)
    rc, stdout, stderr, seconds = run(cmd, args.out, env, timeout=60)
    log(f"exit code {rc} after {seconds:.1f} s\n--- stderr\n{stderr}---")
    check_no_process_left(args.out, "bad input")
    if rc != 1:
        raise Failure(f"exit code {rc}, expected 1")
    messages = re.findall(r"^sylva: .*$", stderr, re.M)
    if len(messages) != 1:
        raise Failure(f"expected one message from sylva, found {len(messages)}: {messages}")
    name = os.path.basename(args.experiment)
    if not re.match(rf"sylva: error: .*{re.escape(name)}:\d+:\d+: unknown key", messages[0]):
        raise Failure(f"the message does not name {name}:line:column and the unknown key: {messages[0]}")
    check_no_outputs(args.out, "bad input")
    log(f"one message, exit code 1: {messages[0]}")


def records_in(folder):
    """The combinations a sweep's folder has recorded (experiment/run/sweep_record.hpp)."""
    record = os.path.join(folder, "combinations")
    if not os.path.isdir(record):
        return 0
    return sum(1 for f in os.listdir(record) if re.fullmatch(r"\d{6}\.json", f))


def kill_after_first_record(cmd, folder, env):
    """Starts the sweep, SIGKILLs its whole job as soon as one combination is recorded; the count recorded."""
    proc = start(cmd, folder, env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + START_TIMEOUT_S
    while records_in(folder) < 1:
        if proc.poll() is not None:
            raise Failure(f"{' '.join(cmd)}: ended (exit code {proc.returncode}) before it could be killed")
        if time.monotonic() > deadline:
            end_everything(proc, folder)
            raise Failure(f"no combination recorded after {START_TIMEOUT_S} s")
        time.sleep(0.02)
    end_everything(proc, folder)  # SIGKILL of mpirun's session and of every rank: a node lost
    check_no_process_left(folder, "the killed sweep")
    return records_in(folder)


def case_resume(args):
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    whole = os.path.join(args.out, "whole")
    rc, stdout, stderr, _ = run(sylva_command(args, args.experiment, whole), whole, environment())
    if rc != 0:
        raise Failure(f"the uninterrupted sweep: exit code {rc}\n{stderr}")
    total = records_in(whole)
    for killed_on, resumed_on in [(2, None), (None, 3)]:
        name = f"killed_{killed_on or 'plain'}_resumed_{resumed_on or 'plain'}"
        folder = os.path.join(args.out, name)
        cmd = sylva_command(args, args.experiment, folder)
        if killed_on:
            cmd = mpirun_command(args.mpirun, killed_on) + cmd
        done = kill_after_first_record(cmd, folder, environment(launched=killed_on is not None))
        if done >= total:
            raise Failure(f"{name}: all {total} combinations were recorded before the kill: nothing left to resume")
        cmd = sylva_command(args, args.experiment, folder, quiet=False) + ["--resume"]
        if resumed_on:
            cmd = mpirun_command(args.mpirun, resumed_on) + cmd
        rc, stdout, stderr, seconds = run(cmd, folder, environment(launched=resumed_on is not None))
        if rc != 0:
            raise Failure(f"{name}: the resumed sweep: exit code {rc}\n--- stdout\n{stdout}\n--- stderr\n{stderr}")
        m = re.search(r"(\d+) runs \((\d+) from the folder's record\)", stdout)
        if not m or int(m.group(2)) < done:
            raise Failure(f"{name}: {done} combinations were recorded, the resumed sweep says:\n{stdout}")
        for f in args.files:
            with open(os.path.join(whole, f), "rb") as a, open(os.path.join(folder, f), "rb") as b:
                if a.read() != b.read():
                    diff = subprocess.run(["diff", os.path.join(whole, f), os.path.join(folder, f)],
                                          capture_output=True, text=True).stdout
                    raise Failure(f"{name}: {f} differs from the uninterrupted sweep's:\n{diff[:3000]}")
        log(f"{name}: killed with {done} of {total} recorded, resumed in {seconds:.1f} s with {m.group(2)} from the record")
    log(f"resumed identical: {', '.join(args.files)} of sweeps killed and resumed on other rank counts")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sylva", required=True)
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--out", required=True, help="a folder of this case alone (its path names its processes)")
    p.add_argument("case", choices=["same", "kill", "sigint", "bad-input", "resume"])
    p.add_argument("experiment")
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--files", nargs="+", default=["brf.csv", "energy.csv", "patches.csv", "fractions.csv"])
    args = p.parse_args()
    args.out = os.path.abspath(args.out)
    mpirun = shutil.which(args.mpirun)
    if not mpirun:
        log(f"SKIP: no mpirun ('{args.mpirun}' not found): sylva under MPI not tested")
        return SKIP
    args.mpirun = mpirun
    # The options above (--oversubscribe, --mca btl self,vader, the run-as-root variables) are OpenMPI's.
    try:
        version = subprocess.run([mpirun, "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired) as e:
        version = str(e)
    if "Open MPI" not in version:
        log(f"SKIP: {mpirun} is not OpenMPI's mpirun (its --version: {version.strip()[:200]!r})")
        return SKIP
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    try:
        {"same": case_same, "kill": case_kill, "sigint": case_sigint, "bad-input": case_bad_input,
         "resume": case_resume}[args.case](args)
    except Failure as e:
        log(f"FAIL: {e}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
