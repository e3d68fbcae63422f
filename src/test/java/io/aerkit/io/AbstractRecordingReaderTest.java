package io.aerkit.io;

import io.aerkit.event.Batch;
import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The base reader's cutting by count and time, stream interleaving and deferred errors. */
class AbstractRecordingReaderTest {
    /** Emits chunks of 7 events 1 µs apart, an IMU sample every 10 µs, then optionally fails. */
    static final class Fake extends AbstractRecordingReader {
        private final int chunks;
        private final boolean fail;
        private int done;
        private long t;

        Fake(ReadOptions o, int chunks, boolean fail) {
            super(Path.of("fake.bin"), o);
            this.chunks = chunks;
            this.fail = fail;
        }

        @Override public String format() { return "FAKE"; }
        @Override public SensorGeometry geometry() { return SensorGeometry.DVS128; }
        @Override public void close() { }

        @Override
        protected boolean decodeNext(Batch chunk) throws IOException {
            if (done == chunks) {
                if (fail) throw new RecordingFormatException(path, 1234, "expected a record");
                return false;
            }
            done++;
            for (int i = 0; i < 7; i++) {
                if (t % 10 == 5) chunk.imu().add(t, 0, 0, 1, 0, 0, 0, 20);
                chunk.events().add(t, 1, 2, true);
                t++;
            }
            return true;
        }
    }

    private static List<Batch> readAll(RecordingReader r) throws IOException {
        List<Batch> l = new ArrayList<>();
        Batch b = new Batch();
        while (r.read(b)) {
            Batch c = new Batch();
            c.events().addAll(b.events());
            c.imu().addAll(b.imu());
            l.add(c);
        }
        return l;
    }

    @Test
    void cutsByCount() throws IOException {
        List<Batch> l = readAll(new Fake(ReadOptions.byCount(5), 10, false));
        int total = 0;
        long imu = 0;
        long last = -1;
        for (Batch b : l) {
            assertTrue(b.events().size() <= 5);
            for (int i = 0; i < b.events().size(); i++) {
                assertEquals(last + 1, b.events().t(i));
                last = b.events().t(i);
            }
            total += b.events().size();
            imu += b.imu().size();
        }
        assertEquals(70, total);
        assertEquals(7, imu);
        assertEquals(14, l.size());
    }

    @Test
    void cutsByTimeWithAuxInTheirSlice() throws IOException {
        List<Batch> l = readAll(new Fake(new ReadOptions(1000, 20), 10, false));
        assertEquals(4, l.size());
        for (int k = 0; k < l.size(); k++) {
            Batch b = l.get(k);
            assertEquals(k * 20L, b.events().firstTimestamp());
            assertTrue(b.events().lastTimestamp() < (k + 1) * 20L);
            for (int i = 0; i < b.imu().size(); i++) {
                assertTrue(b.imu().t(i) >= k * 20L && b.imu().t(i) < (k + 1) * 20L);
            }
        }
    }

    @Test
    void errorComesAfterAllCompleteData() throws IOException {
        Fake r = new Fake(ReadOptions.byCount(1000), 3, true);
        Batch b = new Batch();
        assertTrue(r.read(b));
        assertEquals(21, b.events().size());
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> r.read(b));
        assertTrue(e.getMessage().contains("fake.bin: byte 1234: expected a record"), e.getMessage());
        assertEquals(1234, e.offset());
    }
}
