package io.aerkit.marker;

import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * One packet the marker decoder processed: a row of {@code packets.csv},
 * {@code t_start_us,t_end_us,events,candidates,detections}. Every packet gets a row, with or
 * without detections, so that an evaluation knows which packets were looked at.
 *
 * @param events     events in the packet (inside the sensor)
 * @param candidates quads that reached the cell read-out
 * @param detections markers decoded (rows of markers.csv with {@code t_us == endUs})
 */
public record MarkerPackets(long startUs, long endUs, int events, int candidates, int detections) implements Result {
    /** The result kind: packets.csv, one row per packet. */
    public static final ResultKind<MarkerPackets> KIND = new ResultKind<>("packets", "packets.csv",
            "t_start_us,t_end_us,events,candidates,detections", MarkerPackets.class, MarkerPackets::appendRow);

    @Override public long timeUs() { return endUs; }

    /** Nothing to draw: the decoded quads are {@link MarkerDetections}. */
    @Override public void draw(OverlayCanvas canvas) { }

    public static void appendRow(MarkerPackets p, StringBuilder out) {
        out.append(p.startUs).append(',').append(p.endUs).append(',').append(p.events).append(',')
                .append(p.candidates).append(',').append(p.detections).append('\n');
    }
}
