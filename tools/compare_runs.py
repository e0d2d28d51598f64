#!/usr/bin/env python3
"""Run every shipped deck with two hsm binaries and compare their results byte for byte.

    python3 tools/compare_runs.py OLD_HSM NEW_HSM [--models OLD_EXAMPLE NEW_EXAMPLE] [--keep DIR]

A refactoring that must not change any result (issue 12: the solver core) is shown
to keep them by this script: for every deck in decks/ (from the repository root), both
binaries run it into their own folder, and every result file (listing, CSV files, plot
files, criteria.csv) is compared. With --models, the two builds of
examples/model_outputs.rs (the builder's test models: the hexapod chain and the element
chain of every family, serial and parallel) are compared the same way. The listing's first lines name the program's version
only, never a time or a path of the machine, so a byte difference is a difference of
results. Prints one line per deck and exits 1 when any file differs or a run fails.

Build the old binary from the commit before the change, e.g.
    git worktree add ../before <commit> && cargo build --release --manifest-path ../before/Cargo.toml
Standard library only.
"""

import filecmp
import os
import subprocess
import sys
import tempfile


def run(binary, deck, out):
    r = subprocess.run([binary, "run", deck, "-o", out, "-q"], capture_output=True, text=True)
    return r.returncode, r.stderr


def same_files(a, b):
    """The names of the files that differ (or exist on one side only)."""
    files = sorted(set(os.listdir(a)) | set(os.listdir(b)))
    return files, [f for f in files
                   if not (os.path.isfile(os.path.join(a, f)) and os.path.isfile(os.path.join(b, f))
                           and filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False))]


def main():
    args = sys.argv[1:]
    keep = None
    models = None
    if "--keep" in args:
        i = args.index("--keep")
        keep = args[i + 1]
        del args[i:i + 2]
    if "--models" in args:
        i = args.index("--models")
        models = [os.path.abspath(a) for a in args[i + 1:i + 3]]
        del args[i:i + 3]
    if len(args) != 2:
        sys.exit(__doc__)
    old, new = (os.path.abspath(a) for a in args)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.chdir(root)
    decks = sorted(os.path.join("decks", f) for f in os.listdir("decks") if f.endswith(".hsm"))
    base = keep or tempfile.mkdtemp(prefix="hsm-compare-")
    bad = 0
    for deck in decks:
        stem = os.path.splitext(os.path.basename(deck))[0]
        outs = [os.path.join(base, stem, side) for side in ("old", "new")]
        codes = [run(b, deck, o) for b, o in zip((old, new), outs)]
        if codes[0][0] != codes[1][0]:
            print(f"{deck}: exit status {codes[0][0]} (old) against {codes[1][0]} (new)")
            bad += 1
            continue
        files, differ = same_files(*outs)
        if differ:
            bad += 1
            print(f"{deck}: DIFFERENT {', '.join(differ)}")
        else:
            print(f"{deck}: {len(files)} files identical (exit {codes[0][0]})")
    print(f"{len(decks)} decks, {bad} with differences; results in {base}")
    if models:
        dirs = [os.path.join(base, "models", side) for side in ("old", "new")]
        for exe, d in zip(models, dirs):
            subprocess.run([exe, d], check=True, capture_output=True)
        names = sorted(os.listdir(dirs[0]))
        mbad = 0
        for name in names:
            files, differ = same_files(os.path.join(dirs[0], name), os.path.join(dirs[1], name))
            if differ:
                mbad += 1
                print(f"model {name}: DIFFERENT {', '.join(differ)}")
            else:
                print(f"model {name}: {len(files)} files identical")
        print(f"{len(names)} test models, {mbad} with differences")
        bad += mbad
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
