package io.aerkit.io.aedat4;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;

/**
 * Field slots and struct layouts of the AEDAT 4.0 FlatBuffers schemas (dv-processing's
 * IOHeader.fbs, FileDataTable.fbs, EventPacket.fbs, FrameFormat.fbs, IMUPacket.fbs,
 * TriggerPacket.fbs), and the root and identifier checks.
 */
final class Aedat4Schema {
    private Aedat4Schema() { }

    static final byte[] MAGIC = "#!AER-DAT4.0\r\n".getBytes(StandardCharsets.US_ASCII);

    // IOHeader (identifier IOHE, not size-prefixed)
    static final int IOH_COMPRESSION = 0, IOH_DATA_TABLE_POSITION = 1, IOH_INFO_NODE = 2;
    // EventPacket, IMUPacket, TriggerPacket: elements
    static final int ELEMENTS = 0;
    // FileDataTable (FTAB): Table:[FileDataDefinition]
    static final int FDD_BYTE_OFFSET = 0, FDD_PACKET_INFO = 1, FDD_NUM_ELEMENTS = 2, FDD_T_START = 3, FDD_T_END = 4;
    // Frame (FRME)
    static final int FR_T = 0, FR_T_START_FRAME = 1, FR_T_END_FRAME = 2, FR_T_START_EXP = 3, FR_T_END_EXP = 4,
            FR_FORMAT = 5, FR_SIZE_X = 6, FR_SIZE_Y = 7, FR_POS_X = 8, FR_POS_Y = 9, FR_PIXELS = 10,
            FR_EXPOSURE = 11, FR_SOURCE = 12, FR_FIELDS = 13;

    /** Event struct: int64 timestamp, int16 x, int16 y, bool polarity, 3 padding bytes. */
    static final int EVENT_BYTES = 16;
    /**
     * IMU table (an element of IMUPacket's vector of tables): timestamp int64, then floats
     * temperature, accelerometer x/y/z, gyroscope x/y/z, magnetometer x/y/z; absent floats are 0.
     */
    static final int IMU_T = 0, IMU_TEMP = 1, IMU_AX = 2, IMU_GX = 5, IMU_MX = 8, IMU_FIELDS = 11;
    /** Trigger table: timestamp int64, type int8. */
    static final int TRIG_T = 0, TRIG_TYPE = 1;

    /** A broken FlatBuffer; {@code at} is the offset inside it. */
    static final class FbException extends Exception {
        final int at;

        FbException(int at, String msg) {
            super(msg);
            this.at = at;
        }
    }

    /**
     * Checks a size-prefixed FlatBuffer at {@code [start, start+len)} with identifier {@code id}
     * and returns the absolute position of its root table.
     */
    static int sizePrefixedRoot(ByteBuffer bb, int start, int len, String id) throws FbException {
        if (len < 12) throw new FbException(0, "a " + id + " FlatBuffer of " + len + " bytes is too short (at least 12)");
        int size = bb.getInt(start);
        if (size < 8 || size > len - 4) throw new FbException(0, "FlatBuffer size prefix " + Integer.toUnsignedString(size) + " does not fit the " + len + " bytes of the packet");
        return root(bb, start + 4, size, id);
    }

    /** Root table of a plain FlatBuffer with identifier {@code id}. */
    static int root(ByteBuffer bb, int start, int len, String id) throws FbException {
        if (len < 8) throw new FbException(0, "a " + id + " FlatBuffer of " + len + " bytes is too short");
        for (int i = 0; i < 4; i++) {
            if (bb.get(start + 4 + i) != (byte) id.charAt(i)) {
                byte[] got = new byte[4];
                bb.get(start + 4, got);
                throw new FbException(4, "FlatBuffer identifier '" + printable(got) + "', expected '" + id + "'");
            }
        }
        int root = bb.getInt(start);
        if (root < 8 || root > len - 4) throw new FbException(0, "FlatBuffer root offset " + Integer.toUnsignedString(root) + " outside its " + len + " bytes");
        return start + root;
    }

    /** Checks that {@code n} elements of {@code elemBytes} from {@code pos} lie before {@code end}. */
    static void checkVector(int pos, int n, int elemBytes, int end, String what) throws FbException {
        if (n < 0 || pos < 0 || (long) n * elemBytes > end - pos) {
            throw new FbException(Math.max(pos, 0), what + " vector of " + Integer.toUnsignedString(n) + " elements does not fit in the packet");
        }
    }

    static String printable(byte[] b) {
        StringBuilder sb = new StringBuilder();
        for (byte c : b) sb.append(c >= 0x20 && c < 0x7F ? (char) c : '?');
        return sb.toString();
    }
}
