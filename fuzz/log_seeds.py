#!/usr/bin/env python3
"""Seed inputs for log_blob_fuzzer from a real match log (`vsss simulate ... --out LOG`): frames
and ticks rows in the target's input layout (fuzz/log_blob_fuzzer.cpp), the rows with the
longest blobs first, written to OUT_DIR as frame_N.bin and tick_N_TEAM.bin.

    fuzz/log_seeds.py LOG OUT_DIR [COUNT]
"""
import math
import sqlite3
import struct
import sys


def f64(v):
    # A REAL column read back NULL is NaN for the reader (it flags any_null / time_null).
    return struct.pack("<d", math.nan if v is None else v)


def main():
    log, out = sys.argv[1], sys.argv[2]
    count = int(sys.argv[3]) if len(sys.argv) > 3 else 4
    db = sqlite3.connect(f"file:{log}?mode=ro", uri=True)
    seed = int(db.execute("SELECT value FROM meta WHERE key = 'match_seed'").fetchone()[0])
    rows = db.execute(
        "SELECT frame, time_s, ball_seen, ball_x, ball_y, ball_has_velocity, ball_vx, ball_vy,"
        " robots FROM frames ORDER BY length(robots) DESC, frame LIMIT ?", (count,))
    for frame, t, seen, x, y, has_v, vx, vy, blob in rows:
        flags = (1 if seen else 0) | (2 if has_v else 0) | (4 if None in (t, x, y, vx, vy) else 0)
        data = b"\x00" + struct.pack("<q", frame) + b"".join(map(f64, (t, x, y, vx, vy)))
        with open(f"{out}/frame_{frame}.bin", "wb") as f:
            f.write(data + bytes([flags]) + blob)
    rows = db.execute(
        "SELECT id, frame, team, time_s, world_ns, coach_ns, total_ns, robot0, role0, robot1,"
        " role1, robot2, role2, trace FROM ticks ORDER BY length(trace) DESC, id LIMIT ?",
        (count,))
    for key, frame, team, t, world, coach, total, r0, o0, r1, o1, r2, o2, blob in rows:
        slots = [(r0, o0), (r1, o1), (r2, o2)]
        flags = (1 if t is None else 0)
        for i, (robot, _) in enumerate(slots):
            if robot is not None:
                flags |= 2 << i
        data = b"\x01" + struct.pack("<qqq", key, frame, team) + f64(t) + bytes([flags])
        data += struct.pack("<qqq", world, coach, total)
        for robot, role in slots:
            data += struct.pack("<qq", robot or 0, role or 0)
        data += struct.pack("<Q", seed)
        with open(f"{out}/tick_{frame}_{team}.bin", "wb") as f:
            f.write(data + blob)


if __name__ == "__main__":
    main()
