package io.aerkit.sim;

import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;

import java.util.Arrays;
import java.util.SplittableRandom;

/**
 * The ESIM pixel model (Rebecq et al. 2018, as summarised in anchors §7): each pixel keeps the log
 * intensity L = log(ε + I) of the last sample and a reference level; between two samples L moves
 * linearly, and an event fires at every crossing of reference ± C, at the linearly interpolated
 * time, after which the reference moves by C. Thresholds are per pixel, drawn once from N(C, σ) for
 * ON and OFF separately (clamped to at least 0.01). An event within {@code refractoryUs} of the
 * pixel's previous emitted event is dropped (counted as "refractory") but the reference still
 * moves, as on a real pixel that was blind for a while. Background noise events arrive as a
 * Poisson process of {@code noiseRateHz} per pixel, at uniformly random pixels with random
 * polarity; they do not touch the reference, so a static scene yields exactly that rate.
 *
 * <p>Events of one sample interval are collected and then sorted by (time, pixel index), so the
 * output is non-decreasing in time and deterministic. Nothing is allocated per event: the scratch
 * arrays grow geometrically and are reused. Not thread-safe.
 */
public final class EventModel {
    private final int width;
    private final int pixels;
    private final double epsilon;
    private final long refractoryUs;
    private final double noiseMeanGapUs;
    private final float[] lastI;
    private final float[] lastL;
    private final float[] ref;
    private final float[] cOn;
    private final float[] cOff;
    private final long[] lastEventUs;
    private final SplittableRandom noiseRng;
    private double nextNoiseUs;
    private final DropCounts drops = new DropCounts();
    private long emitted;

    // per-interval scratch, reused
    private long[] sT = new long[4096];
    private int[] sPix = new int[4096];
    private byte[] sP = new byte[4096];
    private long[] sKey = new long[4096];
    private int n;
    private double tLo;
    private double tHi;

    /**
     * @param threshold   nominal contrast threshold C (log units), for ON and OFF
     * @param sigma       standard deviation of the per-pixel thresholds
     * @param refractoryUs minimum time between two emitted events of a pixel
     * @param noiseRateHz background events per pixel per second
     * @param epsilon     offset ε of the log, in the scene's linear intensity units
     * @param seed        seeds thresholds and noise
     */
    public EventModel(int width, int height, double threshold, double sigma, long refractoryUs,
                      double noiseRateHz, double epsilon, long seed) {
        this.width = width;
        this.pixels = width * height;
        this.epsilon = epsilon;
        this.refractoryUs = refractoryUs;
        lastI = new float[pixels];
        lastL = new float[pixels];
        ref = new float[pixels];
        cOn = new float[pixels];
        cOff = new float[pixels];
        lastEventUs = new long[pixels];
        SplittableRandom rng = new SplittableRandom(seed);
        for (int i = 0; i < pixels; i++) {
            cOn[i] = (float) Math.max(0.01, threshold + sigma * gaussian(rng));
            cOff[i] = (float) Math.max(0.01, threshold + sigma * gaussian(rng));
        }
        noiseRng = rng.split();
        double totalRate = noiseRateHz * pixels;
        noiseMeanGapUs = totalRate > 0 ? 1e6 / totalRate : Double.POSITIVE_INFINITY;
        nextNoiseUs = nextGap();
    }

