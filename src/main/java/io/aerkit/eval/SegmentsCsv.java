package io.aerkit.eval;

import io.aerkit.lines.SegmentSnapshot;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Reads {@code segments.csv} ({@code t_us,id,x1,y1,x2,y2,support}) back into snapshots: rows of one
 * {@code t_us} form one snapshot. Errors name the file, the line and the problem. Snapshots that
 * held no segment have no rows; {@link LinesEvaluator} users account for them by time.
 */
public final class SegmentsCsv {
    private SegmentsCsv() { }

    public static List<SegmentSnapshot> read(Path file) throws IOException {
        int[] lineNo = {0};
        try {
            return read(file, lineNo);
        } catch (java.nio.charset.CharacterCodingException e) {
            throw new IllegalArgumentException(file + ": line " + (lineNo[0] + 1) + ": not UTF-8 text (is this a segments.csv?)");
        }
    }

    private static List<SegmentSnapshot> read(Path file, int[] lineNo) throws IOException {
        List<SegmentSnapshot> out = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String header = r.readLine();
            if (header == null || !header.trim().equals(SegmentSnapshot.KIND.header())) {
                throw new IllegalArgumentException(file + ": line 1: expected the header '" + SegmentSnapshot.KIND.header()
                        + "', found '" + (header == null ? "" : header) + "'");
            }
            Builder b = new Builder();
            String line;
            int no = 1;
            lineNo[0] = 1;
            while ((line = r.readLine()) != null) {
                no++;
                lineNo[0] = no;
                if (line.isBlank()) continue;
                String[] f = line.split(",", -1);
                if (f.length != 7) throw new IllegalArgumentException(file + ": line " + no + ": expected 7 fields, found " + f.length);
                long t;
                try {
                    t = Long.parseLong(f[0].trim());
                    if (b.n > 0 && t != b.t) {
                        if (t < b.t) throw new IllegalArgumentException(file + ": line " + no + ": t_us " + t + " is before " + b.t);
                        out.add(b.build());
                    }
                    b.t = t;
                    b.add(Long.parseLong(f[1].trim()), Double.parseDouble(f[2]), Double.parseDouble(f[3]),
                            Double.parseDouble(f[4]), Double.parseDouble(f[5]), Integer.parseInt(f[6].trim()));
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(file + ": line " + no + ": not a number (" + e.getMessage() + ")");
                }
            }
            if (b.n > 0) out.add(b.build());
        }
        return out;
    }

    private static final class Builder {
        long t;
        int n;
        long[] ids = new long[16];
        double[] c = new double[64];
        int[] sup = new int[16];

        void add(long id, double x1, double y1, double x2, double y2, int support) {
            if (n == ids.length) {
                ids = Arrays.copyOf(ids, 2 * n);
                c = Arrays.copyOf(c, 8 * n);
                sup = Arrays.copyOf(sup, 2 * n);
            }
            ids[n] = id;
            c[4 * n] = x1; c[4 * n + 1] = y1; c[4 * n + 2] = x2; c[4 * n + 3] = y2;
            sup[n] = support;
            n++;
        }

        SegmentSnapshot build() {
            SegmentSnapshot s = new SegmentSnapshot(t, n, ids, c, sup, new long[n]);
            n = 0;
            return s;
        }
    }
}
