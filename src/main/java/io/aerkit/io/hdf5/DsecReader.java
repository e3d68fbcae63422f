package io.aerkit.io.hdf5;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;
import io.jhdf.HdfFile;
import io.jhdf.api.Attribute;
import io.jhdf.api.Dataset;
import io.jhdf.api.Node;
import io.jhdf.exceptions.HdfException;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * HDF5 in the DSEC layout: {@code events/x}, {@code events/y} (pixels), {@code events/t} (µs,
 * relative to the scalar {@code t_offset}, which may be absent: 0), {@code events/p} (non-zero =
 * ON), and {@code ms_to_idx} (the index of the first event at or after each millisecond from
 * t_offset) for seeking. Read through jhdf, chunk by chunk straight into the packet arrays; Blosc
 * chunks through {@link BloscFilter}.
 *
 * <p>DSEC files carry no sensor size: it comes from {@code width}/{@code height} attributes of the
 * root or the events group when present, else the format option {@code hdf5.size=WxH}, else the
 * largest x and y in the file (one pass over those two columns at open).
 */
public final class DsecReader extends AbstractRecordingReader {
    private final HdfFile file;
    private final Column x, y, t, p;
    private final Column msToIdx;
    private final long tOffset;
    private final long n;
    private final SensorGeometry geometry;
    private final DropCounts adjusted = new DropCounts();
    private long next;
    private long lastT = Long.MIN_VALUE;
    private java.util.concurrent.ExecutorService worker;

    /** Why the file is shorter than its superblock says ("cut at byte S of E"), or null. */
    private final String cut;

    DsecReader(Path path, ReadOptions options) throws IOException {
        super(path, options);
        cut = truncation(path);
        HdfFile f;
        try {
            f = new HdfFile(path);
        } catch (HdfException | IllegalArgumentException | IndexOutOfBoundsException | java.nio.BufferUnderflowException e) {
            if (cut != null) throw truncated("its metadata cannot be read (" + e.getMessage() + ")", e);
            throw RecordingFormatException.of(path, -1, Files.size(path) < 1024 ? RecordingFormatException.Kind.TRUNCATED : RecordingFormatException.Kind.DAMAGED,
                    "not a readable HDF5 file: " + e.getMessage(), e);
        }
        this.file = f;
        try {
            x = column(f, "events/x");
            y = column(f, "events/y");
            t = column(f, "events/t");
            p = column(f, "events/p");
            n = x.length;
            for (Column c : new Column[] {y, t, p}) {
                if (c.length != n) throw new RecordingFormatException(path, -1, "DSEC layout: events/" + c.name + " has " + c.length + " values, events/x " + n);
            }
            Node off = node(f, "t_offset");
            tOffset = off instanceof Dataset d ? ((Number) d.getData()).longValue() : 0;
            Node m = node(f, "ms_to_idx");
            msToIdx = m instanceof Dataset d ? new Column("ms_to_idx", d) : null;
            geometry = geometry(f, options);
        } catch (HdfException | IllegalArgumentException | IllegalStateException | ClassCastException e) {
            close();
            if (cut != null) throw truncated("its groups cannot be read, so no event can (" + e.getMessage() + ")", e);
            throw new RecordingFormatException(path, -1, "DSEC layout: " + e.getMessage(), e);
        } catch (IOException | RuntimeException e) {
            close();
            throw e;
        }
    }

    private Column column(HdfFile f, String name) throws RecordingFormatException {
        Node nd = node(f, name);
        if (!(nd instanceof Dataset d)) {
            throw new RecordingFormatException(path, -1, "an HDF5 file without the DSEC layout: no dataset '" + name
                    + "' (expected events/x, events/y, events/t, events/p)");
        }
        return new Column(name.substring(name.indexOf('/') + 1), d);
    }

