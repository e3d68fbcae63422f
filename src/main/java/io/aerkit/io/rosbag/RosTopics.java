package io.aerkit.io.rosbag;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.prophesee.Evt3Stream;

import java.nio.ByteBuffer;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The message types aerkit reads from ROS 1 and ROS 2 bags, decoded into a {@link Batch}:
 * dvs_msgs/EventArray, event_camera_msgs/EventPacket (encodings evt3 and mono), sensor_msgs/Image (mono8;
 * rgb8, bgr8 to grey), sensor_msgs/Imu (to g and °/s) and sensor_msgs/CameraInfo (to a
 * {@link CameraCalibration}). One topic per kind is used: the one the format option names, else the
 * first topic of the type that delivers a message; messages of the same types on other topics are
 * counted ({@code other_topic}).
 *
 * <p>Events are written straight into the packet's arrays (no object per event). An event earlier
 * than the one before it is kept with the earlier one's time and counted as adjusted
 * ({@code time_clamped}), so the stream never goes back.
 */
final class RosTopics {
    /** Standard gravity as the conformance bags' writer used it (m/s² per g). */
    static final double G = 9.81;
    static final String EVENT_ARRAY = "dvs_msgs/EventArray";
    static final String EVENT_PACKET = "event_camera_msgs/EventPacket";
    static final String IMAGE = "sensor_msgs/Image";
    static final String IMU = "sensor_msgs/Imu";
    static final String CAMERA_INFO = "sensor_msgs/CameraInfo";

    /** The format option naming the topic for each kind. */
    static final List<String> OPTION_KEYS = List.of("rosbag.events", "rosbag.image", "rosbag.imu", "rosbag.camera_info");

    enum Kind { EVENTS, IMAGE, IMU, CAMERA_INFO }

    private final String[] chosen = new String[Kind.values().length];
    private final Map<String, Kind> kindOfTopic = new HashMap<>();
    private final RosMsg msg = new RosMsg();
    final DropCounts dropped;
    final DropCounts adjusted = new DropCounts();
    private Evt3Stream evt3;
    private long lastEventT = Long.MIN_VALUE;
    private int width;
    private int height;
    private CameraCalibration calibration;
    private final String source;

    RosTopics(ReadOptions options, DropCounts dropped, String source) {
        this.dropped = dropped;
        this.source = source;
        chosen[Kind.EVENTS.ordinal()] = options.formatOptions().get("rosbag.events");
        chosen[Kind.IMAGE.ordinal()] = options.formatOptions().get("rosbag.image");
        chosen[Kind.IMU.ordinal()] = options.formatOptions().get("rosbag.imu");
        chosen[Kind.CAMERA_INFO.ordinal()] = options.formatOptions().get("rosbag.camera_info");
    }

    /** ROS 2 names types pkg/msg/Name, ROS 1 pkg/Name. */
    static String normalType(String type) { return type.replace("/msg/", "/"); }

    static Kind kindOf(String type) {
        return switch (normalType(type)) {
            case EVENT_ARRAY, EVENT_PACKET -> Kind.EVENTS;
            case IMAGE -> Kind.IMAGE;
            case IMU -> Kind.IMU;
            case CAMERA_INFO -> Kind.CAMERA_INFO;
            default -> null;
        };
    }

    /** The topic used for {@code k}, or null while none was chosen. */
    String topic(Kind k) { return chosen[k.ordinal()]; }

    /** Sensor width from the first event message (0 before one was seen). */
    int width() { return width; }
    int height() { return height; }
    CameraCalibration calibration() { return calibration; }

    /** True when messages on {@code topic} of {@code type} are the ones used (choosing it if its kind has none yet). */
    private boolean selected(String topic, Kind k) {
        String c = chosen[k.ordinal()];
        if (c == null) {
            chosen[k.ordinal()] = topic;
            return true;
        }
        return c.equals(topic);
    }

