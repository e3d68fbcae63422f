#!/usr/bin/env python3
"""Benchmark inputs for the AEDAT 1.0/2.0/3.1 readers: the real jAER recordings of ../shared/data
tiled in time (each copy shifted past the previous one) to about 10 M events, and the same DVS128
events as AEDAT 3.1 polarity packets (libcaer layout, 4096 events per packet, tsOverflow > 0).
Also the AEDAT 2.0 records re-encoded in the DAVIS346 layout.
Usage: make_legacy_bench_files.py SHARED_DATA_REAL OUT_DIR"""
import struct
import sys
from pathlib import Path


def split(path):
    data = path.read_bytes()
    pos = 0
    while pos < len(data) and data[pos:pos + 1] == b"#":
        pos = data.index(b"\n", pos) + 1
    return data[:pos], data[pos:]


def tile(body, rec, copies):
    n = len(body) // rec
    ts = [struct.unpack_from(">i", body, i * rec + rec - 4)[0] for i in range(n)]
    span = ts[-1] - ts[0] + 1
    out = bytearray()
    for c in range(copies):
        shift = c * span
        chunk = bytearray(body[: n * rec])
        for i in range(n):
            struct.pack_into(">I", chunk, i * rec + rec - 4, (ts[i] + shift) & 0xFFFFFFFF)
        out += chunk
    return out, ts, span


def main():
    real, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    h, b = split(real / "dvs128_tmpdiff_2007_aedat1.dat")
    body, _, _ = tile(b, 6, 80)
    (out / "bench_aedat1.dat").write_bytes(h + body)
    h, b = split(real / "dvs128_moving_dark_box_aedat2.aedat")
    body, ts, span = tile(b, 8, 20)
    (out / "bench_aedat2.aedat").write_bytes(h + body)
    # the same records in the DAVIS346 layout (y bits 22-30, x bits 12-21, polarity bit 11)
    davis = bytearray(body)
    for i in range(len(body) // 8):
        addr = struct.unpack_from(">i", body, i * 8)[0]
        y, x, on = (addr >> 8) & 0x7F, (addr >> 1) & 0x7F, 1 - (addr & 1)
        struct.pack_into(">i", davis, i * 8, (y << 22) | (x << 12) | (on << 11))
    dh = b"#!AER-DAT2.0\r\n# AEChip: eu.seebetter.ini.chips.davis.Davis346B\r\n"
    (out / "bench_davis346_aedat2.aedat").write_bytes(dh + davis)
    # AEDAT 3.1: same events, 64-bit time = copy shift + ts, starting in overflow epoch 3
    head = b"#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: DVS128\r\n#!END-HEADER\r\n"
    n = len(b) // 8
    recs = [struct.unpack_from(">ii", b, i * 8) for i in range(n)]
    a3 = bytearray(head)
    base = 3 << 31
    for c in range(20):
        for s in range(0, n, 4096):
            part = recs[s:s + 4096]
            t64 = [base + c * span + t - ts[0] for _, t in part]
            ov = t64[0] >> 31
            if t64[-1] >> 31 != ov:
                cut = next(i for i, t in enumerate(t64) if t >> 31 != ov)
                groups = [(part[:cut], t64[:cut]), (part[cut:], t64[cut:])]
            else:
                groups = [(part, t64)]
            for p, t in groups:
                o = t[0] >> 31
                a3 += struct.pack("<hhiiiiii", 1, 1, 8, 4, o, len(p), len(p), len(p))
                for (addr, _), tt in zip(p, t):
                    y, x, on = (addr >> 8) & 0x7F, (addr >> 1) & 0x7F, 1 - (addr & 1)
                    a3 += struct.pack("<Ii", (x << 17) | (y << 2) | (on << 1) | 1, tt & 0x7FFFFFFF)
    (out / "bench_aedat31.aedat").write_bytes(a3)


if __name__ == "__main__":
    main()
