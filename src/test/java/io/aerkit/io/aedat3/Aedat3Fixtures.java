package io.aerkit.io.aedat3;

/** Built AEDAT 3.1 content for tests in other packages (the fuzz test). */
public final class Aedat3Fixtures {
    private Aedat3Fixtures() { }

    /** A small file with every decoded packet type, a skipped type and tsOverflow above zero. */
    public static byte[] sample(int w, int h) {
        Aedat3Builder b = new Aedat3Builder("DAVIS346B");
        b.polarity(0, 4, new int[][] {{0, 0, 1, 100, 1}, {w - 1, h - 1, 0, 200, 1}, {1, 2, 1, 300, 0}});
        b.special(0, new int[][] {{2, 400}, {0, Integer.MAX_VALUE}});
        b.polarity(3, 2, new int[][] {{5, 6, 0, 50, 1}, {7, 8, 1, 60, 1}});
        short[] px = new short[w * h];
        b.frames(3, w, h, w, h, new int[][] {{1000, 3000}, {5000, 5400}}, new short[][] {px, px});
        b.imu6(3, new int[] {1500}, new float[][] {{0.1f, -1f, 0.2f, 1f, 2f, -3f, 36.5f}});
        b.packetHeader(5, 8, 4, 3, 1, 1, 1).text("xxxxxxxx");
        b.special(3, new int[][] {{1, 7100}});
        b.polarity(0, 1, new int[][] {{9, 9, 1, 70, 1}});
        return b.bytes();
    }
}
