#!/usr/bin/env python3
"""Mutation fuzzing of the permissions table reader (deploy/security/make_security.sh
--check; the reader is bash, so libFuzzer cannot run it in process). Seeded from the
deployed table: each run mutates it (bytes flipped, inserted, deleted, lines
duplicated or swapped, '|', '#', '*', spaces, control bytes and dictionary words
spliced in) and runs the reader in a scratch folder that holds files a stray '*'
would match. The reader must either exit 0 and print exactly what the table's
grammar (docs/SECURITY.md, reference below) gives, or exit 2 with one line
"make_security.sh: TABLE..." on stderr; anything else (another status, a bash
error, a table read differently) fails and leaves the input in OUT_DIR.

  tests/security/fuzz_table.py SCRIPT SEED_TABLE OUT_DIR [RUNS] [SEED]
"""
import os
import random
import re
import subprocess
import sys

NAME = re.compile(r"^[a-z][a-z0-9_]*$")
TOPIC = re.compile(r"^[A-Za-z0-9_/*?.-]+$")
WORDS = [b"|", b"#", b"*", b" ", b"\t", b"-", b"rt/*", b"rt/scan", b"laser", b"\n", b"\r",
         b"\x00", b"\x01", b"?", b"$(true)", b"`x`", b"${x}", b"'", b'"', b"\\", b"\xc3\xa9"]


def reference(data):
    """The table as the grammar reads it: [(name, publish, subscribe)] or None (an error)."""
    if b"\x00" in data:
        return "skip"  # bash drops NUL bytes from a line: not a table a person writes
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return "skip"
    rows, seen = [], set()
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    for raw in lines:
        line = raw.split("#", 1)[0]
        if line.strip(" \t\n\r\v\f") == "":
            continue
        cols = line.split("|")
        if len(cols) != 3:
            return None
        name, pub, sub = (c.strip(" \t\n\r\v\f") for c in cols)
        if not pub or not sub or not NAME.match(name) or name in seen:
            return None
        seen.add(name)
        out = []
        for col in (pub, sub):
            if col == "-":
                out.append("")
                continue
            words = [w for w in re.split(r"[ \t\n]+", col) if w]  # bash's IFS
            if not all(TOPIC.match(w) for w in words):
                return None
            out.append(" ".join(words))
        rows.append((name, out[0], out[1]))
    return rows if rows else None


def mutate(rng, data):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        kind = rng.randrange(6)
        pos = rng.randrange(len(data) + 1)
        if kind == 0 and data:
            data[min(pos, len(data) - 1)] ^= 1 << rng.randrange(8)
        elif kind == 1:
            data[pos:pos] = rng.choice(WORDS)
        elif kind == 2 and data:
            del data[pos:pos + rng.randint(1, 16)]
        else:
            lines = bytes(data).split(b"\n")
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            if kind == 3:
                lines.insert(j, lines[i])
            elif kind == 4:
                lines[i], lines[j] = lines[j], lines[i]
            else:
                lines[i] = lines[i][: rng.randrange(len(lines[i]) + 1)]
            data = bytearray(b"\n".join(lines))
    return bytes(data)


def main():
    script, seed_table, out_dir = (os.path.abspath(p) for p in sys.argv[1:4])
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 500
    rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 1)
    os.makedirs(os.path.join(out_dir, "cwd", "rt"), exist_ok=True)
    for name in ("rt/scan_x", "_fastdds_statistics_x", "a?b"):
        open(os.path.join(out_dir, "cwd", name), "w").close()
    seed = open(seed_table, "rb").read()
    table = os.path.join(out_dir, "table")
    counts = {"accepted": 0, "rejected": 0, "skipped": 0}
    for run in range(runs):
        data = mutate(rng, seed) if run else seed
        with open(table, "wb") as f:
            f.write(data)
        want = reference(data)
        got = subprocess.run(["bash", script, "--table", table, "--check"],
                             cwd=os.path.join(out_dir, "cwd"), capture_output=True, timeout=30)
        err = got.stderr.decode("utf-8", "replace")
        if want == "skip":
            counts["skipped"] += 1
            ok = got.returncode in (0, 2)
        elif want is None:
            counts["rejected"] += 1
            ok = (got.returncode == 2 and err.count("\n") == 1 and
                  err.startswith("make_security.sh: " + table) and not got.stdout)
        else:
            counts["accepted"] += 1
            lines = ["%s|%s|%s" % row for row in want]
            ok = (got.returncode == 0 and not err and
                  got.stdout.decode("utf-8").split("\n")[:-1] == lines)
        if not ok:
            bad = os.path.join(out_dir, "crash-table-%d" % run)
            with open(bad, "wb") as f:
                f.write(data)
            print("fuzz_table: run %d: exit %d, expected %s\nstderr: %s\nstdout: %s\ninput: %s" %
                  (run, got.returncode, "an error" if want is None else want, err,
                   got.stdout.decode("utf-8", "replace"), bad))
            return 1
    print("fuzz_table: %d runs (%d accepted, %d rejected as expected, %d not UTF-8 or with NUL)"
          % (runs, counts["accepted"], counts["rejected"], counts["skipped"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