    /**
     * Decodes one message into {@code out}; messages of other types are ignored (they are not
     * recording data). Throws {@link RosMsg.TooShort} when the message is shorter than its fields.
     */
    void message(String topic, String type, ByteBuffer b, int off, int len, boolean cdr, Batch out) throws RosMsg.TooShort {
        Kind k = kindOf(type);
        if (k == null) return;
        if (!selected(topic, k)) {
            dropped.increment("other_topic:" + topic);
            return;
        }
        RosMsg m = msg.reset(b, off, len, cdr);
        switch (normalType(type)) {
            case EVENT_ARRAY -> eventArray(m, out.events());
            case EVENT_PACKET -> eventPacket(m, out);
            case IMAGE -> image(m, out);
            case IMU -> imu(m, out);
            case CAMERA_INFO -> cameraInfo(m);
            default -> { }
        }
    }

    /** Counts a message of a kind aerkit reads, on a read topic, that could not be decoded. */
    void undecodable(String topic, String type, String encoding) {
        Kind k = kindOf(type);
        if (k == null) return;
        String c = chosen[k.ordinal()];
        if (c != null && !c.equals(topic)) {   // (not chosen here: a topic aerkit cannot decode is no choice)
            dropped.increment("other_topic:" + topic);
            return;
        }
        dropped.increment("undecodable_message:" + topic + " (" + encoding + ")");
    }

    /**
     * Only the size of an event message (for the geometry at open): width and height of the first
     * EventArray or EventPacket, and the calibration of a CameraInfo.
     */
    void peek(String topic, String type, ByteBuffer b, int off, int len, boolean cdr) throws RosMsg.TooShort {
        Kind k = kindOf(type);
        if (k == null) return;
        String c = chosen[k.ordinal()];
        if (c != null && !c.equals(topic)) return;
        RosMsg m = msg.reset(b, off, len, cdr);
        if (k == Kind.EVENTS && width == 0) {
            m.header();
            long h = m.u32("height");
            long w = m.u32("width");
            setSize(w, h);
        } else if (k == Kind.CAMERA_INFO && calibration == null) {
            cameraInfo(m);
        }
    }

    private void setSize(long w, long h) throws RosMsg.TooShort {
        if (w <= 0 || h <= 0 || w > 32767 || h > 32767) throw new RosMsg.TooShort("an impossible sensor size " + w + "x" + h);
        if (width == 0) {
            width = (int) w;
            height = (int) h;
        }
    }

    private void eventArray(RosMsg m, EventPacket ev) throws RosMsg.TooShort {
        m.header();
        long h = m.u32("height");
        long w = m.u32("width");
        setSize(w, h);
        int n = m.length(13, "events[]");
        ev.ensureCapacity(ev.size() + n);
        long[] ts = ev.timestamps();
        short[] xs = ev.xs();
        short[] ys = ev.ys();
        byte[] ps = ev.polarities();
        int k = ev.size();
        ByteBuffer b = m.buffer();
        int p = m.position();
        long last = lastEventT;
        long clamped = 0, outside = 0;
        final int sw = width, sh = height;
        if (!m.cdr()) {
            // ROS 1: packed {uint16 x, uint16 y, uint32 sec, uint32 nsec, uint8 polarity}
            for (int i = 0; i < n; i++, p += 13) {
                int x = b.getShort(p) & 0xFFFF;
                int y = b.getShort(p + 2) & 0xFFFF;
                long t = (b.getInt(p + 4) & 0xFFFFFFFFL) * 1_000_000L + (b.getInt(p + 8) & 0xFFFFFFFFL) / 1000L;
                if (x >= sw || y >= sh) { outside++; continue; }
                if (t < last) { t = last; clamped++; }
                last = t;
                ts[k] = t; xs[k] = (short) x; ys[k] = (short) y; ps[k] = b.get(p + 12) != 0 ? (byte) 1 : 0;
                k++;
            }
            m.position(p);
        } else {
            // CDR: x, y aligned to 2; the Time's int32 sec and uint32 nanosec aligned to 4; bool
            for (int i = 0; i < n; i++) {
                int x = m.u16("an event's x");
                int y = m.u16("an event's y");
                long t = m.timeUs("an event's ts");
                int pol = m.u8("an event's polarity");
                if (x >= sw || y >= sh) { outside++; continue; }
                if (t < last) { t = last; clamped++; }
                last = t;
                ts[k] = t; xs[k] = (short) x; ys[k] = (short) y; ps[k] = pol != 0 ? (byte) 1 : 0;
                k++;
            }
        }
        ev.setSize(k);
        lastEventT = last;
        adjusted.add("time_clamped", clamped);
        dropped.add("outside_sensor", outside);
    }

