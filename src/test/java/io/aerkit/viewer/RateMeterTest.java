package io.aerkit.viewer;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;

class RateMeterTest {
    @Test
    void speedIsShownOnlyWhenMeasuredOverEnoughProcessingTime() {
        // 259 events in 1.3 ms, the cold start after a seek: not shown
        assertEquals(0, RateMeter.speed(259, 1_339_000));
        assertEquals(0, RateMeter.speed(1_000_000, RateMeter.MIN_MEASURED_NANOS - 1));
        // 1 M events in 0.5 s of processing: 2 M events/s
        assertEquals(2e6, RateMeter.speed(1_000_000, 500_000_000), 1e-6);
        assertEquals(1e6 / (RateMeter.MIN_MEASURED_NANOS / 1e9), RateMeter.speed(1_000_000, RateMeter.MIN_MEASURED_NANOS), 1e-6);
    }
}
