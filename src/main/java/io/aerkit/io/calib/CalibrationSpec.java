package io.aerkit.io.calib;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.CameraCalibration.Distortion;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The value of {@code --calib} (and of a chain file's {@code calib = ...}): inline intrinsics
 * {@code fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]} (radtan; four values: no distortion), or the path of a
 * calibration file ({@link CalibrationFiles}).
 */
public final class CalibrationSpec {
    private CalibrationSpec() { }

    /** True when {@code spec} is the inline form: numbers separated by commas, and no file of that name. */
    public static boolean isInline(String spec) {
        return spec.strip().matches("[-+0-9.eE, ]+") && spec.contains(",") && !Files.exists(Path.of(spec));
    }

    /**
     * Parses {@code spec}. A malformed inline value is an {@link IllegalArgumentException} (bad usage);
     * a file that cannot be read, an {@link IOException} naming the file and line.
     */
    public static CameraCalibration parse(String spec) throws IOException {
        if (spec == null || spec.isBlank()) throw new IllegalArgumentException("--calib: empty value");
        return isInline(spec) ? inline(spec) : CalibrationFiles.read(Path.of(spec.strip()));
    }

    /**
     * Parses {@code spec} as a chain file's {@code calib} line gives it: a relative file name is
     * taken from {@code base} (the chain file's folder; null: the working directory).
     */
    public static CameraCalibration parse(String spec, Path base) throws IOException {
        boolean relativeFile = spec != null && !spec.isBlank() && base != null && !isInline(spec) && !Path.of(spec.strip()).isAbsolute();
        return parse(relativeFile ? base.resolve(spec.strip()).toString() : spec);
    }

    /**
     * {@code c} in the inline form, when that form holds all of it: no distortion or radtan, and
     * no IMU part (rotation, time shift). The image size is left out: inline values take the
     * sensor's, and a calibration in use matches its sensor. Empty for an equidistant lens or a
     * Kalibr camera-IMU calibration, which only a file holds.
     */
    public static java.util.Optional<String> inlineOf(CameraCalibration c) {
        if (c.distortion() == Distortion.EQUIDISTANT || c.imuToCamera().isPresent() || c.timeshiftCamImuUs() != 0) {
            return java.util.Optional.empty();
        }
        StringBuilder sb = new StringBuilder();
        sb.append(c.fx()).append(',').append(c.fy()).append(',').append(c.cx()).append(',').append(c.cy());
        if (c.distortion() == Distortion.RADTAN) for (double k : c.coefficients()) sb.append(',').append(k);
        return java.util.Optional.of(sb.toString());
    }

    /** {@code fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]}. */
    public static CameraCalibration inline(String spec) {
        String[] parts = spec.strip().split("\\s*,\\s*");
        if (parts.length != 4 && parts.length != 8 && parts.length != 9) {
            throw new IllegalArgumentException("--calib '" + spec + "': expected fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] (4, 8 or 9 values), got "
                    + parts.length + " values");
        }
        double[] v = new double[parts.length];
        for (int i = 0; i < v.length; i++) {
            try {
                v[i] = Double.parseDouble(parts[i]);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("--calib '" + spec + "': value " + (i + 1) + " '" + parts[i] + "' is not a number");
            }
        }
        double[] d = java.util.Arrays.copyOfRange(v, 4, v.length);
        try {
            return CameraCalibration.of(v[0], v[1], v[2], v[3], d.length == 0 ? Distortion.NONE : Distortion.RADTAN, d, 0, 0, "--calib");
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--calib '" + spec + "': " + e.getMessage(), e);
        }
    }
}