    private void eventPacket(RosMsg m, Batch out) throws RosMsg.TooShort {
        m.header();
        long h = m.u32("height");
        long w = m.u32("width");
        setSize(w, h);
        m.u64("seq");
        long timeBase = m.u64("time_base");
        String encoding = m.string("encoding");
        boolean bigEndian = m.u8("is_bigendian") != 0;
        int n = m.length(1, "events[]");
        if (encoding.equals("mono")) {
            mono(m.buffer(), m.position(), n, timeBase, bigEndian, out.events());
            m.position(m.position() + n);
            return;
        }
        if (!encoding.equals("evt3")) {
            dropped.increment("event_packet_encoding_" + encoding);
            return;
        }
        if (evt3 == null) evt3 = new Evt3Stream(width, height);
        EventPacket ev = out.events();
        int before = ev.size();
        long clampedBefore = evt3.clamped();
        evt3.decode(m.buffer(), m.position(), n, ev, out.triggers());
        evt3.flushCounts(dropped);
        adjusted.add("time_clamped", evt3.clamped() - clampedBefore);
        if (ev.size() > before) lastEventT = ev.t(ev.size() - 1);
    }

    /**
     * The {@code mono} encoding of event_camera_msgs (libcaer_driver's): one 64-bit word per event in
     * the message's byte order, bits 0–31 the time after {@code time_base} in ns, 32–47 x, 48–62 y,
     * bit 63 the polarity; times in ns, here µs. A word cut off at the end of the data is counted
     * ({@code mono_partial_word}), as are events outside the sensor; a time before the last event's
     * is clamped like every other message's.
     */
    private void mono(ByteBuffer b, int p, int n, long timeBaseNs, boolean bigEndian, EventPacket ev) {
        ByteBuffer words = b.duplicate().order(bigEndian ? java.nio.ByteOrder.BIG_ENDIAN : java.nio.ByteOrder.LITTLE_ENDIAN);
        int count = n / 8;
        if (n % 8 != 0) dropped.increment("mono_partial_word");
        ev.ensureCapacity(ev.size() + count);
        long[] ts = ev.timestamps();
        short[] xs = ev.xs();
        short[] ys = ev.ys();
        byte[] ps = ev.polarities();
        int k = ev.size();
        long last = lastEventT;
        long clamped = 0, outside = 0;
        for (int i = 0; i < count; i++, p += 8) {
            long w = words.getLong(p);
            int x = (int) (w >>> 32) & 0xFFFF;
            int y = (int) (w >>> 48) & 0x7FFF;
            long t = Math.floorDiv(timeBaseNs + (w & 0xFFFFFFFFL), 1000L);
            if (x >= width || y >= height) { outside++; continue; }
            if (t < last) { t = last; clamped++; }
            last = t;
            ts[k] = t; xs[k] = (short) x; ys[k] = (short) y; ps[k] = (byte) (w >>> 63);
            k++;
        }
        ev.setSize(k);
        lastEventT = last;
        adjusted.add("time_clamped", clamped);
        dropped.add("outside_sensor", outside);
    }

    private static final String[] IMAGE_ENCODINGS = {"mono8", "8uc1", "rgb8", "bgr8"};

