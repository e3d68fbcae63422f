package io.aerkit.io.rosbag;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.event.Batch;
import io.aerkit.event.DropCounts;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.AbstractRecordingReader;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingFormatException;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;

/**
 * Reads the events, frames, IMU samples and camera info of a ROS 1 or ROS 2 bag from a
 * {@link MessageSource}, one storage piece per {@link #decodeNext} call. At open the first pieces
 * are decoded (and kept for the first reads) until the sensor size (the first event message's width
 * and height, else the CameraInfo's) and the CameraInfo are known; a CameraInfo further in is
 * looked for in the next pieces, and reading goes on from where the decoding stopped.
 */
public final class RosBagReader extends AbstractRecordingReader {
    /** How many pieces the open-time look goes through for a CameraInfo after the size is known. */
    private static final int PEEK_PIECES = 64;
    /** Pieces decoded and kept at open, after the first event message, while no CameraInfo came. */
    private static final int PREFETCH_PIECES = 2;

    private final java.util.ArrayDeque<Batch> prefetched = new java.util.ArrayDeque<>();
    private RecordingFormatException prefetchError;

    private final String format;
    private final MessageSource source;
    private final RosTopics topics;
    private final SensorGeometry geometry;
    private final CameraCalibration calibration;

    RosBagReader(Path path, ReadOptions options, String format, MessageSource source) throws IOException {
        super(path, options);
        this.format = format;
        this.source = source;
        this.topics = new RosTopics(options, dropped, String.valueOf(path.getFileName()));
        try {
            // the first pieces are decoded for real and kept, until an event message gave the size
            // and a CameraInfo the calibration (or PREFETCH_PIECES more pieces showed none)
            int after = 0;
            while (topics.width() == 0 || topics.calibration() == null && after < PREFETCH_PIECES) {
                Batch b = new Batch();
                prefetched.add(b);
                boolean more;
                try {
                    more = source.next(reading(b));
                } catch (RecordingFormatException e) {
                    if (topics.width() == 0) throw e;   // damage before any event message: nothing to read
                    prefetchError = e;
                    break;
                }
                if (!more) {
                    prefetched.removeLast();
                    break;
                }
                if (topics.width() > 0) after++;
            }
            CameraCalibration cal = topics.calibration();
            if (cal == null && prefetchError == null && topics.width() > 0 && mayHaveCameraInfo()) cal = lookFurther(options, path);
            int w = topics.width(), h = topics.height();
            if (w == 0 && cal != null && cal.hasImageSize()) {
                w = cal.width();
                h = cal.height();
            }
            if (w == 0) {
                throw new RecordingFormatException(path, 0, "no " + RosTopics.EVENT_ARRAY + " or " + RosTopics.EVENT_PACKET
                        + " message (nor a CameraInfo) gives the sensor size"
                        + (options.formatOptions().containsKey("rosbag.events") ? " on topic " + options.formatOption("rosbag.events", "") : ""));
            }
            this.geometry = SensorGeometry.of(w, h);
            this.calibration = cal;
        } catch (IOException | RuntimeException e) {
            source.close();
            throw e;
        }
    }

    /** False when the storage lists its topics' types and none is a CameraInfo. */
    private boolean mayHaveCameraInfo() throws IOException {
        java.util.Set<String> types = source.types();
        if (types == null) return true;
        for (String t : types) if (RosTopics.kindOf(t) == RosTopics.Kind.CAMERA_INFO) return true;
        return false;
    }

    /**
     * A CameraInfo later in the bag: up to PEEK_PIECES more pieces are looked through (sizes and
     * CameraInfo only), then the source goes back to where the prefetch stopped.
     */
    private CameraCalibration lookFurther(ReadOptions options, Path path) throws IOException {
        RosTopics look = new RosTopics(options, new DropCounts(), String.valueOf(path.getFileName()));
        int pieces = 0;
        try {
            while (look.calibration() == null && pieces < PEEK_PIECES
                    && source.next((t, ty, b, off, len, cdr) -> look.peek(t, ty, b, off, len, cdr))) {
                pieces++;
            }
        } catch (RecordingFormatException e) {
            // met again, in order, when reading gets there
        }
        source.rewind();
        for (int k = 0; k < prefetched.size(); k++) source.next((t, ty, b, off, len, cdr) -> { });
        return look.calibration();
    }

    @Override public String format() { return format; }
    @Override public SensorGeometry geometry() { return geometry; }
    @Override public Optional<CameraCalibration> calibration() { return Optional.ofNullable(calibration); }
    @Override public DropCounts adjusted() { return topics.adjusted; }

    /** The topic read for events (null when none delivered a message yet). */
    public String eventTopic() { return topics.topic(RosTopics.Kind.EVENTS); }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        Batch kept = prefetched.poll();
        if (kept != null) {
            chunk.events().swapContents(kept.events());
            chunk.frames().addAll(kept.frames());
            chunk.imu().addAll(kept.imu());
            chunk.triggers().addAll(kept.triggers());
            return true;
        }
        if (prefetchError != null) {
            RecordingFormatException e = prefetchError;
            prefetchError = null;
            throw e;
        }
        return source.next(reading(chunk));
    }

    /** The sink that decodes into {@code out} and counts what cannot be decoded. */
    private MessageSource.Sink reading(Batch out) {
        return new MessageSource.Sink() {
            @Override
            public void message(String topic, String type, java.nio.ByteBuffer buf, int off, int len, boolean cdr) throws RosMsg.TooShort {
                topics.message(topic, type, buf, off, len, cdr, out);
            }

            @Override
            public void undecodable(String topic, String type, String encoding) { topics.undecodable(topic, type, encoding); }
        };
    }

    @Override
    public void close() throws IOException { source.close(); }
}
