#!/usr/bin/env python3
"""`tactus ati` over CAN frames in UDP against `tactus peer`'s simulated board: it reads the
identity, sets a new base ID and finds the board on it after the reset, and then no longer
on the old one (exit 1 with the message naming the bit rate and base).

usage: ati_peer.py TACTUS"""
import subprocess
import sys


def main():
    tactus = sys.argv[1]
    peer = subprocess.Popen([tactus, "peer", "--no-rt", "--duration", "20", "--mxt-port", "0", "--can-port", "0"],
                            stdout=subprocess.PIPE, text=True)
    try:
        line = peer.stdout.readline()
        can = line.split(" can ")[1].strip()

        def ati(*args):
            r = subprocess.run([tactus, "ati", "--can-udp", can, *args], capture_output=True,
                               text=True, timeout=30)
            return r.returncode, r.stdout + r.stderr

        checks = [
            (ati(), 0, "serial FT-SIM01, firmware 3.7 build 7"),
            (ati("--set-base", "0x21"), 0, "set: base 0x21; after the reset the board answers"),
            (ati("--base", "0x21"), 0, "ATI board at base 0x21 (IDs 0x210..0x21F)"),
            (ati(), 1, "no ATI board answered at base 0x20"),
            (ati("--base", "0x21", "--set-bitrate", "800000"), 2, "not 800000"),
        ]
        failed = 0
        for (rc, out), want_rc, want in checks:
            ok = rc == want_rc and want in out
            failed += not ok
            print(("ok   " if ok else "FAIL ") + f"exit {rc} (want {want_rc}): {want}")
            if not ok:
                print(out)
        return 1 if failed else 0
    finally:
        peer.terminate()
        peer.wait(timeout=10)


if __name__ == "__main__":
    sys.exit(main())
