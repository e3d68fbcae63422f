package io.aerkit.viewer;

import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.OverlayCanvas;
import io.aerkit.pipeline.Result;
import io.aerkit.pipeline.ResultKind;

/**
 * A test filter that publishes a line result (the principal axis of the events since its last
 * result, every 10 ms) so the viewer test can look for an overlay without knowing any real
 * algorithm. Draws in {@link #COLOR}, a colour no event rendering uses.
 */
final class LineProbeFilter extends AbstractEventFilter {
    static final int COLOR = 0xFF00FF;

    record Line(long timeUs, double x1, double y1, double x2, double y2) implements Result {
        @Override public void draw(OverlayCanvas c) { c.line(x1, y1, x2, y2, COLOR); }
    }

    static final ResultKind<Line> LINES = new ResultKind<>("probe_lines", "probe_lines.csv", "t_us,x1,y1,x2,y2", Line.class,
            (r, sb) -> sb.append(r.timeUs()).append(',').append(r.x1()).append(',').append(r.y1()).append(',')
                    .append(r.x2()).append(',').append(r.y2()).append('\n'));

    private double n, sx, sy, sxx, syy, sxy;
    private long nextUs = Long.MIN_VALUE;

    LineProbeFilter() {
        super("lineprobe", "Test filter: publishes the principal axis of recent events as a line");
        results.declare(LINES);
    }

    @Override protected void onInitialize(SensorGeometry g) { reset(); }

    @Override
    public void reset() {
        n = sx = sy = sxx = syy = sxy = 0;
        nextUs = Long.MIN_VALUE;
    }

    @Override
    public EventPacket filterPacket(EventPacket in) {
        for (int i = 0; i < in.size(); i++) {
            double x = in.x(i) + 0.5, y = in.y(i) + 0.5;
            n++; sx += x; sy += y; sxx += x * x; syy += y * y; sxy += x * y;
            long t = in.t(i);
            if (nextUs == Long.MIN_VALUE) nextUs = t + 10_000;
            if (t >= nextUs && n > 20) {
                publish(t);
                nextUs = t + 10_000;
            }
        }
        return in;
    }

    private void publish(long t) {
        double mx = sx / n, my = sy / n;
        double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
        double angle = 0.5 * Math.atan2(2 * cxy, cxx - cyy);
        double len = Math.sqrt(3 * Math.max(cxx + cyy, 0));   // uniform on a segment: var = L²/12 per half-length²/3
        results.publish(LINES, new Line(t, mx - len * Math.cos(angle), my - len * Math.sin(angle),
                mx + len * Math.cos(angle), my + len * Math.sin(angle)));
        n = sx = sy = sxx = syy = sxy = 0;
    }
}
