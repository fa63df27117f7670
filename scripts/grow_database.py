#!/usr/bin/env python3
"""Grows a reference database to N scenes by storing its scenes again under new names
(NAME-copyK, place copy-place-K mod 1000, no thumbnail), for timing and memory at scale
(docs/scale.md, "A 100,000-scene database on disk"). The cells are copies, so the grown
database says nothing about accuracy. Run `srs db index DB` after it.

    scripts/grow_database.py DB N

Only the Python standard library is used."""
import sqlite3
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, target = sys.argv[1], int(sys.argv[2])
    c = sqlite3.connect(path)
    rows = c.execute("SELECT id, name, created, frames, notes, parameters_hash, keypoints, "
                     "has_depth, parameters, cell FROM scenes").fetchall()
    if not rows:
        sys.exit(f"{path}: no scenes to copy")
    hashes = dict(c.execute("SELECT scene_id, hash FROM cell_hashes").fetchall())
    n = c.execute("SELECT count(*) FROM scenes").fetchone()[0]
    i = 0
    while n < target:
        with c:  # one transaction per 5,000 scenes
            for _ in range(min(5000, target - n)):
                r = rows[i % len(rows)]
                i += 1
                cur = c.execute(
                    "INSERT INTO scenes (name, place, created, frames, notes, parameters_hash, "
                    "keypoints, has_depth, parameters, thumbnail, cell) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, NULL, ?)",
                    (f"{r[1]}-copy{i}", f"copy-place-{i % 1000}") + tuple(r[2:]))
                if r[0] in hashes:
                    c.execute("INSERT INTO cell_hashes VALUES (?, ?)", (cur.lastrowid, hashes[r[0]]))
                n += 1
    print(f"{path}: {n} scenes")


if __name__ == "__main__":
    main()
