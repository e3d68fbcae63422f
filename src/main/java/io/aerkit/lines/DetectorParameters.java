package io.aerkit.lines;

import io.aerkit.pipeline.Parameter.ChoiceParam;
import io.aerkit.pipeline.Parameter.DoubleParam;
import io.aerkit.pipeline.Parameter.IntParam;
import io.aerkit.pipeline.Parameter.LongParam;
import io.aerkit.pipeline.Parameters;

import java.util.List;

/**
 * The parameters of an {@link ElisedDetector} that every filter built on it offers (buffer,
 * gradient, clustering, split), declared once on the filter's {@link Parameters} and applied to
 * the detector at each packet.
 */
final class DetectorParameters {
    final IntParam bufferSize;
    final IntParam pixelsPerBufferedEvent;
    final DoubleParam toleranceDeg;
    final ChoiceParam sobelSize;
    final LongParam maxAgeUs;
    final LongParam memberAgeUs;
    final DoubleParam minSlownessUsPerPx;
    final IntParam minNeighbours;
    final IntParam minSupport;
    final DoubleParam widthToSplitPx;
    final ChoiceParam clustering;

    /** The buffer size for a width × height sensor (ElisedConfig.bufferSizeFor). */
    int bufferSizeFor(io.aerkit.event.SensorGeometry g) {
        return ElisedConfig.bufferSizeFor(bufferSize.get(), pixelsPerBufferedEvent.get(), g.width(), g.height());
    }

    /** @param d the filter's defaults (ElisedConfig: the split width depends on what the filter measures) */
    DetectorParameters(Parameters params, ElisedConfig d) {
        // structural: the buffer is allocated at reset (or initialize), not at the next packet
        bufferSize = params.intParam("bufferSize", d.bufferSize, 16, 4_000_000, "events",
                "Events kept in the count-based buffer (paper 2500-8000); takes effect at the next reset").takesEffectAtReset();
        pixelsPerBufferedEvent = params.intParam("pixelsPerBufferedEvent", d.pixelsPerBufferedEvent, 0, 1_000_000, "px",
                "The buffer holds at least one event per this many sensor pixels (0: bufferSize alone); takes effect at the next reset").takesEffectAtReset();
        toleranceDeg = params.doubleParam("toleranceDeg", d.toleranceDeg, 1, 90, "°",
                "Angle tolerance rho for joining a neighbour or region (paper 23, jAER 22.5)");
        sobelSize = params.choiceParam("sobelSize", Integer.toString(d.sobelSize), List.of("3", "5"),
                "Sobel kernel for the level-line angle: 3 (paper) or 5 (jAER), normalised by the taps used");
        maxAgeUs = params.longParam("maxAgeUs", d.maxAgeUs, 1, 60_000_000, "µs",
                "Neighbours older than this are ignored in the gradient (jAER 40 ms)");
        memberAgeUs = params.longParam("memberAgeUs", d.memberAgeUs, 0, 60_000_000, "µs",
                "Members older than half this before their region's mean member time leave it; pixels this much older than an event are no candidates (0: never)");
        minSlownessUsPerPx = params.doubleParam("minSlownessUsPerPx", d.minSlownessUsPerPx, 0, 1e9, "µs/px",
                "No angle where the time surface is flatter than this (a flickering lamp's burst; 50 µs/px: an edge at 20,000 px/s; 0: off)");
        minNeighbours = params.intParam("minNeighbours", d.minNeighbours, 1, 8, "px",
                "Candidate neighbours needed to found a new support region");
        minSupport = params.intParam("minSupport", d.minSupport, 3, 1_000_000, "px",
                "Support pixels a region needs before it is reported");
        widthToSplitPx = params.doubleParam("widthToSplitPx", d.widthToSplitPx, 1, 10_000, "px",
                "Regions wider than this (residual width of a line fit) are split along their line (paper 15)");
        clustering = params.choiceParam("clustering", d.guardedMerges ? "aerkit" : "paper", List.of("aerkit", "paper"),
                "aerkit: polarity-aware, established regions merge only when on one line; paper: all candidates join the oldest");
    }

    /** Sets the current values on {@code d} (the buffer size is the caller's: it needs a new detector, made at reset). */
    void applyTo(ElisedDetector d) {
        d.setToleranceDeg(toleranceDeg.get());
        d.setSobelSize(Integer.parseInt(sobelSize.get()));
        d.setMaxAgeUs(maxAgeUs.get());
        d.setMemberAgeUs(memberAgeUs.get());
        d.setMinSlownessUsPerPx(minSlownessUsPerPx.get());
        d.setMinNeighbours(minNeighbours.get());
        d.setMinSupport(minSupport.get());
        d.setWidthToSplitPx(widthToSplitPx.get());
        d.setGuardedMerges(clustering.get().equals("aerkit"));
    }
}
