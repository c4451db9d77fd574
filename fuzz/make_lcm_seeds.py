#!/usr/bin/python3
"""Writes the seed corpus of the LCM fuzzer (test/fuzz_corpus/lcm/), in the event layout that
fuzz/lcm_fuzzer.cc reads (kind 0 state, 1 request, 2 idle, 3/4 raw bytes on the state/request
channel). Run: fuzz/make_lcm_seeds.py test/fuzz_corpus/lcm"""
import os, struct, sys

ZERO = b"\x80\x7f\xff"  # ByteReader::Value -> Around(center, span) at u ~ 0: the center


def state(tick=0, mutation=0, mut_args=b"", joints=0, rpy=None, back=None):
    out = bytes([0, tick]) + (bytes([back]) if back is not None else b"") + bytes([0xff, joints])
    out += (rpy if rpy is not None else ZERO * 3) + ZERO * 3
    out += b"\xff" + bytes([mutation]) + mut_args + b"\xff"
    return out


def request(rid=1, action=1, mode=0, leg=0, mutation=0, mut_args=b"", raw_enums=False):
    sel = 0xff if raw_enums else 0  # >= 240: the enum byte is taken as it is (out of range allowed)
    out = bytes([1, 0xff, rid, sel, action]) + ZERO * 4
    out += bytes([sel, mode, sel, leg, 1, mutation]) + mut_args
    return out


def idle(ms):
    return bytes([2, ms])


def raw(channel, data):
    return bytes([3 if channel == "state" else 4, len(data)]) + data


kick = request() + state() * 260
seeds = {
    "kick": kick,
    "kick_timeout_restart": request() + state() * 80 + idle(200) + state() * 100,
    "retransmit_and_stale": request() + state() * 40 + state(tick=210) * 3 + state(tick=225, back=5) + state() * 50,
    "truncated_state": request() + state() * 30 + state(mutation=205, mut_args=b"\x10") + state() * 30,
    "corrupted_state": request() + state() * 30 + state(mutation=225, mut_args=b"\x03\x55") + state() * 30,
    "trailing_bytes": request(mutation=245, mut_args=b"\x03abc") + state() * 30,
    "bad_enums": request(action=1, mode=7, leg=9, raw_enums=True) + request(rid=4, action=200, raw_enums=True) + state() * 20 + request(rid=2) + state() * 40,
    "nan_imu": request() + state() * 20 + state(rpy=b"\x00" + struct.pack(">d", float("nan")) + ZERO * 2) + state() * 20,
    "garbage": raw("state", b"\x00" * 40) + raw("request", b"NAOKICK") + request() + state() * 10 + raw("state", bytes(range(200))),
    "lean_lift_stand": request(action=2) + state() * 80 + request(rid=2, action=3) + state() * 80 + request(rid=3, action=0) + state() * 60,
}
os.makedirs(sys.argv[1], exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(sys.argv[1], name), "wb") as f:
        f.write(data)
print("wrote %d seeds" % len(seeds))
