package io.aerkit.lines;

/**
 * ELiSeD's settings, with every default written here once (as BoofCV's {@code Config} classes
 * do): {@link ElisedDetector} starts from {@code new ElisedConfig()}, the filters' parameter
 * descriptors ({@code DetectorParameters}, {@link ElisedFilter}, {@link SupportRegionsFilter},
 * {@link OrientationFilter}'s Sobel settings) take their defaults from it, and ElisedConfigTest
 * checks the tables of docs/elised.md against those descriptors. A plain mutable holder: set the
 * fields, then {@link ElisedDetector#configure} (the buffer size is fixed at construction).
 */
public final class ElisedConfig {
    /** Events in the count-based buffer (paper 2500–8000, jAER 8000). */
    public int bufferSize = 8000;
    /**
     * The buffer holds at least one event per this many pixels of the sensor: the buffer is
     * max(bufferSize, width·height / pixelsPerBufferedEvent) events (aerkit; 0: bufferSize
     * alone). The paper's 8000 events were for a 128×128 sensor; on a 1280×720 one they are
     * 0.3 ms of a street scene, too few for any region to reach minSupport. With 32 the buffer
     * is 8000 events up to 256,000 pixels (DVS128, DAVIS240/346, 320×240 unchanged), 9600 on
     * 640×480 and 28,800 on 1280×720.
     */
    public int pixelsPerBufferedEvent = 32;

    /** The buffer size these settings give on a width × height sensor. */
    public static int bufferSizeFor(int bufferSize, int pixelsPerBufferedEvent, int width, int height) {
        if (pixelsPerBufferedEvent <= 0) return bufferSize;
        long bySensor = (long) width * height / pixelsPerBufferedEvent;
        return (int) Math.min(4_000_000, Math.max(bufferSize, bySensor));
    }
    /** ρ, the angle tolerance for joining a neighbour or a region, degrees (paper 23, jAER 22.5). */
    public double toleranceDeg = 22.5;
    /** Sobel kernel for the level-line angle: 3 (paper) or 5 (jAER). */
    public int sobelSize = 3;
    /** Neighbours older than this are ignored in the gradient, µs (jAER 40 ms). */
    public long maxAgeUs = 40_000;
    /**
     * A member leaves its region when its latest event is older than half this before the mean
     * time of the region's members (a region spans about this much time), and a buffered pixel
     * this much older than an event is no candidate of its clustering, µs (aerkit; 0: never).
     * Bounds a region to the edge's recent path when the
     * count-based buffer spans far longer (a slow edge: 8000 events are most of a second at
     * 10 k events/s), and keeps a region whose edge has stopped (no newer event) as it is.
     */
    public long memberAgeUs = 250_000;
    /**
     * A pixel gets no level-line angle when the time surface around it is flatter than this,
     * µs/px (aerkit; 0: off): its neighbours fired at almost the same time, as a flickering
     * lamp's pixels do at each dip. The default, 50 µs/px, is an edge crossing 20,000 px/s.
     */
    public double minSlownessUsPerPx = 50;
    /** Candidate neighbours needed to found a region. */
    public int minNeighbours = 2;
    /** Pixels a region needs before it is reported. */
    public int minSupport = 10;
    /** Regions wider than this are split along their line, px (the paper's 15 for the plain fit). */
    public double widthToSplitPx = 4;
    /** True (aerkit's clustering): polarity-aware, guarded and collinear merges; false: the paper's. */
    public boolean guardedMerges = true;
    /** True: the lag-compensated segment fit; false: the paper's plain moment fit. */
    public boolean compensated = true;
    /** "On one line" distance of two regions, px (jAER maxDistance). */
    public double mergeDistancePx = 3.5;
    /** Largest gap along the line for the collinear merge, px (0: never). */
    public double mergeGapPx = 6;
    /** Event time between two snapshots of the {@code elised} filter, µs. */
    public long snapshotUs = 1000;

    /**
     * The defaults of the {@code support-regions} filter: the paper's split width on the plain
     * (buffer) width, 5 ms snapshots, and the paper's membership (the whole buffer, every
     * non-zero gradient).
     */
    public static ElisedConfig supportRegions() {
        ElisedConfig c = new ElisedConfig();
        c.memberAgeUs = 0;
        c.minSlownessUsPerPx = 0;
        c.widthToSplitPx = 15;
        c.compensated = false;
        c.snapshotUs = 5000;
        return c;
    }
}
