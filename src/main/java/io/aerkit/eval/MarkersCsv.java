package io.aerkit.eval;

import io.aerkit.marker.MarkerDetections;
import io.aerkit.marker.MarkerPackets;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads the aruco filters' {@code markers.csv} and {@code packets.csv} back. Errors name the file,
 * the line and the problem (a wrong header, a wrong field count, a number that is not one, times
 * going backwards).
 */
public final class MarkersCsv {
    private MarkersCsv() { }

    /** One parsed row: its fields and its line number. */
    private interface RowSink {
        void row(String[] f, int line);
    }

    private static void read(Path file, String header, int fields, RowSink sink) throws IOException {
        int no = 1;
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String h = r.readLine();
            if (h == null || !h.trim().equals(header)) {
                throw new IllegalArgumentException(file + ": line 1: expected the header '" + header + "', found '" + (h == null ? "" : h) + "'");
            }
            String line;
            while (true) {
                no++;
                line = r.readLine();
                if (line == null) break;
                if (line.isBlank()) continue;
                String[] f = line.split(",", -1);
                if (f.length != fields) throw new IllegalArgumentException(file + ": line " + no + ": expected " + fields + " fields, found " + f.length);
                try {
                    sink.row(f, no);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(file + ": line " + no + ": not a number (" + e.getMessage() + ")");
                }
            }
        } catch (CharacterCodingException e) {
            throw new IllegalArgumentException(file + ": line " + no + ": not UTF-8 text");
        }
    }

    /** markers.csv: consecutive rows of one {@code t_us} form one {@link MarkerDetections}. */
    public static List<MarkerDetections> readMarkers(Path file) throws IOException {
        List<MarkerDetections> out = new ArrayList<>();
        List<MarkerDetections.Marker> cur = new ArrayList<>();
        long[] t = {Long.MIN_VALUE};
        read(file, MarkerDetections.KIND.header(), 11, (f, no) -> {
            long tu = Long.parseLong(f[0].trim());
            if (tu < t[0]) throw new IllegalArgumentException(file + ": line " + no + ": t_us " + tu + " is before " + t[0]);
            if (tu != t[0] && !cur.isEmpty()) {
                out.add(new MarkerDetections(t[0], cur));
                cur.clear();
            }
            t[0] = tu;
            double[] c = new double[8];
            for (int k = 0; k < 8; k++) c[k] = Double.parseDouble(f[3 + k].trim());
            cur.add(new MarkerDetections.Marker(f[2].trim(), Integer.parseInt(f[1].trim()), c));
        });
        if (!cur.isEmpty()) out.add(new MarkerDetections(t[0], cur));
        return out;
    }

    /** packets.csv, one {@link MarkerPackets} per row. */
    public static List<MarkerPackets> readPackets(Path file) throws IOException {
        List<MarkerPackets> out = new ArrayList<>();
        read(file, MarkerPackets.KIND.header(), 5, (f, no) -> {
            long t0 = Long.parseLong(f[0].trim());
            long t1 = Long.parseLong(f[1].trim());
            if (t1 < t0) throw new IllegalArgumentException(file + ": line " + no + ": t_end_us " + t1 + " is before t_start_us " + t0);
            if (!out.isEmpty() && t0 < out.get(out.size() - 1).endUs()) {
                throw new IllegalArgumentException(file + ": line " + no + ": packet starts at " + t0 + ", before the previous one ends");
            }
            out.add(new MarkerPackets(t0, t1, Integer.parseInt(f[2].trim()), Integer.parseInt(f[3].trim()), Integer.parseInt(f[4].trim())));
        });
        return out;
    }
}
