#!/usr/bin/env python3
"""The checker's verdicts (score_sim.py's OUT/verdicts.txt) split into two halves by map.

issue 39: tune on one half, check that a change helps the other too. A file's map is its name
up to the second underscore (DEU_Flensburg-43 of DEU_Flensburg-43_1_T-1); a map is in half 0 or
1 by the SHA-256 of that name, as an integer, modulo 2: every file of a map is in one half, and
the split does not depend on which files a set holds.

Usage: pool_halves.py OUT   (prints "halves by map: A / NA and B / NB verified")
"""
import hashlib
import sys
from pathlib import Path


def half_of(stem: str) -> int:
    map_name = "_".join(stem.split("_")[:2])
    return int(hashlib.sha256(map_name.encode()).hexdigest(), 16) % 2


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    verdicts = Path(sys.argv[1]) / "verdicts.txt"
    if not verdicts.is_file():
        print(f"pool_halves.py: {verdicts}: no such file (run score_sim.py on {sys.argv[1]} first)", file=sys.stderr)
        return 1
    solved, total = [0, 0], [0, 0]
    for n, line in enumerate(verdicts.read_text().splitlines(), 1):
        fields = line.split("\t")
        if len(fields) < 4 or not fields[1].startswith("pp="):
            print(f"pool_halves.py: {verdicts}:{n}: not a verdict line", file=sys.stderr)
            return 1
        h = half_of(fields[0])
        total[h] += 1
        solved[h] += fields[2] == "goal_reached" and fields[3] == "verified=yes"
    print(f"halves by map: {solved[0]} / {total[0]} and {solved[1]} / {total[1]} verified")
    return 0


if __name__ == "__main__":
    sys.exit(main())
