package io.aerkit.lines;

import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * ELiSeD's defaults on the two scenes of issue 27 (slow stop-and-go motion, flickering lamps),
 * scored against exact truth, against the same detector with the new mechanism turned off.
 */
class ElisedChallengeScenesTest {
    private static final Map<String, String> SLOW_NOISE = Map.of("thresholdSigma", "0.05", "noiseRateHz", "0.2");

    @Test
    void flatBurstsOfFlickeringLampsGiveNoSegment() {
        SimRun def = SimRun.run("flicker-bars", Map.of(), Map.of(), Map.of(), 300_000, 20_000);
        String m = "defaults: " + def.eval.report();
        System.out.println("flicker-bars " + m + " " + def.support.report());
        assertTrue(def.eval.precision() >= 0.95, m);
        assertTrue(def.eval.coverage() >= 0.99, m);
        assertTrue(def.eval.meanOffsetPx() <= 0.8, m);
        // without the flatness test the lamps' bursts become segments
        SimRun off = SimRun.run("flicker-bars", Map.of(), Map.of(), Map.of("minSlownessUsPerPx", "0"), 300_000, 20_000);
        System.out.println("flicker-bars minSlownessUsPerPx=0: " + off.eval.report());
        assertTrue(off.eval.precision() < 0.5, "minSlownessUsPerPx=0: " + off.eval.report());
    }

    @Test
    void membersAgeOutOfSlowEdgesRegions() {
        SimRun def = SimRun.run("stop-and-go-square", Map.of(), SLOW_NOISE, Map.of(), 4_000_000, 500_000);
        SimRun off = SimRun.run("stop-and-go-square", Map.of(), SLOW_NOISE, Map.of("memberAgeUs", "0"), 4_000_000, 500_000);
        String m = "defaults: " + def.eval.report() + " " + def.support.report() + "; memberAgeUs=0: " + off.eval.report() + " " + off.support.report();
        System.out.println("stop-and-go-square " + m);
        // measured 2026-12-24 (13:00): precision 0.957 (0.85 with memberAgeUs=0), coverage 0.985
        // (0.994), offset 0.47 px (0.91): the goals, all at once
        assertTrue(def.eval.meanOffsetPx() <= 0.8, m);
        assertTrue(def.eval.precision() >= 0.95 && def.eval.precision() > off.eval.precision() + 0.05, m);
        assertTrue(def.eval.coverage() >= 0.95, m);
        assertTrue(def.support.support() > off.support.support(), m);
    }
}
