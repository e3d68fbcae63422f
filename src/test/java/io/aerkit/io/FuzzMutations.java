package io.aerkit.io;

import java.util.Arrays;
import java.util.Random;

/** The byte mutations of the reader fuzz tests: bits flipped, ranges overwritten, cut, duplicated, filled. */
public final class FuzzMutations {
    private FuzzMutations() { }

    /** One to eight mutations of a copy of {@code src}. */
    public static byte[] mutate(byte[] src, Random r) {
        byte[] d = src.clone();
        int rounds = 1 + r.nextInt(8);
        for (int k = 0; k < rounds && d.length > 0; k++) {
            int at = r.nextInt(d.length);
            switch (r.nextInt(5)) {
                case 0 -> d[at] ^= (byte) (1 << r.nextInt(8));
                case 1 -> {
                    int len = Math.min(d.length - at, 1 + r.nextInt(64));
                    for (int i = 0; i < len; i++) d[at + i] = (byte) r.nextInt(256);
                }
                case 2 -> d = Arrays.copyOf(d, at);
                case 3 -> {
                    int len = Math.min(d.length - at, 1 + r.nextInt(256));
                    byte[] n = new byte[d.length + len];
                    System.arraycopy(d, 0, n, 0, at + len);
                    System.arraycopy(d, at, n, at + len, d.length - at);
                    d = n;
                }
                default -> Arrays.fill(d, at, Math.min(d.length, at + 1 + r.nextInt(32)), (byte) (r.nextBoolean() ? 0xFF : 0));
            }
        }
        return d;
    }
}
