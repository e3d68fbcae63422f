package io.aerkit.marker;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;

import java.lang.management.ManagementFactory;
import java.nio.file.Path;

/** Thread CPU time per packet of the aruco filter on a recording, with candidate and segment counts: ArucoProfile FILE [dict]. */
final class ArucoProfile {
    public static void main(String[] a) throws Exception {
        EventPacket all = new EventPacket(1 << 16);
        ArucoFilter f = MarkerRun.aruco(a.length > 1 ? a[1] : "DICT_ARUCO_MIP_36h12");
        try (RecordingReader r = Formats.open(Path.of(a[0]))) {
            f.initialize(r.geometry());
            Batch b = new Batch();
            while (r.read(b)) all.addAll(b.events());
        }
        long[] c = new long[3];
        f.results().subscribe(MarkerPackets.KIND, p -> { c[0]++; c[1] += p.candidates(); c[2] += p.detections(); });
        var mx = ManagementFactory.getThreadMXBean();
        for (int rep = 0; rep < 8; rep++) {
            f.reset();
            c[0] = c[1] = c[2] = 0;
            long t0 = mx.getCurrentThreadCpuTime();
            for (int i = 0; i < all.size(); i += 65536) f.filterPacket(all.slice(i, Math.min(all.size(), i + 65536)));
            f.finish();
            long cpu = mx.getCurrentThreadCpuTime() - t0;
            System.out.printf("run %d: %d packets, %.2f candidates/packet, %d detections, %.3f ms CPU per packet%n", rep, c[0],
                    (double) c[1] / c[0], c[2], cpu / 1e6 / c[0]);
        }
    }
}
