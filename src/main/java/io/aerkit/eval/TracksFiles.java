package io.aerkit.eval;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Reads feature tracks: {@code tracks.txt} as rpg_feature_tracking_analysis reads it (lines
 * {@code id t x y}, t in seconds, separated by spaces or tabs, {@code #} comment lines and blank
 * lines allowed), and {@code tracks_pose.csv} ({@code id,t_us,x,y,theta_rad} after its header).
 * Rows of one id must not go back in time; at repeated times the later row wins (as the rpg code's
 * unique-time interpolation). Errors name the file, the line and the problem.
 */
public final class TracksFiles {
    private TracksFiles() { }

    /** tracks.txt: id → track (θ unknown). */
    public static Map<Integer, FeatureTrack> readTracks(Path file) throws IOException {
        return read(file, false);
    }

    /** tracks_pose.csv: id → track with θ. */
    public static Map<Integer, FeatureTrack> readPoses(Path file) throws IOException {
        return read(file, true);
    }

    private static Map<Integer, FeatureTrack> read(Path file, boolean csv) throws IOException {
        Map<Integer, List<double[]>> rows = new TreeMap<>();
        int no = 0;
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String line;
            while ((line = r.readLine()) != null) {
                no++;
                String s = line.trim();
                if (s.isEmpty() || s.startsWith("#")) continue;
                if (csv && no == 1) {
                    if (!s.equals("id,t_us,x,y,theta_rad")) {
                        throw new IllegalArgumentException(file + ": line 1: expected the header 'id,t_us,x,y,theta_rad', found '" + s + "'");
                    }
                    continue;
                }
                String[] f = csv ? s.split(",", -1) : s.split("\\s+");
                int want = csv ? 5 : 4;
                if (f.length != want) {
                    throw new IllegalArgumentException(file + ": line " + no + ": expected " + want + " fields ("
                            + (csv ? "id,t_us,x,y,theta_rad" : "id t x y") + "), found " + f.length);
                }
                double[] v = new double[4];
                int id;
                try {
                    double idv = Double.parseDouble(f[0]);
                    if (idv != Math.rint(idv) || Math.abs(idv) > Integer.MAX_VALUE) throw new NumberFormatException("id " + f[0] + " is not an integer");
                    id = (int) idv;
                    v[0] = csv ? Long.parseLong(f[1].trim()) : Math.round(Double.parseDouble(f[1]) * 1e6);
                    v[1] = Double.parseDouble(f[2]);
                    v[2] = Double.parseDouble(f[3]);
                    v[3] = csv ? Double.parseDouble(f[4]) : Double.NaN;
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(file + ": line " + no + ": not a number (" + e.getMessage() + ")");
                }
                if (!Double.isFinite(v[1]) || !Double.isFinite(v[2])) {
                    throw new IllegalArgumentException(file + ": line " + no + ": position is not finite");
                }
                List<double[]> l = rows.computeIfAbsent(id, k -> new ArrayList<>());
                if (!l.isEmpty()) {
                    double[] last = l.get(l.size() - 1);
                    if (v[0] < last[0]) {
                        throw new IllegalArgumentException(file + ": line " + no + ": feature " + id + " goes back in time ("
                                + (long) v[0] + " µs after " + (long) last[0] + " µs)");
                    }
                    if (v[0] == last[0]) l.remove(l.size() - 1);
                }
                l.add(v);
            }
        } catch (CharacterCodingException e) {
            throw new IllegalArgumentException(file + ": line " + (no + 1) + ": not UTF-8 text (is this a tracks file?)");
        }
        Map<Integer, FeatureTrack> out = new TreeMap<>();
        for (Map.Entry<Integer, List<double[]>> e : rows.entrySet()) out.put(e.getKey(), track(e.getKey(), e.getValue(), csv));
        return out;
    }

    /** A track of rows (t_us, x, y, θ). */
    public static FeatureTrack track(int id, List<double[]> l, boolean withTheta) {
        int n = l.size();
        long[] t = new long[n];
        double[] x = new double[n];
        double[] y = new double[n];
        double[] th = withTheta ? new double[n] : null;
        for (int k = 0; k < n; k++) {
            double[] v = l.get(k);
            t[k] = (long) v[0];
            x[k] = v[1];
            y[k] = v[2];
            if (th != null) th[k] = v[3];
        }
        return new FeatureTrack(id, t, x, y, th);
    }
}