    private void image(RosMsg m, Batch out) throws RosMsg.TooShort {
        long t = m.header();
        long h = m.u32("height");
        long w = m.u32("width");
        String enc = m.string("encoding").toLowerCase(Locale.ROOT);
        m.u8("is_bigendian");
        long step = m.u32("step");
        int n = m.length(1, "data[]");
        int ch = enc.equals("rgb8") || enc.equals("bgr8") ? 3 : 1;
        if (!List.of(IMAGE_ENCODINGS).contains(enc)) {
            dropped.increment("image_encoding_" + enc);
            m.position(m.position() + n);
            return;
        }
        if (w <= 0 || h <= 0 || w > 32767 || h > 32767 || step < w * ch || step * h > n) {
            throw new RosMsg.TooShort("an image of " + w + "x" + h + " " + enc + " with step " + step + " and " + n + " data bytes");
        }
        int iw = (int) w, ih = (int) h;
        byte[] px = new byte[iw * ih];
        ByteBuffer b = m.buffer();
        int base = m.position();
        for (int r = 0; r < ih; r++) {
            int row = base + (int) (r * step);
            if (ch == 1) {
                b.get(row, px, r * iw, iw);
            } else {
                boolean rgb = enc.equals("rgb8");
                for (int c = 0; c < iw; c++) {
                    int q = row + 3 * c;
                    int c0 = b.get(q) & 0xFF, c1 = b.get(q + 1) & 0xFF, c2 = b.get(q + 2) & 0xFF;
                    int red = rgb ? c0 : c2, blue = rgb ? c2 : c0;
                    // ITU-R BT.601 luma, as OpenCV's RGB2GRAY
                    px[r * iw + c] = (byte) Math.round(0.299 * red + 0.587 * c1 + 0.114 * blue);
                }
            }
        }
        m.position(base + n);
        // the stamp is the start of exposure (rpg_dvs_ros); the bag does not carry the exposure's end
        out.frames().add(Frame.of8Bit(t, t, t, iw, ih, 1, 0, 0, px));
    }

    private void imu(RosMsg m, Batch out) throws RosMsg.TooShort {
        long t = m.header();
        m.skipF64(4 + 9, "orientation and its covariance");
        double gx = m.f64("angular_velocity.x"), gy = m.f64("angular_velocity.y"), gz = m.f64("angular_velocity.z");
        m.skipF64(9, "angular_velocity_covariance");
        double ax = m.f64("linear_acceleration.x"), ay = m.f64("linear_acceleration.y"), az = m.f64("linear_acceleration.z");
        m.skipF64(9, "linear_acceleration_covariance");
        double deg = 180.0 / Math.PI;
        out.imu().add(t, (float) (ax / G), (float) (ay / G), (float) (az / G),
                (float) (gx * deg), (float) (gy * deg), (float) (gz * deg), Float.NaN);
    }

    private void cameraInfo(RosMsg m) throws RosMsg.TooShort {
        m.header();
        long h = m.u32("height");
        long w = m.u32("width");
        String model = m.string("distortion_model");
        int nd = m.length(8, "D[]");
        double[] d = new double[nd];
        for (int i = 0; i < nd; i++) d[i] = m.f64("D[" + i + "]");
        double[] k = new double[9];
        for (int i = 0; i < 9; i++) k[i] = m.f64("K[" + i + "]");
        m.skipF64(9 + 12, "R and P");
        if (calibration != null) return;
        CameraCalibration.Distortion dist;
        boolean allZero = true;
        for (double v : d) allZero &= v == 0;
        switch (model.toLowerCase(Locale.ROOT)) {
            case "plumb_bob", "radtan" -> dist = allZero ? CameraCalibration.Distortion.NONE : CameraCalibration.Distortion.RADTAN;
            case "equidistant", "fisheye" -> dist = allZero ? CameraCalibration.Distortion.NONE : CameraCalibration.Distortion.EQUIDISTANT;
            case "", "none" -> dist = CameraCalibration.Distortion.NONE;
            default -> {
                if (allZero) {
                    dist = CameraCalibration.Distortion.NONE;
                } else {
                    dropped.increment("camera_info_model_" + model);
                    return;
                }
            }
        }
        try {
            boolean sized = w > 0 && h > 0 && w <= 32767 && h <= 32767;
            calibration = CameraCalibration.of(k[0], k[4], k[2], k[5], dist, dist == CameraCalibration.Distortion.NONE ? new double[0] : d,
                    sized ? (int) w : 0, sized ? (int) h : 0, source + " (CameraInfo)");
        } catch (IllegalArgumentException e) {
            throw new RosMsg.TooShort("a CameraInfo the calibration cannot take: " + e.getMessage());
        }
    }
}
