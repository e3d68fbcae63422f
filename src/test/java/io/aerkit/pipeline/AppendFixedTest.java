package io.aerkit.pipeline;

import org.junit.jupiter.api.Test;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** ResultKind.appendFixed, which every result file's numbers go through, against BigDecimal's rounding. */
class AppendFixedTest {
    @Test
    void matchesHalfUpRoundingOfTheScaledValueForEveryDigitCount() {
        Random rnd = new Random(7);
        double[] fixed = {0, 1, -1, 0.5, -0.5, 0.0004, -0.0004, 0.0005, 12.3456789, -239.99995, 1e6 + 0.25};
        for (int digits = 1; digits <= 9; digits++) {
            for (int i = 0; i < fixed.length + 2000; i++) {
                double v = i < fixed.length ? fixed[i] : (rnd.nextDouble() - 0.5) * Math.pow(10, rnd.nextInt(7));
                StringBuilder sb = new StringBuilder();
                ResultKind.appendFixed(v, digits, sb);
                long scale = BigDecimal.TEN.pow(digits).longValueExact();
                long r = Math.round(v * scale);   // the rounding the writer documents: Math.round of the scaled value
                String expect = (r < 0 ? "-" : "") + BigDecimal.valueOf(Math.abs(r)).movePointLeft(digits).setScale(digits, RoundingMode.UNNECESSARY).toPlainString();
                assertEquals(expect, sb.toString(), "v=" + v + " digits=" + digits);
            }
        }
        StringBuilder three = new StringBuilder();
        ResultKind.appendFixed3(-0.0015, three);
        assertEquals("-0.001", three.toString());
    }
}
