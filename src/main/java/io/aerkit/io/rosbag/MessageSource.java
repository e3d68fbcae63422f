package io.aerkit.io.rosbag;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;

/**
 * The messages of a bag in storage order, a piece at a time (a ROS 1 chunk, an MCAP chunk, a run of
 * .db3 rows). A source that meets damage has handed every complete message before it to the sink,
 * then throws a {@link io.aerkit.io.RecordingFormatException} naming the file, the record or chunk
 * offset and the problem.
 */
interface MessageSource extends Closeable {
    /** Receives one serialised message. */
    @FunctionalInterface
    interface Sink {
        void message(String topic, String type, ByteBuffer buf, int off, int len, boolean cdr) throws RosMsg.TooShort;

        /**
         * A message aerkit cannot decode (an MCAP channel or a rosbag2 topic in a serialisation
         * other than CDR and ROS 1, or a row without data), so it can be counted, not lost silently.
         */
        default void undecodable(String topic, String type, String encoding) { }
    }

    /** Hands the messages of the next piece to {@code sink}; false at the end (having handed none). */
    boolean next(Sink sink) throws IOException;

    /** Back to the first message. */
    void rewind() throws IOException;

    /**
     * The message types of every topic in the storage, when it lists them up front (a ROS 1 bag's
     * index, the .db3 topics table); null when only reading to the end would tell.
     */
    default java.util.Set<String> types() throws IOException { return null; }
}
