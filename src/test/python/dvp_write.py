#!/usr/bin/env python3
"""Rewrites the events of an AEDAT 4.0 file with dv-processing's writer (as DV writes them: LZ4
frames with linked blocks), for reader benchmarks. Usage: dvp_write.py IN OUT NONE|LZ4|LZ4_HIGH|ZSTD|ZSTD_HIGH"""
import sys

import dv_processing as dv


def main(src, dst, compression):
    rec = dv.io.MonoCameraRecording(src)
    cfg = dv.io.MonoCameraWriter.EventOnlyConfig(rec.getCameraName(), rec.getEventResolution())
    cfg.compression = getattr(dv.CompressionType, compression)
    out = dv.io.MonoCameraWriter(dst, cfg)
    while True:
        batch = rec.getNextEventBatch()
        if batch is None:
            break
        out.writeEvents(batch)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
