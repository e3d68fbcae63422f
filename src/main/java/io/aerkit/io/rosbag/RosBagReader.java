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
 * are looked through for the sensor size (the first event message's width and height, else the
 * CameraInfo's) and the CameraInfo, then reading starts again from the first message.
 */
public final class RosBagReader extends AbstractRecordingReader {
    /** How many pieces the open-time look goes through for a CameraInfo after the size is known. */
    private static final int PEEK_PIECES = 64;

    private final String format;
    private final MessageSource source;
    private final RosTopics topics;
    private final SensorGeometry geometry;
    private final CameraCalibration calibration;

    RosBagReader(Path path, ReadOptions options, String format, MessageSource source) throws IOException {
        super(path, options);
        this.format = format;
        this.source = source;
        try {
            RosTopics look = new RosTopics(options, new DropCounts(), String.valueOf(path.getFileName()));
            int pieces = 0;
            try {
                while ((look.width() == 0 || look.calibration() == null && pieces < PEEK_PIECES)
                        && source.next((t, ty, b, off, len, cdr) -> look.peek(t, ty, b, off, len, cdr))) {
                    if (look.width() > 0) pieces++;
                }
            } catch (RecordingFormatException e) {
                if (look.width() == 0) throw e;   // damage before any event message: nothing to read
            }
            source.rewind();
            CameraCalibration cal = look.calibration();
            int w = look.width(), h = look.height();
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
            this.topics = new RosTopics(options, dropped, String.valueOf(path.getFileName()));
        } catch (IOException | RuntimeException e) {
            source.close();
            throw e;
        }
    }

    @Override public String format() { return format; }
    @Override public SensorGeometry geometry() { return geometry; }
    @Override public Optional<CameraCalibration> calibration() { return Optional.ofNullable(calibration); }
    @Override public DropCounts adjusted() { return topics.adjusted; }

    /** The topic read for events (null when none delivered a message yet). */
    public String eventTopic() { return topics.topic(RosTopics.Kind.EVENTS); }

    @Override
    protected boolean decodeNext(Batch chunk) throws IOException {
        return source.next((t, ty, b, off, len, cdr) -> topics.message(t, ty, b, off, len, cdr, chunk));
    }

    @Override
    public void close() throws IOException { source.close(); }
}
