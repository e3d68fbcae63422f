package io.aerkit.io.prophesee;

import java.io.BufferedOutputStream;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Makes the benchmark inputs of docs/performance.md: repeats the data of a Prophesee file after its
 * header, shifting time per copy so it keeps increasing (EVT2: TIME_HIGH + step, EVT3: TIME_HIGH +
 * step modulo 4096, DAT: timestamp + step µs). Not a test. Usage:
 * {@code java -cp target/classes:target/test-classes io.aerkit.io.prophesee.TileForBench evt2|evt3|dat SRC DST COPIES STEP}.
 */
public final class TileForBench {
    private TileForBench() { }

    public static void main(String[] a) throws Exception {
        String kind = a[0];
        byte[] src = Files.readAllBytes(Path.of(a[1]));
        int copies = Integer.parseInt(a[3]);
        long step = Long.parseLong(a[4]);
        int header = PropheseeHeader.parse(src, src.length).length() + (kind.equals("dat") ? 2 : 0);
        ByteBuffer body = ByteBuffer.wrap(src, header, src.length - header).slice().order(ByteOrder.LITTLE_ENDIAN);
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(Path.of(a[2])), 1 << 20)) {
            out.write(src, 0, header);
            for (int k = 0; k < copies; k++) {
                if (k > 0) shift(kind, body, step);
                out.write(body.array(), body.arrayOffset(), body.capacity());
            }
        }
    }

    private static void shift(String kind, ByteBuffer b, long step) {
        switch (kind) {
            case "evt2" -> {
                for (int i = 0; i + 4 <= b.capacity(); i += 4) {
                    int w = b.getInt(i);
                    if (w >>> 28 == 8) b.putInt(i, (8 << 28) | (int) (((w & 0x0FFFFFFF) + step) & 0x0FFFFFFF));
                }
            }
            case "evt3" -> {
                for (int i = 0; i + 2 <= b.capacity(); i += 2) {
                    int w = b.getShort(i) & 0xFFFF;
                    if (w >>> 12 == 8) b.putShort(i, (short) ((8 << 12) | (int) (((w & 0xFFF) + step) & 0xFFF)));
                }
            }
            case "dat" -> {
                for (int i = 0; i + 8 <= b.capacity(); i += 8) b.putInt(i, (int) (b.getInt(i) + step));
            }
            default -> throw new IllegalArgumentException("kind must be evt2, evt3 or dat: " + kind);
        }
    }
}
