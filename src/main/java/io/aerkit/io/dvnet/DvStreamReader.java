package io.aerkit.io.dvnet;

import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.ImuPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.event.TriggerPacket;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import io.aerkit.io.aedat4.Aedat4Stream;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;

/**
 * Reads live DV network streams as a recording: one client connection per server (events,
 * frames and IMU of one camera come from several servers), merged in time order. {@link #read}
 * waits for the next packet and returns what has arrived (at most {@link ReadOptions#maxEvents()}
 * events), so latency is one packet's, not a batch's. It returns false when every stream ended or
 * after {@link #stop} (everything received before is returned first). A connection lost is retried
 * with back-off ({@link LiveOptions}); content that is not a DV stream is a
 * {@link io.aerkit.io.RecordingFormatException} naming the stream, thrown after every packet before
 * it was returned.
 *
 * <p>Merging: each server's elements are released once every other live server has sent data as
 * late (a server silent for {@link LiveOptions#mergeWaitMs} holds nothing back); an element older
 * than one already returned of its kind (a server that lags beyond that) is dropped and counted as
 * {@code merge_late_events}, {@code merge_late_frames}, ... Not thread-safe, except {@link #stop}.
 */
public final class DvStreamReader implements RecordingReader {
    private final String name;
    private final ReadOptions options;
    private final LiveOptions live;
    private final List<DvConnection> connections = new ArrayList<>();
    private final Semaphore arrivals = new Semaphore(0);
    private final SensorGeometry geometry;
    private final DropCounts dropped = new DropCounts();
    private final DropCounts mergeDrops = new DropCounts();
    private final Pending[] pending;
    private IOException failure;
    private long lastArrivalNanos;
    private final long[] lastReleased = {Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE, Long.MIN_VALUE};

    /** What one connection delivered and the reader has not returned yet. */
    private static final class Pending {
        final Batch batch = new Batch();
        long arrival = Long.MAX_VALUE;
        long latestT = Long.MIN_VALUE;
        long lastSeenNanos = System.nanoTime();
        boolean ended;
    }

    /** Connects to every address of {@code spec} (comma-separated) and reads their headers. */
    public DvStreamReader(String spec, ReadOptions options, LiveOptions live) throws IOException {
        this(DvAddress.parseList(spec), options, live);
    }

    public DvStreamReader(List<DvAddress> addresses, ReadOptions options, LiveOptions live) throws IOException {
        this.options = options;
        this.live = live;
        List<String> names = new ArrayList<>();
        for (DvAddress a : addresses) names.add(a.toString());
        name = String.join(",", names);
        try {
            for (DvAddress a : addresses) {
                DvConnection c = new DvConnection(a, live, arrivals::release);
                connections.add(c);
                c.open();
            }
        } catch (IOException | RuntimeException e) {
            for (DvConnection c : connections) c.close();
            throw e;
        }
        geometry = geometryOf(connections);
        pending = new Pending[connections.size()];
        for (int i = 0; i < pending.length; i++) pending[i] = new Pending();
        for (DvConnection c : connections) c.start();
    }

    /** The sensor: of the first server that declares an event stream, else of the first. */
    private static SensorGeometry geometryOf(List<DvConnection> cs) {
        for (DvConnection c : cs) {
            for (Aedat4Stream.Declared d : c.header().streams()) if (d.type().equals("EVTS")) return c.header().geometry();
        }
        return cs.get(0).header().geometry();
    }

    /** The stream addresses, comma-separated, as given. */
    public String name() { return name; }

    @Override public Path path() { return Path.of(name); }
    @Override public String format() { return "DV-NET"; }
    @Override public SensorGeometry geometry() { return geometry; }

    /** System.nanoTime() at which the oldest packet in the last batch read had fully arrived. */
    public long lastArrivalNanos() { return lastArrivalNanos; }

    /** Ends every connection: what was received is still returned, then {@link #read} returns false. Any thread. */
    public void stop() {
        for (DvConnection c : connections) c.stop();
        arrivals.release();
    }

