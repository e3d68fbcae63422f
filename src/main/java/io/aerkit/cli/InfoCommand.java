package io.aerkit.cli;

import io.aerkit.io.Json;
import io.aerkit.event.Batch;
import io.aerkit.event.EventPacket;
import io.aerkit.event.SensorGeometry;
import io.aerkit.io.Formats;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.RecordingReader;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code aerkit info FILE [--json]}: format, sensor, counts and time range of any recording the
 * format providers can read. A damaged file is summarised up to the damage, then the error is
 * reported (exit 1).
 */
@Command(name = "info", mixinStandardHelpOptions = true, description = "Describe a recording (format, sensor, counts, time range).")
final class InfoCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "Recording (format detected from its content).")
    Path file;

    @Option(names = "--json", description = "Print exactly one JSON object.")
    boolean json;

    @picocli.CommandLine.Mixin
    FormatOptions formatOptions = new FormatOptions();

    @picocli.CommandLine.Mixin
    CalibrationOption calibOption = new CalibrationOption();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    private String calibText;

    @Override
    public Integer call() throws Exception {
        Map<String, Object> s = new LinkedHashMap<>();
        IOException damage = null;
        Map<String, Long> adjusted = Map.of();
        io.aerkit.camera.CameraCalibration given = calibOption.resolve(null, null);
        try (RecordingReader r = Formats.open(file, formatOptions.apply(ReadOptions.byCount(1 << 16)))) {
            SensorGeometry g = r.geometry();
            long events = 0;
            long on = 0;
            long frames = 0;
            long imu = 0;
            long triggers = 0;
            long first = Long.MIN_VALUE;
            long last = Long.MIN_VALUE;
            Batch b = new Batch();
            try {
                while (r.read(b)) {
                    EventPacket ev = b.events();
                    if (!ev.isEmpty()) {
                        if (events == 0) first = ev.firstTimestamp();
                        last = ev.lastTimestamp();
                    }
                    events += ev.size();
                    on += ev.countOn();
                    frames += b.frames().size();
                    imu += b.imu().size();
                    triggers += b.triggers().size();
                }
            } catch (IOException e) {
                damage = e;
            }
            s.put("format", r.format());
            s.put("camera", g.camera());
            s.put("width", g.width());
            s.put("height", g.height());
            s.put("events", events);
            s.put("on_events", on);
            s.put("frames", frames);
            s.put("imu", imu);
            s.put("triggers", triggers);
            s.put("t_first_us", events > 0 ? first : null);
            s.put("t_last_us", events > 0 ? last : null);
            s.put("dropped", new LinkedHashMap<>(r.dropped().asMap()));
            adjusted = new LinkedHashMap<>(r.adjusted().asMap());
            // only when one is known, so the keys of a recording without one stay as they were
            io.aerkit.camera.CameraCalibration c = given != null ? given : r.calibration().orElse(null);
            if (c != null) {
                c.checkFits(g);
                s.put("calibration", CalibrationOption.describe(c.withSizeOf(g)));
                calibText = c.withSizeOf(g).toString();
            }
        }
        PrintWriter o = spec.commandLine().getOut();
        if (json) o.println(Json.writeLine(s));
        else printSummary(o, s, adjusted, damage != null);
        o.flush();
        if (damage != null) throw damage;
        return 0;
    }

    private void printSummary(PrintWriter o, Map<String, Object> s, Map<String, Long> adjusted, boolean partial) {
        long events = (Long) s.get("events");
        long on = (Long) s.get("on_events");
        o.printf(Locale.ROOT, "file:      %s%s%n", file, partial ? "  (damaged: counts up to the damage)" : "");
        o.printf(Locale.ROOT, "format:    %s%n", s.get("format"));
        String cam = (String) s.get("camera");
        o.printf(Locale.ROOT, "sensor:    %d x %d%s%n", s.get("width"), s.get("height"), cam.isEmpty() ? "" : " (" + cam + ")");
        o.printf(Locale.ROOT, "events:    %,d (%,d ON, %,d OFF)%n", events, on, events - on);
        if (events > 0) {
            long a = (Long) s.get("t_first_us");
            long z = (Long) s.get("t_last_us");
            o.printf(Locale.ROOT, "time:      %d .. %d us (%.6f s)%n", a, z, (z - a) / 1e6);
        }
        o.printf(Locale.ROOT, "frames:    %,d%nimu:       %,d%ntriggers:  %,d%n", s.get("frames"), s.get("imu"), s.get("triggers"));
        @SuppressWarnings("unchecked")
        Map<String, Long> d = (Map<String, Long>) s.get("dropped");
        o.printf(Locale.ROOT, "dropped:   %s%n", d.isEmpty() ? "none" : counts(d));
        // kept but changed (e.g. Prophesee time that went back): not a key of --json, whose keys are fixed
        if (!adjusted.isEmpty()) o.printf(Locale.ROOT, "adjusted:  %s%n", counts(adjusted));
        o.printf(Locale.ROOT, "calib:     %s%n", calibText == null ? "no calibration (give --calib; docs/calibration.md)" : calibText);
    }

    private static String counts(Map<String, Long> d) {
        StringBuilder sb = new StringBuilder();
        for (Map.Entry<String, Long> e : d.entrySet()) {
            sb.append(sb.length() > 0 ? ", " : "").append(e.getKey()).append(' ').append(String.format(Locale.ROOT, "%,d", e.getValue()));
        }
        return sb.toString();
    }
}
