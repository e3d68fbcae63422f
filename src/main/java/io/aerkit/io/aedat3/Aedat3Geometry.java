package io.aerkit.io.aedat3;

import io.aerkit.event.SensorGeometry;
import io.aerkit.io.FileWindow;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The sensor of an AEDAT 3.1 file, which its header does not state in numbers: the system property
 * the format option {@code aedat3.size=WxH} when given, else the size of the camera named by the first
 * {@code #Source} line, else the extent of the polarity events and frames in the first packets.
 */
final class Aedat3Geometry {
    private static final int SCAN_PACKETS = 64;
    private static final long SCAN_BYTES = 16L << 20;

    private Aedat3Geometry() { }

    /** @param size the format option aedat3.size ("WxH"), or null */
    static SensorGeometry of(Path path, FileWindow win, Aedat3Header h, String size) throws IOException {
        String name = h.source().isEmpty() ? "AEDAT3.1" : h.source().split("[\\s,]+")[0];
        if (size != null && !size.isBlank()) {
            String[] wh = size.trim().toLowerCase(Locale.ROOT).split("x");
            try {
                return new SensorGeometry(Integer.parseInt(wh[0]), Integer.parseInt(wh[1]), name);
            } catch (RuntimeException e) {
                throw new io.aerkit.io.FormatOptionException("aedat3.size must be WIDTHxHEIGHT, got '" + size + "'");
            }
        }
        String s = h.source().toUpperCase(Locale.ROOT);
        if (s.contains("DAVIS346")) return new SensorGeometry(346, 260, name);
        if (s.contains("DAVIS240")) return new SensorGeometry(240, 180, name);
        if (s.contains("DAVIS640")) return new SensorGeometry(640, 480, name);
        if (s.contains("DVS128")) return new SensorGeometry(128, 128, name);
        if (s.contains("DVXPLORER") && s.contains("LITE")) return new SensorGeometry(320, 240, name);
        if (s.contains("DVXPLORER")) return new SensorGeometry(640, 480, name);
        return scan(path, win, h, name);
    }

    private static SensorGeometry scan(Path path, FileWindow win, Aedat3Header h, String name) throws IOException {
        int maxX = 0, maxY = 0;
        win.seek(h.bytes());
        try {
            for (int k = 0; k < SCAN_PACKETS && win.position() - h.bytes() < SCAN_BYTES; k++) {
                Aedat3Reader.PacketHeader ph = Aedat3Reader.readPacketHeader(path, win);
                if (ph == null || ph.payloadBytes() > win.remainingInFile()) break;
                if (ph.type() == 1) {
                    for (int i = 0; i < ph.number(); i++) {
                        if (!win.require(8)) break;
                        ByteBuffer b = win.buffer();
                        int data = b.getInt(b.position());
                        b.position(b.position() + 8);
                        if ((data & 1) == 0) continue;
                        maxX = Math.max(maxX, Math.min(32766, data >>> 17));
                        maxY = Math.max(maxY, Math.min(32766, (data >>> 2) & 0x7FFF));
                    }
                    win.skip((long) (ph.capacity() - ph.number()) * 8);
                } else if (ph.type() == 2 && ph.number() > 0 && win.require(36)) {
                    ByteBuffer b = win.buffer();
                    int p = b.position();
                    maxX = Math.max(maxX, clamp((long) b.getInt(p + 28) + b.getInt(p + 20) - 1));
                    maxY = Math.max(maxY, clamp((long) b.getInt(p + 32) + b.getInt(p + 24) - 1));
                    win.skip(ph.payloadBytes());
                } else {
                    win.skip(ph.payloadBytes());
                }
            }
        } catch (RecordingFormatException e) {
            // damage is reported when the reader gets there; the extent so far is what we have
        }
        return new SensorGeometry(maxX + 1, maxY + 1, name);
    }

    private static int clamp(long v) { return (int) Math.max(0, Math.min(32766, v)); }
}