    private SensorGeometry geometry(HdfFile f, ReadOptions options) throws RecordingFormatException {
        for (Node nd : new Node[] {f, node(f, "events")}) {
            if (nd == null) continue;
            Attribute w = nd.getAttribute("width"), h = nd.getAttribute("height");
            if (w != null && h != null) return SensorGeometry.of(((Number) w.getData()).intValue(), ((Number) h.getData()).intValue());
        }
        String size = options.formatOption("hdf5.size", null);
        if (size != null) {
            String[] wh = size.toLowerCase().split("x");
            try {
                return SensorGeometry.of(Integer.parseInt(wh[0].trim()), Integer.parseInt(wh[1].trim()));
            } catch (RuntimeException e) {
                throw new io.aerkit.io.FormatOptionException("hdf5.size must be WIDTHxHEIGHT, got '" + size + "'");
            }
        }
        java.util.concurrent.Future<Integer> xm = worker().submit(() -> max(x));
        int ym = max(y);
        return SensorGeometry.of(join(xm) + 1, ym + 1);
    }

    /**
     * The largest value of {@code c}, over the part before the first chunk that cannot be read
     * (reading then returns those events and reports the damage where it starts).
     */
    private int max(Column c) {
        int m = 0;
        short[] buf = new short[1 << 16];
        boolean damaged = false;
        for (long i = 0; i < n && !damaged; i += buf.length) {
            int k = (int) Math.min(buf.length, n - i);
            try {
                c.readShorts(i, k, buf, 0);
            } catch (HdfException | IllegalStateException | IndexOutOfBoundsException e) {
                damaged = true; // the readable part of this chunk still counts; nothing after it
                k = (int) (c.readableUpTo(i, i + k) - i);
                if (k > 0) c.readShorts(i, k, buf, 0);
            }
            for (int j = 0; j < k; j++) m = Math.max(m, buf[j]);
        }
        return m;
    }

    /**
     * Compares the file's size with the end of file its superblock records (jhdf reads the
     * superblock; it does not check the size). The superblock sits at byte 0 or, after a user
     * block, at 512, 1024, 2048, ...
     */
    private static String truncation(Path path) {
        try (java.nio.channels.FileChannel fc = java.nio.channels.FileChannel.open(path)) {
            long size = fc.size();
            for (long at = 0; at + 8 <= size; at = at == 0 ? 512 : at * 2) {
                io.jhdf.Superblock sb;
                try {
                    sb = io.jhdf.Superblock.readSuperblock(fc, at);
                } catch (RuntimeException e) {
                    continue;
                }
                long end = sb.getBaseAddressByte() + sb.getEndOfFileAddress();
                return size < end ? "cut at byte " + size + " of " + end : null;
            }
        } catch (IOException | RuntimeException e) {
            return null;
        }
        return null;
    }

    private RecordingFormatException truncated(String what, Throwable cause) {
        long size = -1;
        try {
            size = Files.size(path);
        } catch (IOException ignored) {
            // the size is in the message anyway
        }
        return RecordingFormatException.of(path, size, RecordingFormatException.Kind.TRUNCATED,
                "truncated HDF5 file (" + cut + ", the end its superblock records): " + what, cause);
    }

