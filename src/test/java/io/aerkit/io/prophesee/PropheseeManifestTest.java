package io.aerkit.io.prophesee;

import io.aerkit.event.EventPacket;
import io.aerkit.io.Formats;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.TestData;
import io.aerkit.io.TestData.Summary;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

/** Every Prophesee file in ../shared/data against the values of MANIFEST.md and the faery 20k manifest. */
class PropheseeManifestTest {

    @ParameterizedTest
    @CsvSource({
        // file, format, events, on, t_first, t_last, x_max, y_max
        "real/expelliarmus_evt2_sample.raw, EVT2, 539481, 367855, 1317888, 1367888, 599, 475",
        "real/expelliarmus_evt3_sample.raw, EVT3, 219596, 115532, 11718656, 11727467, 1279, 719",
        "real/faery_evt2.raw, EVT2, 521252, 185861, 913716224, 913812095, 639, 479",
        // conformance files store t relative to t0 = 1633953690975950 (values as stored)
        "conformance/faery_davis346_20k.evt2.raw, EVT2, 20000, 12123, 0, 19201, 345, 259",
        "conformance/faery_davis346_20k.evt3.raw, EVT3, 20000, 12123, 0, 19201, 345, 259",
        "conformance/faery_davis346_20k.dat, DAT, 20000, 12123, 0, 19201, 345, 259",
    })
    void readsWithManifestValues(String file, String format, long events, long on, long tFirst, long tLast,
                                 int xMax, int yMax) throws Exception {
        Path p = TestData.file(file);
        try (RecordingReader r = Formats.open(p)) {
            assertEquals(format, r.format());
            Summary s = TestData.summarize(r);
            assertEquals(events, s.events(), "events");
            assertEquals(on, s.on(), "ON events");
            assertEquals(tFirst, s.tFirst(), "t_first");
            assertEquals(tLast, s.tLast(), "t_last");
            assertEquals(xMax, s.xMax(), "x_max");
            assertEquals(yMax, s.yMax(), "y_max");
            assertEquals(0, r.dropped().total(), "dropped " + r.dropped());
            assertEquals(xMax + 1 <= r.geometry().width(), true, "geometry " + r.geometry());
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"tonic_sample_ncars.dat"})
    void ncarsDatHasItsEventsAndSizeFromTheData(String file) throws Exception {
        try (RecordingReader r = Formats.open(TestData.file("real/" + file))) {
            assertEquals("DAT", r.format());
            Summary s = TestData.summarize(r);
            assertEquals(2009, s.events());
            // the header has no size: it comes from the largest coordinates in the data
            assertEquals(s.xMax() + 1, r.geometry().width());
            assertEquals(s.yMax() + 1, r.geometry().height());
        }
    }

    /** first3, last, on_count and the SHA-256 of (t + t0, x, y, on) of faery_davis346_20k_manifest.json. */
    @ParameterizedTest
    @ValueSource(strings = {"faery_davis346_20k.evt2.raw", "faery_davis346_20k.evt3.raw", "faery_davis346_20k.dat"})
    void faeryConformanceFilesMatchTheOriginalEvents(String file) throws Exception {
        try (PropheseeReader r = (PropheseeReader) Formats.open(TestData.file("conformance/" + file))) {
            assertNotNull(r.t0Us());
            long t0 = r.t0Us();
            assertEquals(1633953690975950L, t0);
            assertEquals(346, r.geometry().width());
            assertEquals(260, r.geometry().height());
            EventPacket e = TestData.readAll(r);
            assertEquals(20000, e.size());
            long[][] first3 = {{1633953690975950L, 218, 15, 1}, {1633953690975950L, 306, 76, 1}, {1633953690975954L, 178, 73, 0}};
            for (int i = 0; i < 3; i++) {
                assertEquals(first3[i][0], e.t(i) + t0);
                assertEquals(first3[i][1], e.x(i));
                assertEquals(first3[i][2], e.y(i));
                assertEquals(first3[i][3], e.on(i) ? 1 : 0);
            }
            int last = e.size() - 1;
            assertEquals(1633953690995151L, e.t(last) + t0);
            assertEquals(176, e.x(last));
            assertEquals(102, e.y(last));
            assertEquals(false, e.on(last));
            assertEquals(12123, e.countOn());
            String sha = TestData.packedSha256(e, t0);
            assertEquals("ff4aecfa6bf1739380345ab48f3f923247e1e2f5c0eeab93681c39393c215daa", sha);
            assertEquals(0, r.timeClamped());
        }
    }
}
