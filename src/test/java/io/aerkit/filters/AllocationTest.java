package io.aerkit.filters;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.FilterConformance;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

import java.lang.management.ManagementFactory;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The per-event path of the basic filters allocates nothing: after warm-up, filtering a million
 * events allocates (almost) no bytes on this thread. Counted with HotSpot's per-thread allocation
 * counter, so the check is exact, not timed.
 */
class AllocationTest {
    @Test
    void basicFiltersAllocateNothingPerEvent() {
        java.lang.management.ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        Assumptions.assumeTrue(mx instanceof com.sun.management.ThreadMXBean, "skipped: no allocation counter in this JVM");
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) mx;
        SensorGeometry g = SensorGeometry.DAVIS240;
        EventPacket s = FilterConformance.randomStream(g, 100_000, 9);
        for (EventFilter f : List.of(new RefractoryFilter(), new BackgroundActivityFilter(), new RegionOfInterestFilter(), new PolarityFilter(),
                new UndistortFilter(), new AntiFlickerFilter(), new HotPixelFilter())) {
            f.initialize(g, io.aerkit.pipeline.ConformanceStream.calibrationFor(g));
            for (int i = 0; i < 20; i++) f.filterPacket(s);
            long tid = Thread.currentThread().getId();
            long before = bean.getThreadAllocatedBytes(tid);
            for (int i = 0; i < 10; i++) f.filterPacket(s);
            long bytes = bean.getThreadAllocatedBytes(tid) - before;
            // 1,000,000 events; a single object per event would be >= 16 MB
            assertTrue(bytes < 4096, f.name() + " allocated " + bytes + " bytes over 1,000,000 events");
        }
    }
}
