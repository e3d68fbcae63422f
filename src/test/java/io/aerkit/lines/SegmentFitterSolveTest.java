package io.aerkit.lines;

import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;
import java.util.function.BooleanSupplier;
import java.util.function.Function;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The unrolled 4×4 Cholesky solves against the general one: the same outcome and the same bits. */
class SegmentFitterSolveTest {
    @Test
    void unrolledSolveIsTheGeneralOne() {
        SegmentFitter f = new SegmentFitter();
        assertTied(11, f, rnd -> {
            // B·Bᵀ plus a diagonal that is sometimes negative (not positive definite), scaled widely
            double[] b = new double[16];
            for (int i = 0; i < 16; i++) b[i] = rnd.nextDouble(-1, 1) * Math.pow(10, rnd.nextInt(-3, 4));
            double shift = rnd.nextDouble() < 0.3 ? -rnd.nextDouble(0, 2) : 0;
            double[] m = new double[16];
            for (int i = 0; i < 4; i++) {
                for (int j = 0; j < 4; j++) {
                    double s = 0;
                    for (int k = 0; k < 4; k++) s += b[i * 4 + k] * b[j * 4 + k];
                    m[i * 4 + j] = s + (i == j ? shift : 0);
                }
            }
            return m;
        }, () -> f.solve(4), f::solve4);
    }

    @Test
    void unitSolveIsTheUnrolledOneWhenTheFirstEntryIsOne() {
        SegmentFitter f = new SegmentFitter();
        assertTied(12, f, rnd -> {
            // the timed fit's structure: a[0] = 1 (and a[10] = 1, a[2] = 0 mostly), the rest random
            double[] m = new double[16];
            double[] v = new double[10];
            for (int i = 0; i < 10; i++) v[i] = rnd.nextDouble(-1, 1) * Math.pow(10, rnd.nextInt(-3, 3));
            int k = 0;
            for (int i = 0; i < 4; i++) for (int j = i; j < 4; j++) { m[i * 4 + j] = v[k]; m[j * 4 + i] = v[k]; k++; }
            m[0] = 1;
            if (rnd.nextDouble() < 0.8) { m[10] = 1; m[2] = m[8] = 0; }
            m[5] = Math.abs(m[5]) + rnd.nextDouble(0, 2);
            m[15] = Math.abs(m[15]) + rnd.nextDouble(0, 2);
            return m;
        }, f::solve4, f::solve4Unit);
    }

    /**
     * 20,000 random systems (matrices from {@code system}, random right-hand sides) solved by
     * {@code reference} and by {@code fast}: the same outcome, the same bits; both outcomes common.
     */
    private static void assertTied(long seed, SegmentFitter f, Function<SplittableRandom, double[]> system,
                                   BooleanSupplier reference, BooleanSupplier fast) {
        SplittableRandom rnd = new SplittableRandom(seed);
        int solved = 0, refused = 0;
        for (int n = 0; n < 20_000; n++) {
            double[] m = system.apply(rnd);
            double[] r = {rnd.nextDouble(-5, 5), rnd.nextDouble(-5, 5), rnd.nextDouble(-5, 5), rnd.nextDouble(-5, 5)};
            System.arraycopy(m, 0, f.a, 0, 16);
            System.arraycopy(r, 0, f.rhs, 0, 4);
            java.util.Arrays.fill(f.beta, Double.NaN);
            boolean expectedOutcome = reference.getAsBoolean();
            double[] expected = f.beta.clone();
            java.util.Arrays.fill(f.beta, Double.NaN);
            boolean outcome = fast.getAsBoolean();
            assertEquals(expectedOutcome, outcome, "outcome of case " + n);
            if (expectedOutcome) {
                solved++;
                for (int i = 0; i < 4; i++) {
                    assertEquals(Double.doubleToRawLongBits(expected[i]), Double.doubleToRawLongBits(f.beta[i]), "case " + n + ", beta " + i);
                }
            } else {
                refused++;
            }
        }
        assertTrue(solved > 1000 && refused > 1000, "solved " + solved + ", refused " + refused);
    }
}
