package io.aerkit.io;

import com.google.flatbuffers.Table;
import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

/** The fuzz oracle fails on aerkit's own indexing bugs and lets flatbuffers-java's and deliberate checks pass. */
class FuzzOracleTest {
    static final Path FILE = Path.of("x.aedat4");

    /** What a reader does: turn the runtime exception into a format error, keeping it as the cause. */
    static RecordingFormatException converted(Runnable decoding) {
        try {
            decoding.run();
        } catch (IndexOutOfBoundsException | IllegalArgumentException e) {
            return new RecordingFormatException(FILE, 8, "offset outside the packet (" + e.getMessage() + ")", e);
        }
        throw new AssertionError("the decoding did not throw");
    }

    static int index(int[] a, int i) { return a[i]; }

    /** An accessor over flatbuffers-java's Table, as aerkit's FbTable is. */
    static final class Accessor extends Table {
        int field(ByteBuffer bb) {
            __reset(bb.getInt(0), bb);
            return __offset(4);
        }
    }

    @Test
    void anArrayIndexedOutOfBoundsByAerkitFails() {
        RecordingFormatException e = converted(() -> index(new int[4], 7));
        assertNotNull(FuzzOracle.aerkitBug(e));
        AssertionFailedError f = assertThrows(AssertionFailedError.class, () -> FuzzOracle.assertCleanFormatError(e, FILE));
        assertTrue(f.getMessage().contains("FuzzOracleTest.index"), f.getMessage());
    }

    @Test
    void aBufferReadOutOfBoundsOnAerkitsBehalfFails() {
        ByteBuffer bb = ByteBuffer.allocate(16).order(ByteOrder.LITTLE_ENDIAN);
        // the JDK's ByteBuffer.getInt throws; the first frame that is not the JDK's is this test's
        RecordingFormatException e = converted(() -> bb.getInt(bb.getInt(0) + 20));
        assertThrows(AssertionFailedError.class, () -> FuzzOracle.assertCleanFormatError(e, FILE));
        // a bad argument aerkit computed and the JDK refused: ByteBuffer.position(-1)
        RecordingFormatException arg = converted(() -> bb.position(bb.getInt(0) - 1));
        assertNotNull(FuzzOracle.aerkitBug(arg));
    }

    @Test
    void aCauseDeeperInTheChainIsSeen() {
        RecordingFormatException inner = converted(() -> index(new int[1], -1));
        RecordingFormatException outer = new RecordingFormatException(FILE, 0, "wrapped", new java.io.IOException(inner));
        assertNotNull(FuzzOracle.aerkitBug(outer));
    }

    @Test
    void flatbuffersAccessorsOnMalformedInputAndDeliberateChecksPass() {
        ByteBuffer bb = ByteBuffer.allocate(16).order(ByteOrder.LITTLE_ENDIAN);
        bb.putInt(0, 1 << 20);   // a root offset far outside the buffer
        Accessor t = new Accessor();
        RecordingFormatException fb = converted(() -> t.field(bb));
        assertTrue(fb.getCause().getStackTrace()[0].getClassName().startsWith("java."), "thrown in the JDK's buffer");
        assertNull(FuzzOracle.aerkitBug(fb), "flatbuffers-java's accessor threw: allowed");
        FuzzOracle.assertCleanFormatError(fb, FILE);

        RecordingFormatException deliberate = converted(() -> { throw new IllegalArgumentException("stream name 'x' is not a number"); });
        assertNull(FuzzOracle.aerkitBug(deliberate), "a deliberate check of aerkit's: allowed");
        RecordingFormatException checked = converted(() -> { throw new IndexOutOfBoundsException("a field at offset 99 is outside the buffer"); });
        assertNull(FuzzOracle.aerkitBug(checked), "a deliberate bounds check of aerkit's: allowed");
        assertNull(FuzzOracle.aerkitBug(new RecordingFormatException(FILE, 0, "no cause")));
    }
}