    /**
     * A standard normal deviate by Box–Muller, written out so that the deviates are fixed by this
     * code rather than by the JDK's nextGaussian algorithm, which may change between releases.
     */
    static double gaussian(SplittableRandom r) {
        double u = 1 - r.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * r.nextDouble());
    }

    private double nextGap() {
        return Double.isInfinite(noiseMeanGapUs) ? Double.POSITIVE_INFINITY : -Math.log(1 - noiseRng.nextDouble()) * noiseMeanGapUs;
    }

    /** Sets every pixel's state (sample and reference) from the first image. */
    public void start(float[] image) {
        for (int i = 0; i < pixels; i++) {
            lastI[i] = image[i];
            lastL[i] = (float) Math.log(epsilon + image[i]);
            ref[i] = lastL[i];
        }
        Arrays.fill(lastEventUs, Long.MIN_VALUE / 2);
    }

    /**
     * Advances from the previous sample at {@code t0Us} to {@code image} sampled at {@code t1Us},
     * appending the interval's events to {@code out} in time order; when {@code labels} is not null
     * it also appends each event's label (from {@code scene.label}) in the same order.
     */
    public void step(double t0Us, double t1Us, float[] image, EventPacket out, Scene scene, EventLabels labels) {
        n = 0;
        tLo = t0Us;
        tHi = t1Us;
        double dt = t1Us - t0Us;
        for (int i = 0; i < pixels; i++) {
            float ib = image[i];
            if (ib == lastI[i]) continue;
            float la = lastL[i];
            float lb = (float) Math.log(epsilon + ib);
            lastI[i] = ib;
            lastL[i] = lb;
            float r = ref[i];
            if (lb - r >= cOn[i]) {
                float c = cOn[i];
                double inv = dt / (lb - la);
                while (lb - r >= c) {
                    r += c;
                    emit(i, t0Us + (r - la) * inv, (byte) 1);
                }
            } else if (r - lb >= cOff[i]) {
                float c = cOff[i];
                double inv = dt / (lb - la);
                while (r - lb >= c) {
                    r -= c;
                    emit(i, t0Us + (r - la) * inv, (byte) 0);
                }
            }
            ref[i] = r;
        }
        while (nextNoiseUs < t1Us) {
            if (nextNoiseUs >= t0Us) {
                int pix = noiseRng.nextInt(pixels);
                push(pix, (long) Math.floor(nextNoiseUs), (byte) (noiseRng.nextBoolean() ? 1 : 0));
            }
            nextNoiseUs += nextGap();
        }
        flush(Math.floor(t0Us), out, scene, labels);
    }

    private void emit(int pix, double tUs, byte polarity) {
        // float rounding of the levels may put a crossing a hair outside the interval
        long t = (long) Math.floor(Math.max(tLo, Math.min(tHi, tUs)));
        if (t - lastEventUs[pix] < refractoryUs) {
            drops.increment("refractory");
            return;
        }
        lastEventUs[pix] = t;
        push(pix, t, polarity);
    }

    private void push(int pix, long t, byte polarity) {
        if (n == sT.length) {
            int cap = n * 2;
            sT = Arrays.copyOf(sT, cap);
            sPix = Arrays.copyOf(sPix, cap);
            sP = Arrays.copyOf(sP, cap);
            sKey = new long[cap];
        }
        sT[n] = t;
        sPix[n] = pix;
        sP[n] = polarity;
        n++;
    }

    private void flush(double base, EventPacket out, Scene scene, EventLabels labels) {
        long b = (long) base;
        for (int k = 0; k < n; k++) sKey[k] = ((sT[k] - b) << 32) | k;
        // keys are (time offset, arrival index); arrival is pixel order, so ties are deterministic
        Arrays.sort(sKey, 0, n);
        int size = out.size();
        out.ensureCapacity(size + n);
        long[] ot = out.timestamps();
        short[] ox = out.xs();
        short[] oy = out.ys();
        byte[] op = out.polarities();
        int o = out.offset() + size;
        for (int k = 0; k < n; k++) {
            int j = (int) sKey[k];
            int pix = sPix[j];
            ot[o] = sT[j];
            ox[o] = (short) (pix % width);
            oy[o] = (short) (pix / width);
            op[o] = sP[j];
            o++;
            if (labels != null) labels.add(scene.label(pix));
        }
        out.setSize(size + n);
        emitted += n;
    }

    /** Events dropped so far, by reason ("refractory"). */
    public DropCounts dropped() { return drops; }

    /** Events emitted so far (signal and noise). */
    public long emitted() { return emitted; }

    /** ON threshold of pixel {@code y*width+x} (log units). */
    public float thresholdOn(int pixel) { return cOn[pixel]; }

    /** OFF threshold of pixel {@code y*width+x} (log units). */
    public float thresholdOff(int pixel) { return cOff[pixel]; }
}