    @Override
    public boolean read(Batch into) throws IOException {
        into.clear();
        while (true) {
            drain();
            boolean anyPending = false;
            boolean allEnded = true;
            for (Pending p : pending) {
                anyPending |= !p.batch.isEmpty();
                allEnded &= p.ended;
            }
            if (anyPending) {
                long release = allEnded || failure != null ? Long.MAX_VALUE : releaseTime();
                if (release(into, release)) return true;
            } else if (allEnded || failure != null) {
                if (failure != null) {
                    IOException e = failure;
                    failure = null;
                    for (Pending p : pending) p.ended = true;
                    stop();
                    throw e;
                }
                return false;
            }
            try {
                arrivals.tryAcquire(Math.max(1, (long) live.mergeWaitMs()), TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new java.io.InterruptedIOException("interrupted while waiting for " + name);
            }
        }
    }

    /** Moves every queued chunk into its connection's pending batch. */
    private void drain() {
        int max = options.maxEvents();
        for (int i = 0; i < pending.length; i++) {
            Pending p = pending[i];
            DvConnection c = connections.get(i);
            DvConnection.Chunk ch;
            // one connection: a chunk at a time, handed over by swapping arrays (appending a second
            // chunk would copy it, and the next read takes it at once anyway)
            while (p.batch.events().size() < max && !(pending.length == 1 && !p.batch.isEmpty()) && (ch = c.queue.poll()) != null) {
                c.taken();
                if (ch.end()) {
                    p.ended = true;
                    if (ch.error() != null && failure == null) failure = ch.error();
                    break;
                }
                Batch b = ch.batch();
                if (p.batch.isEmpty()) {
                    swap(p.batch, b);
                } else {
                    p.batch.events().addAll(b.events());
                    p.batch.frames().addAll(b.frames());
                    p.batch.imu().addAll(b.imu());
                    for (int k = 0; k < b.triggers().size(); k++) p.batch.triggers().add(b.triggers().t(k), b.triggers().type(k));
                }
                b.clear();
                c.free.offer(b);
                p.arrival = Math.min(p.arrival, ch.arrivalNanos());
                p.latestT = Math.max(p.latestT, p.batch.lastTimestamp());
                p.lastSeenNanos = System.nanoTime();
            }
        }
    }

    private static void swap(Batch to, Batch from) {
        to.events().swapContents(from.events());
        to.frames().addAll(from.frames());
        to.imu().addAll(from.imu());
        for (int k = 0; k < from.triggers().size(); k++) to.triggers().add(from.triggers().t(k), from.triggers().type(k));
    }

    /**
     * The time up to which data may be returned: the earliest latest-time of the connections that
     * are live and were heard from within the merge wait (they could still send data that old).
     */
    private long releaseTime() {
        if (pending.length == 1) return Long.MAX_VALUE;
        long now = System.nanoTime();
        long r = Long.MAX_VALUE;
        for (Pending p : pending) {
            if (p.ended) continue;
            boolean holds = !p.batch.isEmpty() || now - p.lastSeenNanos < (long) (live.mergeWaitMs() * 1e6);
            if (holds) r = Math.min(r, p.latestT);
        }
        return r;
    }

    /** Moves every pending element at or before {@code t} into {@code into}, merged in time order; false when none. */
    private boolean release(Batch into, long t) {
        if (pending.length == 1) {
            Pending p = pending[0];
            swap(into, p.batch);
            p.batch.clear();
            lastArrivalNanos = p.arrival;
            p.arrival = Long.MAX_VALUE;
            return !into.isEmpty();
        }
        List<Batch> parts = new ArrayList<>();
        long arrival = Long.MAX_VALUE;
        for (Pending p : pending) {
            if (p.batch.isEmpty()) continue;
            Batch head = new Batch();
            takeUpTo(p.batch, t, head);
            if (head.isEmpty()) continue;
            parts.add(head);
            arrival = Math.min(arrival, p.arrival);
            if (p.batch.isEmpty()) p.arrival = Long.MAX_VALUE;
        }
        if (parts.isEmpty()) return false;
        merge(parts, into);
        lastArrivalNanos = arrival;
        return !into.isEmpty();
    }

    /** Moves the elements of {@code from} at or before {@code t} into {@code to}. */
    private static void takeUpTo(Batch from, long t, Batch to) {
        EventPacket ev = from.events();
        int cut = t == Long.MAX_VALUE ? ev.size() : ev.lowerBound(t + 1);
        to.events().addAll(ev.slice(0, cut));
        EventPacket rest = ev.slice(cut, ev.size()).copy();
        ev.swapContents(rest);
        List<Frame> fr = from.frames();
        while (!fr.isEmpty() && fr.get(0).timestampUs() <= t) to.frames().add(fr.remove(0));
        ImuPacket imu = from.imu();
        ImuPacket imuRest = new ImuPacket();
        for (int i = 0; i < imu.size(); i++) (imu.t(i) <= t ? to.imu() : imuRest).addFrom(imu, i);
        imu.clear();
        imu.addAll(imuRest);
        TriggerPacket tr = from.triggers();
        TriggerPacket trRest = new TriggerPacket();
        for (int i = 0; i < tr.size(); i++) (tr.t(i) <= t ? to.triggers() : trRest).add(tr.t(i), tr.type(i));
        tr.clear();
        for (int i = 0; i < trRest.size(); i++) tr.add(trRest.t(i), trRest.type(i));
    }

    /** Merges the parts (each in time order per kind) into {@code into}, dropping what is older than data already returned. */
    private void merge(List<Batch> parts, Batch into) {
        // events: a k-way merge by time
        int[] pos = new int[parts.size()];
        while (true) {
            int best = -1;
            long bt = Long.MAX_VALUE;
            for (int i = 0; i < parts.size(); i++) {
                EventPacket e = parts.get(i).events();
                if (pos[i] < e.size() && (best < 0 || e.t(pos[i]) < bt)) {
                    best = i;
                    bt = e.t(pos[i]);
                }
            }
            if (best < 0) break;
            EventPacket e = parts.get(best).events();
            if (bt < lastReleased[0]) mergeDrops.increment("merge_late_events");
            else {
                into.events().addFrom(e, pos[best]);
                lastReleased[0] = bt;
            }
            pos[best]++;
        }
        List<Frame> frames = new ArrayList<>();
        for (Batch b : parts) frames.addAll(b.frames());
        frames.sort(Comparator.comparingLong(Frame::timestampUs));
        for (Frame f : frames) {
            if (f.timestampUs() < lastReleased[1]) mergeDrops.increment("merge_late_frames");
            else {
                into.frames().add(f);
                lastReleased[1] = f.timestampUs();
            }
        }
        List<long[]> imu = new ArrayList<>();
        for (int k = 0; k < parts.size(); k++) for (int i = 0; i < parts.get(k).imu().size(); i++) imu.add(new long[]{parts.get(k).imu().t(i), k, i});
        imu.sort(Comparator.comparingLong(a -> a[0]));
        for (long[] a : imu) {
            if (a[0] < lastReleased[2]) mergeDrops.increment("merge_late_imu");
            else {
                into.imu().addFrom(parts.get((int) a[1]).imu(), (int) a[2]);
                lastReleased[2] = a[0];
            }
        }
        List<long[]> tr = new ArrayList<>();
        for (int k = 0; k < parts.size(); k++) for (int i = 0; i < parts.get(k).triggers().size(); i++) tr.add(new long[]{parts.get(k).triggers().t(i), k, i});
        tr.sort(Comparator.comparingLong(a -> a[0]));
        for (long[] a : tr) {
            if (a[0] < lastReleased[3]) mergeDrops.increment("merge_late_triggers");
            else {
                into.triggers().add(a[0], parts.get((int) a[1]).triggers().type((int) a[2]));
                lastReleased[3] = a[0];
            }
        }
    }

    @Override
    public DropCounts dropped() {
        dropped.clear();
        for (DvConnection c : connections) c.addDropsTo(dropped);
        dropped.addAll(mergeDrops);
        return dropped;
    }

    /** Per connection: address, packets, bytes, reconnections and the log of connects, losses and the end. */
    public List<Map<String, Object>> connectionReport() {
        List<Map<String, Object>> l = new ArrayList<>();
        for (DvConnection c : connections) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("address", c.name);
            m.put("packets", c.packets());
            m.put("bytes", c.bytes());
            m.put("reconnects", c.reconnects());
            m.put("log", c.log());
            l.add(m);
        }
        return l;
    }

    @Override
    public void close() {
        for (DvConnection c : connections) c.close();
        for (DvConnection c : connections) {
            try {
                c.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
    }
}
