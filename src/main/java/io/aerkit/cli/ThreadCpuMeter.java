package io.aerkit.cli;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadInfo;
import java.lang.management.ThreadMXBean;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.TreeMap;

/**
 * CPU time of a benchmark's part, per thread and for the whole process: less sensitive to other
 * load on a shared host than wall time. Threads are sampled every {@value #PERIOD_MS} ms on a
 * daemon thread (ThreadMXBean cannot read a thread that has ended: one that ends between two
 * samples loses at most a period's CPU), and once more at {@link #stop}. The JVM's own threads
 * (JIT compilers, GC) are not Java threads: the process's CPU time counts them, and the JIT's
 * compile time and the collectors' time are reported beside it. Thread names are grouped
 * by their name up to the first space or '#', so a connection's threads group by role.
 */
final class ThreadCpuMeter {
    private static final long PERIOD_MS = 10;
    private final ThreadMXBean mx = ManagementFactory.getThreadMXBean();
    private final com.sun.management.OperatingSystemMXBean os =
            (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
    /** Per thread id: its name and its CPU time when the part started (0 for a thread started later). */
    private final Map<Long, String> names = new HashMap<>();
    private final Map<Long, Long> base = new HashMap<>();
    private final Map<Long, Long> latest = new HashMap<>();
    private final long processBase;
    private long processEnd;
    private final java.lang.management.CompilationMXBean jit = ManagementFactory.getCompilationMXBean();
    private final long jitBase;
    private long jitEnd;
    private final long gcBase;
    private long gcEnd;
    private final long wallBase = System.nanoTime();
    private long wallEnd;
    private final Thread sampler;
    private volatile boolean running = true;

    ThreadCpuMeter() {
        if (mx.isThreadCpuTimeSupported() && !mx.isThreadCpuTimeEnabled()) mx.setThreadCpuTimeEnabled(true);
        sample(true);
        processBase = os.getProcessCpuTime();
        jitBase = jitMs();
        gcBase = gcMs();
        sampler = new Thread(() -> {
            while (running) {
                try {
                    Thread.sleep(PERIOD_MS);
                } catch (InterruptedException e) {
                    return;
                }
                sample(false);
            }
        }, "aerkit-bench-cpu-meter");
        sampler.setDaemon(true);
        sampler.start();
    }

    private synchronized void sample(boolean first) {
        for (ThreadInfo ti : mx.getThreadInfo(mx.getAllThreadIds())) {
            if (ti == null) continue;
            long id = ti.getThreadId();
            long cpu = mx.getThreadCpuTime(id);
            if (cpu < 0) continue;
            if (!names.containsKey(id)) {
                names.put(id, ti.getThreadName());
                base.put(id, first ? cpu : 0L);
            }
            latest.put(id, cpu);
        }
    }

    /** Ends the part: a last sample. */
    void stop() {
        running = false;
        sampler.interrupt();
        sample(false);
        processEnd = os.getProcessCpuTime();
        jitEnd = jitMs();
        gcEnd = gcMs();
        wallEnd = System.nanoTime();
    }

    private long jitMs() { return jit != null && jit.isCompilationTimeMonitoringSupported() ? jit.getTotalCompilationTime() : 0; }

    private static long gcMs() {
        long s = 0;
        for (java.lang.management.GarbageCollectorMXBean g : ManagementFactory.getGarbageCollectorMXBeans()) s += Math.max(0, g.getCollectionTime());
        return s;
    }

    /** Seconds the JIT compilers spent compiling in the part (their threads are not among {@link #byRole}'s). */
    double jitSeconds() { return (jitEnd - jitBase) / 1e3; }

    /** Seconds of garbage collection (pauses and concurrent work as the collectors count it) in the part. */
    double gcSeconds() { return (gcEnd - gcBase) / 1e3; }

    /** CPU seconds of the whole process in the part (every thread: the JIT, GC, the meter's own). */
    double processSeconds() { return (processEnd - processBase) / 1e9; }

    double wallSeconds() { return (wallEnd - wallBase) / 1e9; }

    /** CPU seconds per thread role (the name up to its first space or '#'), over 1 ms only, largest first. */
    synchronized Map<String, Double> byRole() {
        Map<String, Double> sum = new TreeMap<>();
        for (Map.Entry<Long, String> e : names.entrySet()) {
            if (e.getKey() == sampler.getId()) continue;
            double s = (latest.get(e.getKey()) - base.get(e.getKey())) / 1e9;
            String n = e.getValue();
            int cut = n.length();
            for (int i = 0; i < n.length(); i++) {
                if (n.charAt(i) == ' ' || n.charAt(i) == '#') {
                    cut = i;
                    break;
                }
            }
            sum.merge(n.substring(0, cut), s, Double::sum);
        }
        Map<String, Double> out = new LinkedHashMap<>();
        sum.entrySet().stream().filter(e -> e.getValue() >= 1e-3).sorted((a, b) -> Double.compare(b.getValue(), a.getValue()))
                .forEach(e -> out.put(e.getKey(), Math.round(e.getValue() * 1e4) / 1e4));
        return out;
    }

    /** CPU seconds of the threads whose role is one of {@code roles}. */
    double seconds(String... roles) {
        Map<String, Double> m = byRole();
        double s = 0;
        for (String r : roles) s += m.getOrDefault(r, 0.0);
        return s;
    }
}
