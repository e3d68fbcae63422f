package io.aerkit.lines;

import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;

import java.util.Arrays;

/**
 * The level-line pixel map: for every pixel with buffered events, the number of its events in the
 * buffer, the time of its latest event, its level-line orientation as a doubled-angle unit vector
 * (cos 2ω, sin 2ω) and the support region it belongs to. Members of one support are chained in a
 * doubly linked list through {@link #next(int)}/{@link #prev(int)}, so a support can visit its pixels
 * without a per-support collection.
 *
 * <p>Orientations are stored doubled because a line's orientation is defined modulo 180°: the
 * angle difference test |ω₁ − ω₂| ≤ ρ (mod 180°) becomes the dot product
 * cos 2ω₁·cos 2ω₂ + sin 2ω₁·sin 2ω₂ ≥ cos 2ρ, with no trigonometry per event.
 *
 * <p>Flat arrays indexed {@code y * width + x}. Not thread-safe.
 */
public final class LevelLineMap {
    /** Label of a pixel in no support. */
    public static final int NONE = -1;

    final int width;
    final int height;
    /** {@link #row}'s multiplier ⌈2^rowShift / width⌉ and shift. */
    private final long rowMul;
    private final int rowShift;
    /**
     * Time of the pixel's event its region's moments hold, µs: equal to {@link #timeUs(int)} except
     * for a member whose re-firing is pending ({@link #DIRTY}; see {@link ElisedDetector}).
     */
    final long[] accountedUs;
    /**
     * Per pixel, one 32-byte group of {@value #CELL} ints, so the per-event path finds all of a
     * pixel's state in one cache line instead of one line per array: the packed state (bit 0
     * the polarity of the latest event (1 ON), bit 1 "has an angle", bit 2 DIRTY, bits 3.. the number of its
     * events in the buffer), the support label, cos 2ω and sin 2ω of the level line, the
     * pixel's weight in its region's moments and the weight of a pending re-firing (float bits,
     * valid while DIRTY), and the time of its latest event (µs, low and high int).
     */
    final int[] cell;
    /**
     * Per pixel, whether it can be a clustering neighbour, derived from its {@link #STATE}: bit 0
     * ({@link #OPEN_ON}) when it has buffered events, an angle and an ON latest event, bit 1
     * ({@link #OPEN_OFF}) the same with an OFF one, else 0. A byte per pixel beside the 32-byte
     * cells: the clustering test reads the 8 neighbours' bytes (on a 1280×720 sensor, 0.9 MB
     * instead of 29 MB of cells, most of them read at random) and only the cells of the
     * neighbours it marks. Every write that can change those three parts of a state must set the
     * byte too (the per-event paths write the value they know directly; {@link #syncOpen}
     * derives it from the state); {@link #openConsistent} checks it.
     */
    final byte[] open;
    static final int OPEN_ON = 1, OPEN_OFF = 2;

    /** open[p] from the state: the per-pixel rule of {@link #open}. */
    static byte openOf(int state) {
        return state >= COUNT_ONE && (state & HAS_ANGLE) != 0 ? (byte) ((state & POLARITY) != 0 ? OPEN_ON : OPEN_OFF) : 0;
    }

    void syncOpen(int p) { open[p] = openOf(cell[CELL * p + STATE]); }

    /** True when every pixel's open byte agrees with its state (for tests). */
    boolean openConsistent() {
        for (int p = 0; p < open.length; p++) if (open[p] != openOf(cell[CELL * p + STATE])) return false;
        return true;
    }

    /** Per pixel, the next and the previous member of its support's list (only membership changes use them). */
    final int[] links;

    static final int CELL = 8;
    static final int STATE = 0, LABEL = 1, C2 = 2, S2 = 3, W = 4, PENDING_W = 5, TIME_LO = 6, TIME_HI = 7;

    static final int POLARITY = 1;
    static final int HAS_ANGLE = 2;
    /** A member fired again and its region's moments do not hold that yet (pending re-time). */
    static final int DIRTY_BIT = 2;
    static final int DIRTY = 1 << DIRTY_BIT;
    static final int COUNT_ONE = 8;

    public LevelLineMap(int width, int height) {
        this.width = width;
        this.height = height;
        int n = width * height;
        // p / width as a multiply and a shift (the walks over members divide per pixel, and an
        // integer division costs several times a multiply). Exact for 0 ≤ p < n: with
        // 2^s > 2·n·width and M = ⌈2^s / width⌉ = (2^s + e) / width, 0 ≤ e < width, p·M / 2^s =
        // p / width + p·e / (width·2^s), and p·e < n·width < 2^s / 2 keeps the floor; p·M <
        // n·(4·n·width / width + 1) < 2^63 for n ≤ 2^30 (any sensor of at most 32767×32767)
        rowShift = rowShiftFor(n, width);
        rowMul = rowMulFor(rowShift, width);
        links = new int[2 * n];
        accountedUs = new long[n];
        cell = new int[CELL * n];
        open = new byte[n];
        clear();
    }

