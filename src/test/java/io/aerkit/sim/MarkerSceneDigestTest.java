package io.aerkit.sim;

import io.aerkit.event.SensorGeometry;
import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.security.MessageDigest;
import java.util.HexFormat;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * The marker scene renders exactly what it rendered when its cells came from OpenCV's marker image
 * inside {@code sim} (before the dictionaries moved to {@code io.aerkit.marker}): SHA-256 of the
 * rendered images (float bits, 40 instants over a pass) and of the truth corners, pinned from that
 * code (commit 4379fdb) for several dictionaries, ids, motions and rotations.
 */
class MarkerSceneDigestTest {
    @Test
    void renderedImagesAndCornersAreUnchanged() throws Exception {
        String d0 = digest("DICT_4X4_50", 7, "horizontal", 0, 64);
        String d1 = digest("DICT_ARUCO_MIP_36h12", 3, "vertical", 0, 64);
        String d2 = digest("DICT_ARUCO_ORIGINAL", 1000, "diagonal", 12.5, 64);
        String d3 = digest("DICT_6X6_250", 200, "horizontal", 0, 64);
        String d4 = digest("apriltag_36h11", 42, "vertical", -20, 72);
        String d5 = digest("DICT_7X7_1000", 999, "diagonal", 90, 80);
        String d6 = digest("DICT_APRILTAG_16h5", 29, "horizontal", 33, 50);
        String d7 = digest("DICT_5X5_1000", 512, "horizontal", 0, 64);
        String[] found = {d0, d1, d2, d3, d4, d5, d6, d7};
        for (int k = 0; k < found.length; k++) assertEquals(PINNED[k], found[k], "case " + k + ": the marker scene renders differently from the pinned code");
    }

    private static final String[] PINNED = {
        "3a814958ff1a7bcc9e5645c9c3b4e729743de86fd07e8cee08bbdcfcc7714db1",
        "8a7af8439d228d68ee042a86331498f51a9c7da1d35a76de5b50bc54dc9e5cc2",
        "f0e7ea18e6cce265703784facc192334110e6ffcbb302f4830d660c8767e3aff",
        "7a463c83eff3d4e04b013c75fee5122674a21c838372aa0b1624afe5c83b58f4",
        "8bf6f2c24eec6b60cb2777d04454d72cd73cf9f524d029ea074d85cdd4954685",
        "fbde94fe91457ab658d9e08722601089b564d2a67fee42a765cfa3107ad4c90a",
        "f473ff4e0b04ac99a2edaf1d758e52c0ecc06e6f69b17e5bbd40545126729965",
        "e02a3c37b6893efba31933e7f34412845b1576cff55af3a6c5d8d475832f8d37",
    };

    private static String digest(String dict, int id, String motion, double rotationDeg, double sizePx) throws Exception {
        Scene s = Scenes.create("marker");
        s.parameters().set("dictionary", dict);
        s.parameters().set("id", Integer.toString(id));
        s.parameters().set("motion", motion);
        s.parameters().set("rotationDeg", Double.toString(rotationDeg));
        s.parameters().set("sizePx", Double.toString(sizePx));
        SensorGeometry g = s.defaultGeometry();
        s.prepare(g, 1);
        MessageDigest md = MessageDigest.getInstance("SHA-256");
        float[] img = new float[g.pixels()];
        ByteBuffer buf = ByteBuffer.allocate(4 * img.length);
        for (int k = 0; k < 40; k++) {
            double t = 20_000.0 * k + 1234.5;
            s.render(t, img);
            buf.clear();
            for (float v : img) buf.putInt(Float.floatToRawIntBits(v));
            md.update(buf.array());
            ByteBuffer c = ByteBuffer.allocate(8 * 8);
            for (double v : ((MarkerTruth) s).cornersAt(t)) c.putLong(Double.doubleToRawLongBits(v));
            md.update(c.array());
        }
        md.update(((MarkerTruth) s).dictionary().getBytes(java.nio.charset.StandardCharsets.UTF_8));
        String hex = HexFormat.of().formatHex(md.digest());
        return hex;
    }
}
