#!/usr/bin/env python3
"""Reads an AEDAT 4.0 file with dv-processing and prints a canonical digest of its content.

aerkit's Aedat4DvProcessingInteropTest builds the same digest from aerkit's reader and compares
the two texts, so a file aerkit writes must open in dv-processing with identical events, frames,
IMU samples and triggers. Usage: check_dvp.py FILE.aedat4
"""
import hashlib
import struct
import sys

import numpy as np
import dv_processing as dv


def main(path):
    rec = dv.io.MonoCameraRecording(path)
    out = []
    w, h = rec.getEventResolution() if rec.isEventStreamAvailable() else (0, 0)
    out.append("camera %s" % rec.getCameraName())
    out.append("resolution %d %d" % (w, h))
    ev = hashlib.sha256()
    n = on = 0
    while rec.isEventStreamAvailable():
        batch = rec.getNextEventBatch()
        if batch is None:
            break
        a = batch.numpy()
        packed = np.zeros(len(a), dtype=[("t", "<i8"), ("x", "<i2"), ("y", "<i2"), ("p", "u1")])
        packed["t"], packed["x"], packed["y"] = a["timestamp"], a["x"], a["y"]
        packed["p"] = (a["polarity"] != 0).astype(np.uint8)
        ev.update(packed.tobytes())
        n += len(a)
        on += int(packed["p"].sum())
    out.append("events %d %d %s" % (n, on, ev.hexdigest()))
    # dv-processing's Frame.timestamp is the start of exposure (DV stores the midpoint separately)
    while rec.isFrameStreamAvailable():
        f = rec.getNextFrame()
        if f is None:
            break
        img = np.ascontiguousarray(f.image)
        ch = 1 if img.ndim == 2 else img.shape[2]
        exposure_us = f.exposure // np.timedelta64(1, "us") if isinstance(f.exposure, np.timedelta64) \
            else int(round(f.exposure.total_seconds() * 1e6))
        out.append("frame %d %d %d %d %d %d %d %d %s" % (f.timestamp, f.positionX, f.positionY, img.shape[1], img.shape[0],
                                                      ch, img.dtype.itemsize * 8, exposure_us,
                                                      hashlib.sha256(img.astype(img.dtype.newbyteorder("<")).tobytes()).hexdigest()))
    imu = hashlib.sha256()
    ni = 0
    while rec.isImuStreamAvailable():
        batch = rec.getNextImuBatch()
        if batch is None or len(batch) == 0:
            break
        for s in batch:
            imu.update(struct.pack("<q10f", s.timestamp, s.temperature, s.accelerometerX, s.accelerometerY,
                                   s.accelerometerZ, s.gyroscopeX, s.gyroscopeY, s.gyroscopeZ,
                                   s.magnetometerX, s.magnetometerY, s.magnetometerZ))
            ni += 1
    out.append("imu %d %s" % (ni, imu.hexdigest()))
    trig = hashlib.sha256()
    nt = 0
    while rec.isTriggerStreamAvailable():
        batch = rec.getNextTriggerBatch()
        if batch is None or len(batch) == 0:
            break
        for t in batch:
            trig.update(struct.pack("<qb", t.timestamp, int(t.type)))
            nt += 1
    out.append("triggers %d %s" % (nt, trig.hexdigest()))
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
