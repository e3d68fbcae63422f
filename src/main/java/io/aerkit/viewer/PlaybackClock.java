package io.aerkit.viewer;

/**
 * Maps recording time to wall-clock time at a playback speed: recording time {@code t} is due
 * {@code (t − anchor) / speed} after the wall-clock anchor. Tracks how far playback is behind,
 * the largest lag, and stalls (more than 1 s behind, after which the clock restarts from where
 * playback is instead of racing to catch up). Used by the playback thread; the statistics may be
 * read from any thread.
 */
final class PlaybackClock {
    private static final long STALL_NANOS = 1_000_000_000L;
    private long anchorWallNanos = System.nanoTime();
    private long anchorRecUs;
    private volatile long lagUs;
    private volatile long maxLagUs;
    private volatile long stalls;

    /** Anchors recording time {@code recUs} to now (play, seek, speed change). */
    void restart(long recUs) {
        anchorWallNanos = System.nanoTime();
        anchorRecUs = recUs;
        lagUs = 0;
    }

    void clearStatistics() {
        maxLagUs = 0;
        stalls = 0;
    }

    /**
     * Nanoseconds until recording time {@code recUs} is due at {@code speed} (≤ 0: due or late);
     * infinite speed is always due.
     */
    long untilDue(long recUs, double speed) {
        if (Double.isInfinite(speed)) {
            lagUs = 0;
            return 0;
        }
        long late = System.nanoTime() - (anchorWallNanos + (long) ((recUs - anchorRecUs) * 1000.0 / speed));
        lagUs = Math.max(0, late / 1000);
        maxLagUs = Math.max(maxLagUs, lagUs);
        if (late > STALL_NANOS) {
            stalls++;
            restart(recUs);
        }
        return -late;
    }

    long lagUs() { return lagUs; }
    long maxLagUs() { return maxLagUs; }
    long stalls() { return stalls; }
}
