package io.aerkit.track;

/** What a tracker's feature shows to the published {@link TrackUpdates}: id, pose and trail. */
public interface TrackedFeature {
    int id();

    /** Reference point (the corner) now, px (pixel centres at integers). */
    double x();

    double y();

    /** Rotation since the frame the feature came from, rad (positive from +x towards +y). */
    double theta();

    /** The last trail positions, oldest first, into xy (x0, y0, x1, ...; room for {@link Trail#SIZE}); returns how many. */
    int trail(float[] xy);
}
