#!/usr/bin/env python3
"""dv-processing's own network stream classes, for aerkit's DvNetworkInteropTest and live bench.

  dvp_network.py serve PORT|PATH FILE      a NetworkWriter on 127.0.0.1:PORT (or the UNIX socket PATH) serving FILE's events:
                                           waits for one client, sends every event batch, waits
                                           until its queue is empty, then closes
  dvp_network.py read PORT                 a NetworkReader of 127.0.0.1:PORT: prints the digest of
                                           every event it receives until the server closes
  dvp_network.py pace PORT FILE.aedat4     serves FILE's events in real time, one packet per
                                           millisecond of event time, to one client

The digest is "events N ON SHA256" over (int64 t, int16 x, int16 y, uint8 polarity) per event,
as check_dvp.py prints it. Status lines go to stderr ("listening PORT", "client", "done").
"""
import hashlib
import os
import sys
import time

import numpy as np
import dv_processing as dv


def digest(h, a):
    packed = np.zeros(len(a), dtype=[("t", "<i8"), ("x", "<i2"), ("y", "<i2"), ("p", "u1")])
    packed["t"], packed["x"], packed["y"] = a["timestamp"], a["x"], a["y"]
    packed["p"] = (a["polarity"] != 0).astype(np.uint8)
    h.update(packed.tobytes())
    return int(packed["p"].sum())


def writer(where, stream):
    """A NetworkWriter on 127.0.0.1:PORT, or on a UNIX socket when WHERE is a path."""
    if where.startswith("/"):
        return dv.io.NetworkWriter(dv.Path(where) if hasattr(dv, "Path") else where, stream)
    return dv.io.NetworkWriter("127.0.0.1", int(where), stream)


def wait_client(w):
    sys.stderr.write("listening\n")
    sys.stderr.flush()
    deadline = time.time() + 60
    while w.getClientCount() < 1:
        if time.time() > deadline:
            sys.exit("no client connected within 60 s")
        time.sleep(0.005)
    sys.stderr.write("client\n")
    sys.stderr.flush()


def drain(w):
    deadline = time.time() + 60
    while w.getQueuedPacketCount() > 0 and time.time() < deadline:
        time.sleep(0.005)
    # the last packet taken from the queue may still be on its way into the socket
    time.sleep(1.0)


def end_with(w):
    """Ends the process while the writer is still alive: dv-processing 2.0.4's NetworkWriter does
    not return from its destructor after a client has left (seen here on loopback)."""
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def serve(port, path):
    rec = dv.io.MonoCameraRecording(path)
    stream = dv.io.Stream.EventStream(0, "events", rec.getCameraName(), rec.getEventResolution())
    w = writer(port, stream)
    wait_client(w)
    n = 0
    while True:
        b = rec.getNextEventBatch()
        if b is None:
            break
        if len(b) == 0:
            continue
        # keep the writer's queue short so that it never drops for a slow client
        while w.getQueuedPacketCount() > 8:
            time.sleep(0.001)
        w.writeEvents(b)
        n += len(b)
    drain(w)
    sys.stderr.write("done %d\n" % n)
    end_with(w)


def pace(port, path):
    """Serves FILE's events in real time: the slice of each millisecond of event time leaves at that wall time."""
    rec = dv.io.MonoCameraRecording(path)
    store = dv.EventStore()
    while True:
        b = rec.getNextEventBatch()
        if b is None:
            break
        store.add(b)
    t0 = store.getLowestTime()
    t1 = store.getHighestTime()
    slices = [store.sliceTime(t, t + 1000) for t in range(t0, t1 + 1, 1000)]
    stream = dv.io.Stream.EventStream(0, "events", rec.getCameraName(), rec.getEventResolution())
    w = writer(port, stream)
    wait_client(w)
    start = time.perf_counter()
    n = 0
    for k, s in enumerate(slices):
        delay = start + k / 1000.0 - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
        if len(s) > 0:
            w.writeEvents(s)
            n += len(s)
    elapsed = time.perf_counter() - start
    drain(w)
    sys.stderr.write("done %d %.3f\n" % (n, elapsed))
    end_with(w)


def read(port):
    deadline = time.time() + 30
    while True:
        try:
            r = dv.io.NetworkReader("127.0.0.1", port)
            break
        except Exception:
            # aerkit's server is not listening yet
            if time.time() > deadline:
                raise
            time.sleep(0.05)
    sys.stderr.write("connected\n")
    sys.stderr.flush()
    h = hashlib.sha256()
    n = on = 0
    stopped_at = None
    while True:
        running = r.isRunning()
        b = r.getNextEventBatch()
        if b is None:
            if not running:
                # the server closed; the reader's thread may still queue the last packet it read
                # after it says it stopped (seen with dv-processing 2.0.4): poll a little longer
                stopped_at = stopped_at or time.time()
                if time.time() - stopped_at > 1.0:
                    break
            time.sleep(0.001)
            continue
        a = b.numpy()
        on += digest(h, a)
        n += len(a)
    print("events %d %d %s" % (n, on, h.hexdigest()))


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "serve":
        serve(sys.argv[2], sys.argv[3])
    elif cmd == "read":
        read(int(sys.argv[2]))
    elif cmd == "pace":
        pace(sys.argv[2], sys.argv[3])
    else:
        sys.exit("unknown command " + cmd)

