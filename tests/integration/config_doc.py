#!/usr/bin/env python3
"""docs/host.md's list of configuration keys is what `tactus config --dump` prints.

usage: config_doc.py TACTUS DOCS_HOST_MD [--write]
With --write it puts the dump into the document instead (after a change of keys)."""
import subprocess
import sys

START = "The keys and their defaults (`tactus config --dump`):\n\n```toml\n"


def main():
    tactus, doc = sys.argv[1], sys.argv[2]
    dump = subprocess.run([tactus, "config", "--dump"], check=True, capture_output=True,
                          text=True).stdout
    text = open(doc, encoding="utf-8").read()
    begin = text.find(START)
    if begin < 0:
        print(f"{doc}: no '{START.strip()}' block")
        return 1
    begin += len(START)
    end = text.find("```\n", begin)
    if len(sys.argv) > 3 and sys.argv[3] == "--write":
        open(doc, "w", encoding="utf-8").write(text[:begin] + dump + text[end:])
        return 0
    if text[begin:end] != dump:
        old, new = text[begin:end].splitlines(), dump.splitlines()
        for i, (a, b) in enumerate(zip(old, new)):
            if a != b:
                print(f"{doc}: the key list differs from `tactus config --dump` at its line "
                      f"{i + 1}:\n  doc:  {a}\n  dump: {b}")
                break
        else:
            print(f"{doc}: the key list has {len(old)} lines, the dump {len(new)}")
        print(f"rerun: {sys.argv[0]} {tactus} {doc} --write")
        return 1
    print(f"{doc}: the key list is the dump ({len(dump.splitlines())} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
