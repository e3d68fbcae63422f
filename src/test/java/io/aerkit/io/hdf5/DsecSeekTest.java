package io.aerkit.io.hdf5;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Seeking by ms_to_idx lands on the first event at or after the time asked, as a full read finds it. */
class DsecSeekTest {
    @ParameterizedTest
    @ValueSource(strings = {"dsec_layout_davis346_gzip.h5", "dsec_layout_davis346_blosc_zstd.h5"})
    void seekLandsOnTheFirstEventAtOrAfterTheTime(String file) throws Exception {
        EventPacket all;
        try (RecordingReader r = Formats.open(TestData.file("conformance/datasets/" + file))) {
            all = TestData.readAll(r);
        }
        long t0 = all.firstTimestamp();
        try (RecordingReader r = Formats.open(TestData.file("conformance/datasets/" + file))) {
            assertTrue(r.canSeek());
            // t_offset is the recording's first time (events/t is relative to it)
            assertTrue(((DsecReader) r).tOffsetUs() <= t0);
            for (long dt : new long[] {50_000, 1_234, 129_999, 0, 200_000, -5}) {
                r.seek(t0 + dt);
                int want = all.lowerBound(t0 + dt);
                Batch b = new Batch();
                int got = 0;
                boolean first = true;
                while (r.read(b)) {
                    if (first && !b.events().isEmpty()) {
                        assertEquals(all.t(want), b.events().t(0), "first event after seeking to +" + dt);
                        assertEquals(all.x(want), b.events().x(0));
                        first = false;
                    }
                    got += b.events().size();
                }
                assertEquals(all.size() - want, got, "events after seeking to +" + dt);
            }
        }
    }
}
