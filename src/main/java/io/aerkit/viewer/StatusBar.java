package io.aerkit.viewer;

import javax.swing.BorderFactory;
import javax.swing.JLabel;
import java.util.Locale;

/**
 * One line under the view: playback time, input event rate, lag, and each filter's output rate
 * and speed (once measured over enough processing time: {@link RateMeter#MIN_MEASURED_NANOS}).
 */
final class StatusBar extends JLabel {
    private String error;

    StatusBar() {
        super(" ");
        setBorder(BorderFactory.createEmptyBorder(3, 6, 3, 6));
    }

    /** An error to show in front of the statistics until cleared with null. */
    void setError(String e) { error = e; }

    void show(Snapshot s) {
        StringBuilder sb = new StringBuilder();
        if (error != null) sb.append("⚠ ").append(error).append("   ");
        if (s.image() == null) {
            setText(sb.length() == 0 ? "no recording" : sb.toString());
            return;
        }
        sb.append(String.format(Locale.ROOT, "%s  %s  t %s", s.file(), s.format(), Timeline.seconds(s.timeUs())));
        if (s.durationUs() >= 0) sb.append(" / ").append(Timeline.seconds(s.durationUs()));
        sb.append("   in ").append(rate(s.inputRate())).append(" ev/s");
        if (s.lagUs() > 50_000) sb.append(String.format(Locale.ROOT, "   behind by %.2f s", s.lagUs() / 1e6));
        if (s.atEnd()) sb.append("   [end]");
        for (Snapshot.StageStat st : s.stages()) {
            sb.append("   ").append(st.label());
            if (!st.enabled()) {
                sb.append(" off");
                continue;
            }
            sb.append(' ').append(rate(st.outRate())).append(" ev/s");
            if (st.throughput() > 0) sb.append(" (runs at ").append(rate(st.throughput())).append(")");
        }
        setText(sb.toString());
        setToolTipText(sb.toString());
    }

    /** An event rate with a k/M/G suffix. */
    static String rate(double r) {
        if (r >= 1e9) return String.format(Locale.ROOT, "%.2f G", r / 1e9);
        if (r >= 1e6) return String.format(Locale.ROOT, "%.2f M", r / 1e6);
        if (r >= 1e3) return String.format(Locale.ROOT, "%.1f k", r / 1e3);
        return String.format(Locale.ROOT, "%.0f", r);
    }
}
