package io.aerkit.filters;

import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.EventFilter;
import io.aerkit.sim.Scene;
import io.aerkit.sim.Scenes;
import io.aerkit.sim.Simulator;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;

/**
 * A generator scene (events only) with injected events of known origin: flickering lamps and hot
 * pixels, each event labelled, so a filter's removals can be scored exactly.
 */
final class LabelledStream {
    static final byte SCENE = 0;
    static final byte LAMP = 1;
    static final byte HOT = 2;

    final SensorGeometry geometry;
    final EventPacket events;
    final byte[] labels;

    private LabelledStream(SensorGeometry g, EventPacket events, byte[] labels) {
        this.geometry = g;
        this.events = events;
        this.labels = labels;
    }

    /** Builds injected events, then merges them into a scene's stream in time order. */
    static final class Builder {
        private final List<long[]> injected = new ArrayList<>();   // {t, x, y, on, label}
        private final Random rnd;
        private final SensorGeometry g;
        private final long durationUs;
        private final String sceneName;

        Builder(String sceneName, long durationUs, long seed) {
            this.sceneName = sceneName;
            this.durationUs = durationUs;
            this.rnd = new Random(seed);
            this.g = Scenes.create(sceneName).defaultGeometry();
        }

        /**
         * A lamp over the rectangle, blinking at {@code freqHz}: bright most of the period, a sharp
         * dip once per period. Each pixel gives an OFF burst of 2–4 events within 0.3 ms at the dip
         * (pixel jitter up to 0.2 ms), then 2–4 ON events over the next 1–4 ms as the light recovers.
         */
        Builder lamp(int x0, int y0, int w, int h, double freqHz, long phaseUs) {
            double period = 1e6 / freqHz;
            for (int y = y0; y < y0 + h; y++) {
                for (int x = x0; x < x0 + w; x++) {
                    long jitter = rnd.nextInt(200);
                    for (int k = 0; ; k++) {
                        long dip = phaseUs + Math.round(k * period) + jitter;
                        if (dip >= durationUs) break;
                        int off = 2 + rnd.nextInt(3);
                        for (int i = 0; i < off; i++) add(dip + rnd.nextInt(300), x, y, false, LAMP);
                        int on = 2 + rnd.nextInt(3);
                        for (int i = 0; i < on; i++) add(dip + 1000 + rnd.nextInt(3000), x, y, true, LAMP);
                    }
                }
            }
            return this;
        }

        /** A hot pixel firing at random (Poisson) at {@code rateHz}, random polarity, the whole stream. */
        Builder hotPixel(int x, int y, double rateHz) {
            double t = -Math.log(1 - rnd.nextDouble()) * 1e6 / rateHz;
            while (t < durationUs) {
                add((long) t, x, y, rnd.nextBoolean(), HOT);
                t += -Math.log(1 - rnd.nextDouble()) * 1e6 / rateHz;
            }
            return this;
        }

        private void add(long t, int x, int y, boolean on, byte label) {
            if (t >= 0 && t < durationUs) injected.add(new long[]{t, x, y, on ? 1 : 0, label});
        }

        LabelledStream build() {
            Scene scene = Scenes.create(sceneName);
            Simulator sim = new Simulator(scene);
            sim.parameters().set("frameRateHz", "0");
            sim.parameters().set("imuRateHz", "0");
            sim.start(null, durationUs);
            EventPacket base = new EventPacket(1 << 16);
            Batch b = new Batch();
            while (sim.next(b)) base.addAll(b.events());
            // stable sort: injected events at equal times keep their order, and follow the scene's
            injected.sort((a, c) -> Long.compare(a[0], c[0]));
            int n = base.size() + injected.size();
            EventPacket all = new EventPacket(n + 1);
            byte[] labels = new byte[n];
            int i = 0;
            int j = 0;
            while (i < base.size() || j < injected.size()) {
                if (j == injected.size() || (i < base.size() && base.t(i) <= injected.get(j)[0])) {
                    labels[all.size()] = SCENE;
                    all.addFrom(base, i++);
                } else {
                    long[] e = injected.get(j++);
                    labels[all.size()] = (byte) e[4];
                    all.add(e[0], (int) e[1], (int) e[2], e[3] != 0);
                }
            }
            return new LabelledStream(g, all, labels);
        }
    }

    /**
     * Runs the filter (initialised here) over the stream in packets of {@code packet} events and
     * returns, per input event, whether it passed; the filter must pass a subsequence of its input.
     */
    boolean[] passed(EventFilter f, int packet) {
        f.initialize(geometry);
        boolean[] pass = new boolean[events.size()];
        for (int from = 0; from < events.size(); from += packet) {
            int to = Math.min(events.size(), from + packet);
            EventPacket in = events.slice(from, to);
            EventPacket out = f.filterPacket(in);
            int k = 0;
            for (int i = 0; i < in.size() && k < out.size(); i++) {
                if (in.t(i) == out.t(k) && in.x(i) == out.x(k) && in.y(i) == out.y(k) && in.on(i) == out.on(k)) {
                    pass[from + i] = true;
                    k++;
                }
            }
            if (k != out.size()) throw new AssertionError(f.name() + " passed events that are not a subsequence of its input");
        }
        return pass;
    }

    /** Fraction of the events with this label, at or after {@code fromUs}, that did not pass. */
    double removed(boolean[] pass, byte label, long fromUs) {
        long n = 0;
        long r = 0;
        for (int i = 0; i < labels.length; i++) {
            if (labels[i] != label || events.t(i) < fromUs) continue;
            n++;
            if (!pass[i]) r++;
        }
        if (n == 0) throw new AssertionError("no events labelled " + label + " from " + fromUs + " µs");
        return (double) r / n;
    }

    long count(byte label) {
        long n = 0;
        for (byte l : labels) if (l == label) n++;
        return n;
    }

    @Override
    public String toString() {
        return events.size() + " events: " + Arrays.toString(new long[]{count(SCENE), count(LAMP), count(HOT)}) + " scene/lamp/hot";
    }
}
