package io.aerkit.io.aedat4;

import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Future;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;

/**
 * The life cycle of one reader's background lanes: {@code count} runs of a lane loop on a pool of
 * threads shared by every reader, started together and stopped together (at a seek, when a known
 * header sends the claims back, at close). A lane loop ends when {@link #stopping()} turns true;
 * {@link #stop} sets it, wakes the loops and waits for them. Used from the reader's thread.
 */
final class LaneWorkers {
    /** Name of the pool's threads. */
    static final String THREAD_NAME = "aerkit-aedat4-lane";
    /**
     * The background lanes' threads, shared by every reader: a reader's lanes run on threads that
     * already exist (a new thread took 0.3–1 ms to start on this 2-core VM, and a seek restarts
     * the lanes); a thread idle for 30 s ends.
     */
    private static final ExecutorService POOL = new ThreadPoolExecutor(0, Integer.MAX_VALUE, 30, TimeUnit.SECONDS,
            new SynchronousQueue<>(), r -> {
                Thread t = new Thread(r, THREAD_NAME);
                t.setDaemon(true);
                return t;
            });

    private final Future<?>[] runs;
    private boolean started;
    private volatile boolean stop;

    LaneWorkers(int count) { runs = new Future<?>[count]; }

    /** True from {@link #stop} until the next {@link #start}: lane loops end, claims are refused. */
    boolean stopping() { return stop; }

    /** Whether the lanes were started (and not stopped since). */
    boolean running() { return started; }

    /** Runs {@code lane} {@code count} times on the pool. */
    void start(Runnable lane) {
        stop = false;
        started = true;
        for (int l = 0; l < runs.length; l++) runs[l] = POOL.submit(lane);
    }

    /** Stops the lane loops: sets {@link #stopping}, runs {@code wake} (to wake waiting loops) and waits for every loop to end. */
    void stop(Runnable wake) {
        if (!started) return;
        started = false;
        stop = true;
        wake.run();
        boolean interrupted = false;
        for (int l = 0; l < runs.length; l++) {
            while (true) {
                try {
                    runs[l].get();
                    break;
                } catch (InterruptedException e) {
                    interrupted = true;
                } catch (ExecutionException e) {
                    break; // a lane keeps every failure in its part; nothing else is thrown
                }
            }
            runs[l] = null;
        }
        if (interrupted) Thread.currentThread().interrupt();
    }
}
