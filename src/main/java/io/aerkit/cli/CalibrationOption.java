package io.aerkit.cli;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.io.calib.CalibrationSpec;
import io.aerkit.pipeline.ChainFile;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * {@code --calib} of run, view, bench and info: the camera calibration, inline or a file
 * (docs/calibration.md). Precedence: {@code --calib}, then a chain file's {@code calib = ...}, then
 * what the recording carries (ECD calib.txt), else none.
 */
final class CalibrationOption {
    @Option(names = "--calib", paramLabel = "CALIB",
            description = {"Camera calibration: fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] or a file (OpenCV YAML/XML, ROS camera_info YAML,",
                    "Kalibr camchain.yaml / camchain-imucam.yaml); before the chain file's and the recording's own."})
    String spec;

    /**
     * The calibration of {@code --calib}, else of the chain file's {@code calib} line (a relative
     * path taken from the chain file's folder), else null (the recording's, if any, applies). A
     * malformed inline value is bad usage; a bad file an IOException naming file and line.
     */
    CameraCalibration resolve(String chainText, Path chainFile) throws IOException {
        if (spec != null) return parse(spec, null);
        if (chainText == null) return null;
        String fromChain = ChainFile.options(chainText, chainFile.toString()).get("calib");
        if (fromChain == null) return null;
        return parse(fromChain, chainFile.toAbsolutePath().getParent());
    }

    static CameraCalibration parse(String value, Path base) throws IOException {
        try {
            return CalibrationSpec.parse(value, base);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e);
        }
    }

    /** {@code v} with every digit it has: JSON's six significant digits would change a calibration. */
    private static java.math.BigDecimal exact(double v) { return new java.math.BigDecimal(Double.toString(v)); }

    /** The calibration as JSON members for summary.json and {@code info --json}, its values exact. */
    static Map<String, Object> describe(CameraCalibration c) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("source", c.source());
        m.put("model", c.distortion().name().toLowerCase(Locale.ROOT));
        m.put("fx", exact(c.fx()));
        m.put("fy", exact(c.fy()));
        m.put("cx", exact(c.cx()));
        m.put("cy", exact(c.cy()));
        List<Object> k = new ArrayList<>();
        for (double v : c.coefficients()) k.add(exact(v));
        m.put("coefficients", k);
        m.put("width", c.width());
        m.put("height", c.height());
        c.imuToCamera().ifPresent(r -> {
            List<Object> l = new ArrayList<>();
            for (double v : r) l.add(exact(v));
            m.put("r_cam_imu", l);
            m.put("timeshift_cam_imu_us", exact(c.timeshiftCamImuUs()));
        });
        return m;
    }
}
