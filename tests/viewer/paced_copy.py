#!/usr/bin/env python3
"""Copies a finished match log into a new one at the pace of live play, for measuring
`vsss view --follow` (tests/viewer/measure.mjs): the tables that describe the match first, then
the rows of every frame (frames, ticks, switches, referee commands, events) in frame order, in a
transaction of 30 frames every 0.5 s, the way the recorder commits (docs/log-format.md). Prints
one line per commit: the wall time in milliseconds since the epoch and the last frame committed.

    paced_copy.py SRC DST [--seconds S] [--start-frames N]
"""
import argparse
import sqlite3
import sys
import time

p = argparse.ArgumentParser()
p.add_argument("src")
p.add_argument("dst")
p.add_argument("--seconds", type=float, default=20.0, help="how long to copy at the live pace")
p.add_argument("--start-frames", type=int, default=600, help="frames copied at once first")
a = p.parse_args()

src = sqlite3.connect(f"file:{a.src}?mode=ro", uri=True)
dst = sqlite3.connect(a.dst, isolation_level=None)
dst.execute("PRAGMA page_size=32768")
dst.execute("PRAGMA journal_mode=WAL")
dst.execute("PRAGMA synchronous=NORMAL")
dst.execute("BEGIN")
for (sql,) in src.execute("SELECT sql FROM sqlite_master WHERE type='table'"):
    dst.execute(sql)
for table in ("team_colors", "roles", "teams", "config_files", "strings"):
    for row in src.execute(f"SELECT * FROM {table}"):
        dst.execute(f"INSERT INTO {table} VALUES ({','.join('?' * len(row))})", row)
for key, value in src.execute("SELECT key, value FROM meta WHERE key NOT LIKE 'final.%'"):
    dst.execute("INSERT INTO meta VALUES (?, ?)", (key, value))
dst.execute("COMMIT")

per_frame = ("frames", "ticks", "role_switches", "referee", "events", "latency")


def copy(first, last):
    dst.execute("BEGIN")
    for table in per_frame:
        for row in src.execute(f"SELECT * FROM {table} WHERE frame BETWEEN ? AND ?", (first, last)):
            dst.execute(f"INSERT INTO {table} VALUES ({','.join('?' * len(row))})", row)
    dst.execute("COMMIT")
    print(f"{time.time() * 1000:.1f} {last}", flush=True)


copy(0, a.start_frames - 1)
frame = a.start_frames
start = time.monotonic()
while time.monotonic() - start < a.seconds:
    copy(frame, frame + 29)
    frame += 30
    time.sleep(max(0.0, start + (frame - a.start_frames) / 60.0 - time.monotonic()))
dst.close()