    /**
     * The second thread: the columns are decompressed two at a time (t there, x, y and p here),
     * which is where the time goes (zlib or zstd; the copying into the packet is a small part).
     */
    private java.util.concurrent.ExecutorService worker() {
        if (worker == null) {
            worker = java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
                Thread th = new Thread(r, "aerkit-hdf5-column");
                th.setDaemon(true);
                return th;
            });
        }
        return worker;
    }

    /** The task's value; its exception as the one thrown here. */
    private static <T> T join(java.util.concurrent.Future<T> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while decompressing a column", e);
        } catch (java.util.concurrent.ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException re) throw re;
            if (c instanceof Error er) throw er;
            throw new IllegalStateException(c);
        }
    }

    /** The node at {@code p}, or null when there is none. */
    private static Node node(HdfFile f, String p) {
        try {
            return f.getByPath(p);
        } catch (io.jhdf.exceptions.HdfInvalidPathException e) {
            return null;
        }
    }

    @Override public String format() { return "HDF5"; }
    @Override public SensorGeometry geometry() { return geometry; }
    @Override public DropCounts adjusted() { return adjusted; }
    @Override public boolean canSeek() { return msToIdx != null; }

    /** t_offset in µs (0 when the file has none). */
    public long tOffsetUs() { return tOffset; }

    @Override
    public void seek(long timeUs) throws IOException {
        if (msToIdx == null) throw new UnsupportedOperationException("this DSEC file has no ms_to_idx to seek by");
        discardPending();
        long ms = Math.floorDiv(timeUs - tOffset, 1000L);
        long i;
        try {
            i = ms < 0 ? 0 : ms >= msToIdx.length ? n : Math.min(n, msToIdx.get(ms));
            // within the millisecond: forward to the first event at or after timeUs
            while (i < n && t.get(i) + tOffset < timeUs) i++;
        } catch (HdfException | IllegalStateException e) {
            throw new RecordingFormatException(path, -1, "seeking by ms_to_idx: " + e.getMessage(), e);
        }
        next = i;
        lastT = Long.MIN_VALUE;
    }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        if (next >= n) return false;
        int k = (int) Math.min(n - next, Math.max(4096, Math.min(options.maxEvents(), 1 << 20)));
        EventPacket ev = chunk.events();
        ev.ensureCapacity(k);
        long[] ts = ev.timestamps();
        short[] xs = ev.xs();
        short[] ys = ev.ys();
        byte[] ps = ev.polarities();
        try {
            readColumns(k, ts, xs, ys, ps);
        } catch (HdfException | IllegalStateException | IndexOutOfBoundsException e) {
            // a chunk that cannot be read: return the events before it, then the error
            long upTo = next + k;
            for (Column c : new Column[] {x, y, t, p}) upTo = Math.min(upTo, c.readableUpTo(next, upTo));
            if (upTo == next + k) upTo = next;   // no chunk fails on its own: nothing of the run can be trusted
            String problem = "events from index " + upTo + " of " + n + " cannot be read: " + e.getMessage();
            RecordingFormatException err = cut != null ? truncated("events from index " + upTo + " of " + n + " are lost (" + e.getMessage() + ")", e)
                    : new RecordingFormatException(path, -1, problem, e);
            if (upTo <= next) throw err;
            k = (int) (upTo - next);
            try {
                readColumns(k, ts, xs, ys, ps);
            } catch (HdfException | IllegalStateException | IndexOutOfBoundsException e2) {
                throw err;
            }
            failAfterPending(err);
        }
        int w = geometry.width(), h = geometry.height();
        int out = 0;
        long last = lastT, clamped = 0, outside = 0;
        for (int i = 0; i < k; i++) {
            int xi = xs[i], yi = ys[i];
            if (xi < 0 || yi < 0 || xi >= w || yi >= h) { outside++; continue; }
            long ti = ts[i];
            if (ti < last) { ti = last; clamped++; }
            last = ti;
            ts[out] = ti; xs[out] = (short) xi; ys[out] = (short) yi; ps[out] = ps[i];
            out++;
        }
        ev.setSize(out);
        lastT = last;
        next += k;
        dropped.add("outside_sensor", outside);
        adjusted.add("time_clamped", clamped);
        return true;
    }

    private void readColumns(int k, long[] ts, short[] xs, short[] ys, byte[] ps) {
        final long from = next;
        java.util.concurrent.Future<?> ft = worker().submit(() -> t.readLongs(from, k, ts, 0, tOffset));
        try {
            x.readShorts(from, k, xs, 0);
            y.readShorts(from, k, ys, 0);
            p.readFlags(from, k, ps, 0);
        } finally {
            join(ft);
        }
    }

    @Override
    public void close() {
        if (worker != null) worker.shutdownNow();
        file.close();
    }
}
