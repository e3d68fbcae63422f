package io.aerkit.io.aedat2;

import io.aerkit.event.DropCounts;
import io.aerkit.event.Frame;

/**
 * Assembles DAVIS APS samples (one reset read and one signal read per pixel) into frames:
 * pixel = reset − signal, clamped to the ADC's 10 bits and scaled by 64 to fill a 16-bit frame.
 *
 * <p>A frame ends when every pixel has both reads. A reset read for a pixel already reset in the
 * current frame starts a new frame (each pixel is reset once per frame in both global and rolling
 * shutter), so no corner of the readout order has to be assumed; an unfinished frame is then
 * counted as {@code aps_incomplete_frame}. Exposure: when all reset reads precede the first signal
 * read (global shutter) it runs from the last reset read to the first signal read, as jAER marks
 * it; otherwise (rolling shutter) from the first reset read to the last signal read.
 */
final class ApsFrameAssembler {
    private final int width;
    private final int height;
    private final int[] reset;
    private final int[] signal;
    /** Frame generation in which each pixel got its reset / signal read (avoids clearing per frame). */
    private final int[] resetGen;
    private final int[] signalGen;
    private int gen = 1;
    private int nReset;
    private int nSignal;
    private boolean started;
    private long firstResetT;
    private long lastResetT;
    private long firstSignalT;
    private boolean resetsBeforeSignal;

    ApsFrameAssembler(int width, int height) {
        this.width = width;
        this.height = height;
        int n = width * height;
        reset = new int[n];
        signal = new int[n];
        resetGen = new int[n];
        signalGen = new int[n];
    }

    /** Forgets a frame in progress (after a seek) without counting it. */
    void clear() {
        started = false;
        nReset = nSignal = 0;
        gen++;
    }

    /** Counts a frame in progress at the end of the file. */
    void finish(DropCounts drops, boolean count) {
        if (started && count) drops.increment("aps_incomplete_frame");
        clear();
    }

    /**
     * One APS sample at pixel (x, y) (already oriented); {@code signalRead} false for a reset read.
     * Returns the frame this sample completed, or null.
     */
    Frame sample(int x, int y, boolean signalRead, int adc, long t, DropCounts drops, boolean count) {
        if (x < 0 || y < 0 || x >= width || y >= height) {
            if (count) drops.increment("aps_outside_sensor");
            return null;
        }
        int i = y * width + x;
        if (!signalRead) {
            if (started && resetGen[i] == gen) {
                if (count) drops.increment("aps_incomplete_frame");
                clear();
            }
            if (!started) {
                started = true;
                firstResetT = t;
                resetsBeforeSignal = true;
            }
            resetGen[i] = gen;
            reset[i] = adc;
            lastResetT = t;
            nReset++;
            return null;
        }
        if (!started || resetGen[i] != gen || signalGen[i] == gen) {
            if (count) drops.increment("aps_signal_without_reset");
            return null;
        }
        if (nSignal == 0) {
            firstSignalT = t;
            resetsBeforeSignal = nReset == reset.length;
        }
        signalGen[i] = gen;
        signal[i] = adc;
        nSignal++;
        if (nSignal == signal.length) {
            short[] px = new short[signal.length];
            for (int k = 0; k < px.length; k++) {
                int v = reset[k] - signal[k];
                v = v < 0 ? 0 : Math.min(v, 1023);
                px[k] = (short) (v << 6);
            }
            long es = resetsBeforeSignal ? lastResetT : firstResetT;
            long ee = resetsBeforeSignal ? firstSignalT : t;
            clear();
            return Frame.of16Bit(es, Math.max(es, ee), width, height, 1, 0, 0, px);
        }
        return null;
    }
}
