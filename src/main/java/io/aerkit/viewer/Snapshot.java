package io.aerkit.viewer;

import java.awt.image.BufferedImage;
import java.util.List;

/**
 * Everything the window shows for one moment, made by the playback thread and handed to the
 * event-dispatch thread; immutable once published (the image is not written after).
 *
 * @param image         events (and frame) at sensor resolution, or null before a file is open
 * @param file          the recording's name, or "" when none
 * @param format        the format name
 * @param timeUs        display time, relative to the first timestamp of the recording
 * @param durationUs    length of the recording, or -1 while unknown
 * @param playing       whether playback runs
 * @param atEnd         whether the end of the recording was reached
 * @param inputRate     events per second of recording time entering the chain, recently
 * @param lagUs         how far playback is behind the wall clock at the chosen speed (0 when keeping up)
 * @param stages        per-filter statistics, in chain order
 * @param overlays      result drawings, in drawing order
 * @param message       a problem to show (reader error), or null
 */
record Snapshot(BufferedImage image, String file, String format, long timeUs, long durationUs, boolean playing,
                boolean atEnd, double inputRate, long lagUs, List<StageStat> stages, List<ResultStore.Overlay> overlays,
                String message) {

    /** One filter's counters for the status bar. */
    record StageStat(String label, boolean enabled, long eventsIn, long eventsOut, double outRate, double throughput) { }

    static Snapshot empty() {
        return new Snapshot(null, "", "", 0, -1, false, false, 0, 0, List.of(), List.of(), null);
    }
}
