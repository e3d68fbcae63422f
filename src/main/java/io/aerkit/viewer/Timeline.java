package io.aerkit.viewer;

import javax.swing.JSlider;
import java.util.Locale;
import java.util.function.LongConsumer;

/**
 * The seek bar: a slider over the recording in milliseconds. Snapshots move it without seeking;
 * a user's drag seeks when released (seeking while dragging would re-open non-seekable readers
 * dozens of times).
 */
final class Timeline extends JSlider {
    private boolean updating;
    private long durationUs = -1;

    Timeline(LongConsumer seekUs) {
        super(0, 1000, 0);
        setEnabled(false);
        addChangeListener(e -> {
            if (updating || getValueIsAdjusting()) return;
            seekUs.accept(getValue() * 1000L);
        });
    }

    void show(Snapshot s) {
        if (getValueIsAdjusting()) return;
        updating = true;
        try {
            long known = s.durationUs() >= 0 ? s.durationUs() : Math.max(s.timeUs(), durationUs);
            durationUs = known;
            setEnabled(s.image() != null);
            int max = (int) Math.min(Integer.MAX_VALUE, Math.max(1, known / 1000));
            if (getMaximum() != max) setMaximum(max);
            setValue((int) Math.min(max, s.timeUs() / 1000));
        } finally {
            updating = false;
        }
    }

    static String seconds(long us) { return String.format(Locale.ROOT, "%.3f s", us / 1e6); }
}