    public void clear() {
        Arrays.fill(cell, 0);
        for (int i = 0; i < cell.length; i += CELL) {
            cell[i + LABEL] = NONE;
        }
        Arrays.fill(links, NONE);
        Arrays.fill(open, (byte) 0);
    }

    /** Writes every pixel's cell, links and accounted time. */
    void saveState(StateWriter out) {
        out.i32(width).i32(height).ints(cell).ints(links).longs(accountedUs);
    }

    void restoreState(StateReader in) {
        int w = in.i32(), h = in.i32();
        if (w != width || h != height)
            throw new IllegalStateException("pixel map state of a " + w + "×" + h + " sensor, this one is " + width + "×" + height);
        in.ints(cell);
        in.ints(links);
        in.longs(accountedUs);
        for (int p = 0; p < open.length; p++) syncOpen(p);
    }

    int state(int p) { return cell[CELL * p + STATE]; }
    void setLabel(int p, int l) { cell[CELL * p + LABEL] = l; }
    float c2(int p) { return Float.intBitsToFloat(cell[CELL * p + C2]); }
    float s2(int p) { return Float.intBitsToFloat(cell[CELL * p + S2]); }
    float weight(int p) { return Float.intBitsToFloat(cell[CELL * p + W]); }
    void setOrientation(int p, float c2, float s2) {
        cell[CELL * p + C2] = Float.floatToRawIntBits(c2);
        cell[CELL * p + S2] = Float.floatToRawIntBits(s2);
    }
    int next(int p) { return links[2 * p]; }
    void setNext(int p, int q) { links[2 * p] = q; }
    int prev(int p) { return links[2 * p + 1]; }
    void setPrev(int p, int q) { links[2 * p + 1] = q; }
    /** Sets the time of the pixel's latest event. */
    void setTime(int p, long tUs) {
        int c = CELL * p;
        cell[c + TIME_LO] = (int) tUs;
        cell[c + TIME_HI] = (int) (tUs >>> 32);
    }

    public int width() { return width; }
    /** {@link #row}'s shift for n pixels of rows of {@code width} (package-private for its test). */
    static int rowShiftFor(long n, int width) { return 1 + (64 - Long.numberOfLeadingZeros(n * width)); }
    /** {@link #row}'s multiplier for that shift. */
    static long rowMulFor(int shift, int width) { return ((1L << shift) + width - 1) / width; }
    /** The row of pixel index p (0 ≤ p < width·height): p / width, exactly, without a division. */
    int row(int p) { return (int) ((p * rowMul) >>> rowShift); }
    public int height() { return height; }
    public int count(int pixel) { return state(pixel) >>> 3; }
    /** Time of the pixel's latest event, µs. */
    public long timeUs(int pixel) {
        int c = CELL * pixel;
        return ((long) cell[c + TIME_HI] << 32) | (cell[c + TIME_LO] & 0xFFFFFFFFL);
    }
    public int label(int pixel) { return cell[CELL * pixel + LABEL]; }
    public boolean hasAngle(int pixel) { return (state(pixel) & HAS_ANGLE) != 0; }

    /** Polarity of the pixel's latest event. */
    public boolean on(int pixel) { return (state(pixel) & POLARITY) != 0; }

    /** Level-line orientation of a pixel in degrees, in [0, 180), or NaN without one. */
    public double angleDeg(int pixel) {
        if (!hasAngle(pixel)) return Double.NaN;
        double a = Math.toDegrees(0.5 * StrictMath.atan2(s2(pixel), c2(pixel)));
        return a < 0 ? a + 180 : a;
    }

    /**
     * Sets a pixel's level-line orientation from the time gradient (gx, gy): the level line is
     * perpendicular to the gradient, so its doubled angle is the gradient's plus 180°.
     *
     * @return false (and the pixel without angle) when the gradient is zero
     */
    boolean setAngleFromGradient(int pixel, double gx, double gy) {
        double r2 = gx * gx + gy * gy;
        if (!(r2 > 0)) {
            cell[CELL * pixel + STATE] &= ~HAS_ANGLE;
            // the caller (ElisedEventPath.tail) has cleared it already; set here as well so that
            // this method leaves the byte right on its own (no test can see this write)
            open[pixel] = 0;
            return false;
        }
        double inv = 1 / r2;
        setOrientation(pixel, (float) ((gy * gy - gx * gx) * inv), (float) (-2 * gx * gy * inv));
        cell[CELL * pixel + STATE] |= HAS_ANGLE;
        syncOpen(pixel);
        return true;
    }
}
