#!/usr/bin/env python3
"""Seed inputs for log_blob_fuzzer from a real match log (`vsss simulate ... --out LOG`): frames
and ticks rows in the target's input layout (fuzz/log_blob_fuzzer.cpp), the rows with the
longest blobs first, written to OUT_DIR as frame_N.bin and tick_N_TEAM.bin. A format 2 log's
blobs are read from its chunks (the `zstd` command decompresses them).

    fuzz/log_seeds.py LOG OUT_DIR [COUNT]
"""
import math
import sqlite3
import struct
import subprocess
import sys


def f64(v):
    # A REAL column read back NULL is NaN for the reader (it flags any_null / time_null).
    return struct.pack("<d", math.nan if v is None else v)


def varint(data, pos):
    v = shift = 0
    while True:
        v |= (data[pos] & 0x7F) << shift
        shift += 7
        pos += 1
        if data[pos - 1] < 0x80:
            return v, pos


def chunk_blobs(db):
    """Format 2: every blob of the chunks, {(kind, frame): blob} (docs/log-format.md)."""
    blobs = {}
    for (data,) in db.execute("SELECT data FROM chunks ORDER BY chunk"):
        raw = subprocess.run(["zstd", "-d", "-c"], input=data, capture_output=True,
                             check=True).stdout
        pos, first = 0, None
        while pos < len(raw):
            kind = raw[pos]
            z, pos = varint(raw, pos + 1)
            offset = z >> 1 if z % 2 == 0 else -(z >> 1) - 1
            frame = offset if first is None else first + offset
            first = frame if first is None else first
            size, pos = varint(raw, pos)
            blobs[(kind, frame)] = raw[pos:pos + size]
            pos += size
    return blobs


def rows_with_blobs(db, sql, blob_key, count):
    """The rows of `sql` (a format 1 query ending in the blob column), their blob taken from the
    chunks in a format 2 log; the `count` with the longest blobs."""
    major = int(db.execute("SELECT value FROM meta WHERE key = 'format_major'").fetchone()[0])
    if major < 2:
        rows = db.execute(sql).fetchall()
    else:
        blobs = chunk_blobs(db)
        sql = sql.rsplit(",", 1)[0] + sql[sql.index(" FROM "):]
        rows = [r + (blobs[blob_key(r)],) for r in db.execute(sql).fetchall()
                if blob_key(r) in blobs]
    return sorted(rows, key=lambda r: (-len(r[-1]), r[0]))[:count]


def main():
    log, out = sys.argv[1], sys.argv[2]
    count = int(sys.argv[3]) if len(sys.argv) > 3 else 4
    db = sqlite3.connect(f"file:{log}?mode=ro", uri=True)
    seed = int(db.execute("SELECT value FROM meta WHERE key = 'match_seed'").fetchone()[0])
    rows = rows_with_blobs(
        db, "SELECT frame, time_s, ball_seen, ball_x, ball_y, ball_has_velocity, ball_vx, ball_vy,"
        " robots FROM frames", lambda r: (0, r[0]), count)
    for frame, t, seen, x, y, has_v, vx, vy, blob in rows:
        flags = (1 if seen else 0) | (2 if has_v else 0) | (4 if None in (t, x, y, vx, vy) else 0)
        data = b"\x00" + struct.pack("<q", frame) + b"".join(map(f64, (t, x, y, vx, vy)))
        with open(f"{out}/frame_{frame}.bin", "wb") as f:
            f.write(data + bytes([flags]) + blob)
    rows = rows_with_blobs(
        db, "SELECT id, frame, team, time_s, world_ns, coach_ns, total_ns, robot0, role0, robot1,"
        " role1, robot2, role2, trace FROM ticks", lambda r: (1 + r[2], r[1]), count)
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
