package io.aerkit.lines;

import io.aerkit.event.EventPacket;
import java.util.Map;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

import java.lang.management.ManagementFactory;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The elised per-event path allocates nothing: over a warm run of a generator stream, the bytes
 * this thread allocates are bounded by what the snapshots need (one result per snapshot when
 * someone listens), not by the number of events. Counted with HotSpot's per-thread counter.
 */
class ElisedAllocationTest {
    @Test
    void noAllocationPerEvent() {
        java.lang.management.ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        Assumptions.assumeTrue(mx instanceof com.sun.management.ThreadMXBean, "skipped: no allocation counter in this JVM");
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) mx;
        SimRun.Simulated sim = SimRun.simulate("rotating-bar", Map.of("speedDegPerS", "720"), Map.of(), 100_000);
        EventPacket all = sim.events();
        long tid = Thread.currentThread().getId();
        for (boolean listen : new boolean[]{false, true}) {
            ElisedFilter f = new ElisedFilter();
            f.initialize(sim.geometry());
            long[] snapshots = new long[1];
            if (listen) f.results().subscribe(SegmentSnapshot.KIND, s -> snapshots[0]++);
            for (int rep = 0; rep < 6; rep++) {
                f.reset();
                for (int i = 0; i < all.size(); i += 4096) f.filterPacket(all.slice(i, Math.min(all.size(), i + 4096)));
            }
            snapshots[0] = 0;
            long before = bean.getThreadAllocatedBytes(tid);
            long events = 0;
            for (int rep = 0; rep < 3; rep++) {
                f.reset();
                for (int i = 0; i < all.size(); i += 4096) {
                    EventPacket p = all.slice(i, Math.min(all.size(), i + 4096));
                    events += p.size();
                    f.filterPacket(p);
                }
            }
            long bytes = bean.getThreadAllocatedBytes(tid) - before;
            // packet views are the caller's (64 B each); a snapshot result is a few small arrays
            long allowance = 64L * (events / 4096 + 1) + 512L * snapshots[0] + 4096;
            String m = String.format("listening %s: %,d bytes over %,d events and %d snapshots", listen, bytes, events, snapshots[0]);
            System.out.println(m);
            assertTrue(bytes < allowance, m);
            assertTrue(events > 200_000, m);
        }
    }
}
