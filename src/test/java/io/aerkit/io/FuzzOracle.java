package io.aerkit.io;

import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * The fuzz tests' oracle for a reader's {@link RecordingFormatException}: the message names the
 * file, and the exception does not hide a decoding bug of aerkit's own.
 *
 * <p>Readers turn some runtime exceptions of their decoding into a format error (the AEDAT 4.0
 * reader turns IndexOutOfBoundsException and IllegalArgumentException into "offset outside the
 * packet"), keeping the exception as the cause. Such a cause is a bug of aerkit's, not a property of
 * the file, when aerkit's code threw it without meaning to. The rule, for every
 * IndexOutOfBoundsException or IllegalArgumentException in the cause chain:
 * <ol>
 * <li>its throwing frame is the first frame of its stack trace whose class is not the JDK's
 *     ({@code java.}, {@code javax.}, {@code jdk.}, {@code sun.}, {@code com.sun.}): JDK frames on
 *     top (ByteBuffer.getInt, Objects.checkIndex, Buffer.position, Arrays.copyOfRange) only check
 *     bounds or arguments on behalf of that caller;</li>
 * <li>a throwing frame in {@code com.google.flatbuffers.} is allowed: flatbuffers-java's accessors
 *     follow the file's offsets without checks and rely on the buffer's bounds by design;</li>
 * <li>a throwing frame in {@code io.aerkit.} fails the test when the JDK threw on its behalf (the
 *     top frame is the JDK's: aerkit passed an index or argument it had computed from the file
 *     without checking it), or when the exception is an ArrayIndexOutOfBoundsException raised at
 *     aerkit's own frame (the JVM's check of an array access in aerkit's code). An exception
 *     whose top frame is aerkit's own and that the JVM did not raise is a deliberate
 *     {@code throw} of a check that did its job (FbTable's bounds check, StreamInfo's "not a
 *     stream number"), and is allowed.</li>
 * </ol>
 * Any other throwing frame (a library's) is allowed.
 */
public final class FuzzOracle {
    private FuzzOracle() { }

    /** Asserts what a reader's format error may be; {@code p} is the file read. */
    public static void assertCleanFormatError(RecordingFormatException e, Path p) {
        assertTrue(e.getMessage().startsWith(p.toString()), e.getMessage());
        assertNoAerkitBug(e);
    }

    /**
     * The fuzz tests' read: {@code f} opened with {@code p} and read to the end in batches of at
     * most {@code maxEvents} (again after {@code seek(seekUs)} when the reader can seek); a
     * {@link RecordingFormatException} is the only exception allowed, and it must hide no bug of
     * aerkit's (and, with {@code namesFile}, start with the file's path). Returns true when such an
     * error ended the read.
     */
    public static boolean readOrCleanError(FormatProvider p, Path f, int maxEvents, long seekUs, boolean namesFile) throws java.io.IOException {
        try (RecordingReader r = p.openReader(f, ReadOptions.byCount(maxEvents))) {
            io.aerkit.event.Batch b = new io.aerkit.event.Batch();
            while (r.read(b)) assertTrue(b.events().size() <= maxEvents);
            if (r.canSeek()) {
                r.seek(seekUs);
                while (r.read(b)) assertTrue(b.events().size() <= maxEvents);
            }
            return false;
        } catch (RecordingFormatException expected) {
            if (namesFile) assertCleanFormatError(expected, f);
            else assertNoAerkitBug(expected);
            return true;
        }
    }

    /** Asserts that {@code e}'s causes hold no exception the rule above rejects. */
    public static void assertNoAerkitBug(RecordingFormatException e) {
        String bug = aerkitBug(e);
        if (bug != null) fail("a format error hides a decoding bug of aerkit's: " + bug, e);
    }

    /** What in {@code e}'s cause chain the rule above rejects, or null. */
    public static String aerkitBug(Throwable e) {
        for (Throwable c = e.getCause(); c != null; c = c.getCause() == c ? null : c.getCause()) {
            if (!(c instanceof IndexOutOfBoundsException) && !(c instanceof IllegalArgumentException)) continue;
            StackTraceElement[] st = c.getStackTrace();
            int k = 0;
            while (k < st.length && jdk(st[k].getClassName())) k++;
            if (k == st.length) continue;
            String cls = st[k].getClassName();
            if (!cls.startsWith("io.aerkit.")) continue;
            if (k > 0 || c instanceof ArrayIndexOutOfBoundsException) return c + " thrown at " + st[k] + (k > 0 ? " (through " + st[0] + ")" : "");
        }
        return null;
    }

    static boolean jdk(String cls) {
        return cls.startsWith("java.") || cls.startsWith("javax.") || cls.startsWith("jdk.") || cls.startsWith("sun.") || cls.startsWith("com.sun.");
    }
}
