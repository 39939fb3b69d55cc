#!/usr/bin/env python3
"""Crash-safe logs (issue 10): SIGKILL the host mid-run, then replay what is on disk.

Runs `tactus explore --rig loopback` (real time: robot time runs with the wall clock),
watches log.csv grow, kills tactus with SIGKILL once the run is 26 s in (two planes closed, the third going), and checks:
  - the records on disk reach to within 100 ms of the kill (the journal syncs every 50 ms);
    the robot time at the kill is the wall time of the kill less the smallest lag seen
    between a record's time and the moment it was first seen on disk;
  - tactus-fw and tactus peer end with it (they get SIGTERM when their parent dies);
  - `tactus replay` rebuilds a model from the folder, reading up to the last complete record;
  - with JS_DIR: run.mcap, cut by the kill, reads with Foxglove's stream reader to within
    1 s of the kill (tests/js/read_mcap.mjs --cut).
Prints the figures. Exit 0 when all hold.
  crash_safe.py TACTUS OUT_DIR [JS_DIR]
"""
import os
import signal
import subprocess
import sys
import time


def last_complete_time(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        return None, 0
    lines = data.split(b"\n")[1:-1]  # the header, and whatever follows the last newline
    if not lines:
        return None, 0
    return float(lines[-1].split(b",")[0]), len(lines)


def children(pid):
    out = set()
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/children") as f:
                out.update(int(c) for c in f.read().split())
        except OSError:
            pass
    return out


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def main():
    tactus, out = sys.argv[1], sys.argv[2]
    subprocess.run(["rm", "-rf", out], check=True)
    host = subprocess.Popen([tactus, "explore", "--rig", "loopback", "--object", "cylinder",
                             "--planes", "4", "--out", out, "--quiet"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    log = os.path.join(out, "log.csv")
    lag = float("inf")
    seen = None
    deadline = time.monotonic() + 90
    while True:
        if time.monotonic() > deadline or host.poll() is not None:
            print("crash_safe: the run ended or stalled before 26 s:", host.stderr.read().decode()[-1500:])
            return 1
        t, _ = last_complete_time(log)
        now = time.monotonic()
        if t is not None and t != seen:
            seen = t
            lag = min(lag, now - t)  # now - t = (wall at robot time 0) + this record's lag
        if t is not None and t >= 26.0:
            break
        time.sleep(0.01)
    kids = children(host.pid)
    killed_at = time.monotonic()
    host.send_signal(signal.SIGKILL)
    host.wait()
    t_last, records = last_complete_time(log)
    lost = (killed_at - lag) - t_last
    with open(log, "rb") as f:
        cut = not f.read().endswith(b"\n")
    print(f"crash_safe: killed at robot {killed_at - lag:.3f} s; on disk {records} records up to "
          f"{t_last:.3f} s: {lost * 1e3:.1f} ms lost (bound 100 ms); last line "
          f"{'cut' if cut else 'whole'}")
    ok = lost <= 0.100
    for _ in range(300):
        if not any(alive(k) for k in kids):
            break
        time.sleep(0.01)
    stray = [k for k in kids if alive(k)]
    if stray:
        print("crash_safe: processes left running after the host died:", stray)
        for k in stray:
            os.kill(k, signal.SIGKILL)
        ok = False
    else:
        print(f"crash_safe: tactus-fw and tactus peer ({len(kids)} processes) ended with the host")
    if len(sys.argv) > 3:
        mcap = subprocess.run(["node", os.path.join(sys.argv[3], "read_mcap.mjs"), "--cut", out,
                               f"{killed_at - lag:.3f}"], capture_output=True, text=True)
        print("crash_safe:", (mcap.stdout + mcap.stderr).strip())
        ok = ok and mcap.returncode == 0
    replay = subprocess.run([tactus, "replay", out], capture_output=True, text=True)
    print("crash_safe: replay:", replay.stderr.strip().replace("\n", " | "))
    if replay.returncode != 0 or "did not finish" not in replay.stderr:
        ok = False
    if not os.path.exists(os.path.join(out, "model.stl")):
        print("crash_safe: replay wrote no model")
        ok = False
    print("crash_safe:", "ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
