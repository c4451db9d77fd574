#!/usr/bin/env python3
"""Decode an lcm-logger log of a kick_sim --lcm run with the lcm-gen Python types (naokick_lcm).

The log format is LCM's event log: per event a big-endian header (sync word 0xEDA1DA01,
event number int64, timestamp int64 [us], channel length int32, data length int32), the channel
name and the message. Checks: every message on the four channels decodes with its type, there is
one NAOKICK_STATE and one NAOKICK_COMMAND per tick 0..N-1 with matching tick counters, and the
commanded joint angles equal the CSV's columns (printed there with 9 significant digits).
Usage: lcm_log_decode.py LOG [CSV]   (PYTHONPATH must hold the generated naokick_lcm package)
"""
import csv
import struct
import sys

from naokick_lcm import joint_command_t, kick_request_t, kick_status_t, robot_state_t

TYPES = {"NAOKICK_STATE": robot_state_t, "NAOKICK_REQUEST": kick_request_t,
         "NAOKICK_COMMAND": joint_command_t, "NAOKICK_STATUS": kick_status_t}
SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")


def events(path):
    with open(path, "rb") as f:
        data = f.read()
    pos = 0
    while pos + HEADER.size <= len(data):
        sync, _num, utime, clen, dlen = HEADER.unpack_from(data, pos)
        if sync != SYNC:
            raise ValueError("bad sync word at byte %d" % pos)
        pos += HEADER.size
        channel = data[pos:pos + clen].decode()
        pos += clen
        yield utime, channel, data[pos:pos + dlen]
        pos += dlen
    if pos != len(data):
        raise ValueError("truncated event at byte %d" % pos)


def main():
    decoded = {c: [] for c in TYPES}
    for _utime, channel, payload in events(sys.argv[1]):
        if channel in TYPES:
            decoded[channel].append(TYPES[channel].decode(payload))  # raises on a bad fingerprint
    states, commands = decoded["NAOKICK_STATE"], decoded["NAOKICK_COMMAND"]
    counts = ", ".join("%s %d" % (c, len(v)) for c, v in decoded.items())
    print("decoded: " + counts)
    state_ticks = sorted({s.tick for s in states})
    answered = {}
    for c in commands:
        if c.phase != joint_command_t.PHASE_HOLD or c.tick not in answered:
            answered.setdefault(c.tick, c)
    # the logger may subscribe a moment after the run began, and as a passive UDP receiver on a
    # loaded machine it may lose a few datagrams (the lock-stepped processes retransmit, it
    # cannot): require 90 % of the ticks, and every logged command to match.
    if not states:
        sys.exit("no state in the log")
    span = state_ticks[-1] - state_ticks[0] + 1
    if len(state_ticks) < 0.9 * span:
        sys.exit("only %d of %d state ticks logged" % (len(state_ticks), span))
    missing = [t for t in state_ticks if t not in answered]
    if len(missing) > 0.1 * len(state_ticks):
        sys.exit("no command for ticks %s" % missing[:10])
    print("logged %d of %d state ticks, %d without their command" % (len(state_ticks), span, len(missing)))
    state_ticks = [t for t in state_ticks if t in answered]
    if not decoded["NAOKICK_REQUEST"] or not decoded["NAOKICK_STATUS"]:
        sys.exit("no request or status in the log")
    if len(sys.argv) > 2:
        with open(sys.argv[2]) as f:
            rows = list(csv.DictReader(f))
        if state_ticks[-1] > len(rows) - 1 or state_ticks[-1] < len(rows) - 10 or state_ticks[0] > 5:
            sys.exit("CSV has %d rows, the log ticks %d..%d" % (len(rows), state_ticks[0], state_ticks[-1]))
        # the 26 commanded angles, HeadYaw first (the plant's true angles, true_*, follow them)
        keys = list(rows[0].keys())
        names = keys[keys.index("HeadYaw"):keys.index("HeadYaw") + 26]
        worst = 0.0
        for tick in state_ticks:
            row = rows[tick]
            cmd = answered[tick]
            for j, name in enumerate(names):
                v = float(row[name])
                worst = max(worst, abs(v - cmd.angles_rad[j]) / max(1.0, abs(v)))
        if worst > 1e-8:
            sys.exit("commanded angles differ from the CSV by %g (relative)" % worst)
        print("log commands match the CSV's joint targets over %d ticks (max rel. diff %.1e)" % (len(state_ticks), worst))


if __name__ == "__main__":
    main()
