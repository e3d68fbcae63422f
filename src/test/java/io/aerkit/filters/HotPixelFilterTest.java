package io.aerkit.filters;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** hotpixel on the translating bars with injected hot pixels, scored by the events' labels. */
class HotPixelFilterTest {
    private static final long LEARN_US = 500_000;

    /** Twelve hot pixels, 300 Hz to 3 kHz: two side by side, some on the bars' path, one in a corner. */
    private static LabelledStream barsWithHotPixels() {
        return new LabelledStream.Builder("translating-bars", 1_500_000, 9)
                .hotPixel(100, 60, 300).hotPixel(101, 60, 800)
                .hotPixel(60, 90, 1000).hotPixel(150, 120, 3000)
                .hotPixel(0, 0, 500).hotPixel(239, 179, 400)
                .hotPixel(20, 170, 2000).hotPixel(210, 15, 600)
                .hotPixel(120, 89, 350).hotPixel(80, 30, 1500)
                .hotPixel(180, 150, 700).hotPixel(5, 100, 900)
                .build();
    }

    @Test
    void removesTheHotPixelsAfterLearning() {
        LabelledStream s = barsWithHotPixels();
        HotPixelFilter f = new HotPixelFilter();
        boolean[] pass = s.passed(f, 4096);
        double hot = s.removed(pass, LabelledStream.HOT, LEARN_US);
        double others = s.removed(pass, LabelledStream.SCENE, LEARN_US);
        System.out.printf("hotpixel on %s: %d hot pixels found; after learning %.4f of hot events removed, %.5f of the others%n",
                s, f.hotPixels(), hot, others);
        assertTrue(f.learned());
        assertEquals(12, f.hotPixels(), "hot pixels found");
        assertTrue(hot >= 0.99, "hot-pixel events removed after learning: " + hot);
        assertTrue(others <= 0.005, "other events removed after learning: " + others);
        assertEquals(0, removedBefore(s, pass), "nothing removed while learning");
    }

    @Test
    void aHigherRatioFindsOnlyTheFastest() {
        LabelledStream s = barsWithHotPixels();
        HotPixelFilter f = new HotPixelFilter();
        f.parameters().set("ratio", "1000");         // 1000 × (median + 1) events in 0.5 s: only the 3 kHz pixel
        s.passed(f, 1000);
        assertEquals(1, f.hotPixels());
    }

    /** Events before the end of learning that did not pass. */
    private static long removedBefore(LabelledStream s, boolean[] pass) {
        long start = s.events.t(0);
        long r = 0;
        for (int i = 0; i < pass.length && s.events.t(i) - start < LEARN_US; i++) if (!pass[i]) r++;
        return r;
    }
}
