package io.aerkit.lines;

import java.util.Map;

final class SimDebug {
    public static void main(String[] a) {
        SimRun r = SimRun.run(a[0], SimRun.parse(a[1]), SimRun.parse(a.length > 2 ? a[2] : ""), Long.parseLong(System.getProperty("dur","300000")), 20_000);
        int k = 0;
        for (SegmentSnapshot s : r.snapshots) {
            if (k++ % Integer.getInteger("every", 10) != 0) continue;
            StringBuilder sb = new StringBuilder("t=" + s.timeUs());
            for (int i = 0; i < s.size(); i++) {
                sb.append(String.format(" [%d n=%d L=%.0f a=%.0f]", s.id(i), s.support(i), s.lengthPx(i),
                        Math.toDegrees(Math.atan2(s.y2(i) - s.y1(i), s.x2(i) - s.x1(i)))));
            }
            System.out.println(sb);
        }
    }
}
