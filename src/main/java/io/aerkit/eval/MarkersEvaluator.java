package io.aerkit.eval;

import io.aerkit.marker.MarkerDetections;
import io.aerkit.marker.MarkerPackets;
import io.aerkit.sim.MarkerTruth;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Scores decoded markers against a generator's marker truth, packet by packet.
 *
 * <p>A packet {@code [t_start, t_end)} is <em>fully visible</em> when the marker is wholly inside
 * the sensor at its start, middle and end. A pass is a run of consecutive fully visible packets
 * (the marker scene crosses the sensor one way, leaves, and re-enters: each crossing is one run).
 * A pass is detected when any of its packets decodes the true dictionary and id; the packet
 * detection rate is over the fully visible packets. A false id is any detection (in any packet) of
 * another id or dictionary. The corner error of a correct detection in a fully visible packet is
 * the mean distance of its four corners from the truth's at the packet's middle (both in the
 * generator's convention, pixel centres at integers; corner i to corner i, so a wrong rotation shows).
 */
public final class MarkersEvaluator {
    private long packets;
    private long visiblePackets;
    private long detectedPackets;
    private int passes;
    private int passesDetected;
    private boolean inPass;
    private boolean passHit;
    private long lastEndUs = Long.MIN_VALUE;
    private long detections;
    private long falseIds;
    private long cornerCount;
    private double cornerSum;
    private double cornerMax;
    private final Map<String, Long> falseById = new LinkedHashMap<>();

    /** Scores one packet and the detections in it ({@code null} or empty: none). */
    public void add(MarkerPackets p, MarkerDetections d, MarkerTruth truth) {
        packets++;
        long t0 = p.startUs();
        long t1 = p.endUs();
        double mid = 0.5 * (t0 + t1);
        boolean visible = truth.fullyVisibleAt(t0) && truth.fullyVisibleAt(mid) && truth.fullyVisibleAt(t1);
        boolean contiguous = lastEndUs != Long.MIN_VALUE && visibleBetween(truth, lastEndUs, t0);
        lastEndUs = t1;
        if (visible && !(inPass && contiguous)) closeAndOpenPass();
        if (!visible && inPass) closePass();
        boolean hit = false;
        if (d != null) {
            double[] truthCorners = truth.cornersAt(mid);
            for (MarkerDetections.Marker m : d.markers()) {
                detections++;
                if (m.id() != truth.markerId() || !m.dictionary().equals(truth.dictionary())) {
                    falseIds++;
                    falseById.merge(m.dictionary() + "#" + m.id(), 1L, Long::sum);
                    continue;
                }
                if (!visible) continue;
                hit = true;
                double e = 0;
                double[] c = m.corners();
                for (int k = 0; k < 4; k++) e += Math.hypot(c[2 * k] - truthCorners[2 * k], c[2 * k + 1] - truthCorners[2 * k + 1]);
                e /= 4;
                cornerCount++;
                cornerSum += e;
                cornerMax = Math.max(cornerMax, e);
            }
        }
        if (visible) {
            visiblePackets++;
            if (hit) {
                detectedPackets++;
                passHit = true;
            }
        }
    }

    /** True when the marker stays fully visible from {@code a} to {@code b} (checked every 500 µs), so one pass goes on across a gap between packets (frames). */
    private static boolean visibleBetween(MarkerTruth truth, long a, long b) {
        for (long t = a; t < b; t += 500) if (!truth.fullyVisibleAt(t)) return false;
        return truth.fullyVisibleAt(b);
    }

    private void closeAndOpenPass() {
        if (inPass) closePass();
        inPass = true;
        passHit = false;
        passes++;
    }

    private void closePass() {
        if (passHit) passesDetected++;
        inPass = false;
        passHit = false;
    }

    /** Scores every packet, joining the detections to them by {@code t_us == t_end_us}. */
    public static MarkersEvaluator score(List<MarkerPackets> packets, List<MarkerDetections> detections, MarkerTruth truth) {
        Map<Long, MarkerDetections> byEnd = new HashMap<>();
        for (MarkerDetections d : detections) {
            MarkerDetections prev = byEnd.get(d.timeUs());
            if (prev != null) {
                List<MarkerDetections.Marker> all = new ArrayList<>(prev.markers());
                all.addAll(d.markers());
                d = new MarkerDetections(d.timeUs(), all);
            }
            byEnd.put(d.timeUs(), d);
        }
        MarkersEvaluator e = new MarkersEvaluator();
        for (MarkerPackets p : packets) e.add(p, byEnd.remove(p.endUs()), truth);
        if (!byEnd.isEmpty()) {
            throw new IllegalArgumentException(byEnd.size() + " detection time(s) match no packet's t_end_us, e.g. "
                    + byEnd.keySet().iterator().next());
        }
        return e;
    }

    public long packets() { return packets; }
    public long visiblePackets() { return visiblePackets; }
    public long detectedPackets() { return detectedPackets; }
    /** Passes, counting one still open at the end. */
    public int passes() { return passes; }
    public int passesDetected() { return passesDetected + (inPass && passHit ? 1 : 0); }
    public double passRate() { return passes == 0 ? Double.NaN : (double) passesDetected() / passes; }
    public double packetRate() { return visiblePackets == 0 ? Double.NaN : (double) detectedPackets / visiblePackets; }
    public long detections() { return detections; }
    public long falseIds() { return falseIds; }
    public double meanCornerErrorPx() { return cornerCount == 0 ? Double.NaN : cornerSum / cornerCount; }
    public double maxCornerErrorPx() { return cornerCount == 0 ? Double.NaN : cornerMax; }

    /** The figures as a JSON-ready map. */
    public Map<String, Object> report() {
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("packets", packets);
        r.put("visible_packets", visiblePackets);
        r.put("detected_packets", detectedPackets);
        r.put("packet_detection_rate", packetRate());
        r.put("passes", (long) passes());
        r.put("passes_detected", (long) passesDetected());
        r.put("pass_detection_rate", passRate());
        r.put("detections", detections);
        r.put("false_ids", falseIds);
        r.put("false_ids_by_marker", new LinkedHashMap<>(falseById));
        r.put("corner_error_mean_px", meanCornerErrorPx());
        r.put("corner_error_max_px", maxCornerErrorPx());
        return r;
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "passes %d/%d, packets %d/%d (%.1f %%), false ids %d, corner error mean %.3f max %.3f px",
                passesDetected(), passes(), detectedPackets, visiblePackets, 100 * packetRate(), falseIds, meanCornerErrorPx(), maxCornerErrorPx());
    }
}
