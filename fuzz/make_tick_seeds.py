#!/usr/bin/python3
"""Writes the seed corpus of the tick fuzzer (test/fuzz_corpus/tick/), in the byte layout that
fuzz/tick_fuzzer.cc reads: per frame header, joint mode, [noise], IMU rpy, gyro, FSR selector
[+8 values], time selector [+raw double], action, ball, target, mode, leg, support, id.
Run: fuzz/make_tick_seeds.py test/fuzz_corpus/tick"""
import os, struct, sys

def around(v, center, span):  # the 16-bit grid of ByteReader::Around
    u = max(-1.0, min(1.0, (v - center) / span))
    return struct.pack(">H", int(round(u * 32767.5 + 32767.5)))

def value(v, center, span):  # selector >= 16: Around
    return b"\x80" + around(v, center, span)

def raw(v):  # selector < 16: a raw double (big-endian bits, as ByteReader::RawDouble)
    return b"\x00" + struct.pack(">d", v)

def frame(ticks, action=1, ball=(0.17, -0.05), target=(2.0, 0.0), joint_mode=0, noise=None,
          rpy=(0.0, 0.0, 0.0), gyro=(0.0, 0.0, 0.0), fsr=None, time=None, mode=0, leg=0, support=1, rid=1,
          raw_ball=None, action_u32=None):
    out = bytes([(ticks - 1) & 63, joint_mode])
    if joint_mode == 1:
        out += b"".join(around(n, 0.0, 0.05) for n in noise)
    elif joint_mode == 2:
        out += b"".join(raw(n) for n in noise)
    out += value(rpy[0], 0.0, 0.3) + value(rpy[1], 0.0, 0.3) + value(rpy[2], 0.0, 3.2)
    out += b"".join(value(g, 0.0, 2.0) for g in gyro)
    if fsr is None:
        out += b"\xff"
    else:
        out += b"\x00" + b"".join(value(f, 10.0, 30.0) for f in fsr)
    out += b"\xff" if time is None else b"\x00" + struct.pack(">d", time)
    out += bytes([action])
    if action_u32 is not None:
        out += struct.pack(">I", action_u32)
    if raw_ball is not None:
        out += raw(raw_ball[0]) + raw(raw_ball[1])
    else:
        out += value(ball[0], 0.17, 0.4) + value(ball[1], -0.05, 0.4)
    out += value(target[0], 2.0, 6.0) + value(target[1], 0.0, 6.0)
    out += bytes([mode, leg, support, rid])
    return out

seeds = {
    # a whole default kick (4 × 64 ticks), then standing
    "kick_default": frame(64) * 4 + frame(20, action=0),
    "kick_left_strong": frame(64, ball=(0.17, 0.05), target=(4.0, 0.5), mode=2, leg=1) * 4,
    "kick_noisy": frame(64, joint_mode=1, noise=[0.01 * ((-1) ** i) for i in range(26)]) * 4,
    "lean_hold_stand": frame(64, action=2, support=1) + frame(64, action=3, support=0) + frame(30, action=0),
    # the ball goes NaN in the lift phase, then comes back
    "ball_vanishes": frame(60) + frame(10, raw_ball=(float("nan"), 0.0)) + frame(64) * 3,
    "nan_joints": frame(10) + frame(5, joint_mode=2, noise=[float("nan")] * 26) + frame(64) * 3,
    "inf_imu_then_fall": frame(60) + frame(3, rpy=(float("inf"), 0.0, 0.0)) + frame(20, rpy=(0.29, 0.29, 0.0)),
    "bad_time_and_fsr": frame(30, time=float("-inf"), fsr=[-5.0] * 8) + frame(64),
    "bad_enums": frame(5, action=255, action_u32=0x7fffffff) + frame(64, mode=1) * 3,
    "unreachable": frame(20, ball=(0.55, 0.3)) + frame(64),
}
os.makedirs(sys.argv[1], exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(sys.argv[1], name), "wb") as f:
        f.write(data)
print("wrote %d seeds" % len(seeds))
