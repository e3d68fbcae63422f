package io.aerkit.io.calib;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.camera.CameraCalibration.Distortion;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Reads a camera calibration from the files the field's tools write, detected from the content:
 * <ul>
 * <li>OpenCV FileStorage YAML ({@code %YAML:1.0}, {@code camera_matrix: !!opencv-matrix} with rows,
 *     cols, dt, data; {@code distortion_coefficients}; {@code image_width}/{@code image_height} and
 *     {@code distortion_model} or {@code use_fisheye_model} when present) and XML ({@code <opencv_storage>},
 *     {@code type_id="opencv-matrix"}; the camera may sit one element down, as DV's calibration writes it);</li>
 * <li>ROS camera_info YAML ({@code image_width}, {@code image_height}, {@code camera_matrix: {rows, cols, data}},
 *     {@code distortion_model: plumb_bob|equidistant}, {@code distortion_coefficients});</li>
 * <li>Kalibr camchain.yaml ({@code cam0: {camera_model: pinhole, intrinsics: [fu, fv, pu, pv],
 *     distortion_model: radtan|equidistant|none, distortion_coeffs, resolution: [w, h]}}) and
 *     camchain-imucam.yaml (adds {@code T_cam_imu}, 4×4, and {@code timeshift_cam_imu} in seconds).</li>
 * </ul>
 * Every problem is a {@link CalibrationFileException} naming the file and the line.
 */
public final class CalibrationFiles {
    private CalibrationFiles() { }

    /** Reads {@code file}, whatever of the formats above it holds. */
    public static CameraCalibration read(Path file) throws IOException {
        String text = Files.readString(file, StandardCharsets.UTF_8);
        String head = text.stripLeading();
        boolean xml = head.startsWith("<");
        CalNode root = xml ? CalTrees.xml(text, file) : CalTrees.yaml(text, file);
        if (root.kind != CalNode.Kind.MAP) throw new CalibrationFileException(file, root.line, "expected a mapping of names to values at the top");
        return new Interpreter(file).calibration(root, xml);
    }

    /** Turns a tree into a calibration; {@code file} names it in errors. */
    private record Interpreter(Path file) {
        CameraCalibration calibration(CalNode root, boolean xml) throws CalibrationFileException {
            CalNode cam0 = root.get("cam0");
            if (cam0 != null && cam0.kind == CalNode.Kind.MAP && cam0.has("intrinsics")) return kalibr(cam0);
            CalNode m = root.findMapWith("camera_matrix");
            if (m == null) {
                throw new CalibrationFileException(file, root.line, "not a calibration file aerkit knows: expected camera_matrix"
                        + " (OpenCV YAML or XML, ROS camera_info) or cam0 with intrinsics (Kalibr camchain)");
            }
            boolean ros = m.has("distortion_model") && m.has("camera_name") || m.has("projection_matrix") || m.has("rectification_matrix");
            String format = xml ? "OpenCV XML" : ros ? "ROS camera_info" : "OpenCV YAML";
            double[] k = matrix(m.get("camera_matrix"), "camera_matrix", 3, 3);
            CalNode dn = m.get("distortion_coefficients");
            double[] d = dn == null ? new double[0] : matrix(dn, "distortion_coefficients", -1, -1);
            Distortion model = openCvModel(m, dn, d.length);
            int w = m.has("image_width") ? integer(m.get("image_width"), "image_width") : 0;
            int h = m.has("image_height") ? integer(m.get("image_height"), "image_height") : 0;
            if ((w == 0) != (h == 0)) {
                throw new CalibrationFileException(file, m.line, "image_width and image_height must be given together");
            }
            checkCameraMatrix(k, m.get("camera_matrix"));
            double[] coeffs = coefficients(model, d, dn);
            return build(k[0], k[4], k[2], k[5], model, coeffs, w, h, format, m.line);
        }

        private Distortion openCvModel(CalNode m, CalNode dn, int count) throws CalibrationFileException {
            CalNode name = m.get("distortion_model");
            if (name != null) {
                String v = text(name, "distortion_model").toLowerCase(Locale.ROOT);
                return switch (v) {
                    case "plumb_bob", "radtan", "radial-tangential", "radial_tangential", "rational_polynomial" -> Distortion.RADTAN;
                    case "equidistant", "fisheye", "kannala_brandt" -> Distortion.EQUIDISTANT;
                    case "none" -> Distortion.NONE;
                    default -> throw new CalibrationFileException(file, name.line, "distortion_model '" + v
                            + "' is not supported (plumb_bob, radtan, equidistant, fisheye, none)");
                };
            }
            for (String flag : new String[]{"use_fisheye_model", "fisheye_model", "fisheye"}) {
                CalNode f = m.get(flag);
                if (f != null && f.kind == CalNode.Kind.SCALAR) {
                    String v = f.scalar.strip().toLowerCase(Locale.ROOT);
                    if (v.equals("1") || v.equals("true")) return Distortion.EQUIDISTANT;
                }
            }
            return count == 0 ? Distortion.NONE : Distortion.RADTAN;
        }

        /** The model's coefficients from OpenCV's vector: radtan k1 k2 p1 p2 [k3 [k4 k5 k6 ...]] takes up to 5 (the rest must be 0). */
        private double[] coefficients(Distortion model, double[] d, CalNode dn) throws CalibrationFileException {
            int keep = model.coefficients;
            if (model == Distortion.RADTAN && d.length != 0 && d.length != 4 && d.length != 5 && d.length != 8
                    && d.length != 12 && d.length != 14) {
                throw new CalibrationFileException(file, dn.line, "distortion_coefficients: " + d.length
                        + " values; radtan (plumb_bob) takes 4, 5, 8, 12 or 14 (OpenCV's layouts)");
            }
            if (model == Distortion.EQUIDISTANT && d.length != 4) {
                throw new CalibrationFileException(file, dn == null ? -1 : dn.line, "distortion_coefficients: " + d.length
                        + " values; equidistant (fisheye) takes exactly 4 (k1 k2 k3 k4)");
            }
            for (int i = keep; i < d.length; i++) {
                if (d[i] != 0) {
                    throw new CalibrationFileException(file, dn.line, "distortion_coefficients[" + i + "] = " + d[i]
                            + ": the rational and thin-prism terms past k3 are not supported (they must be 0)");
                }
            }
            return java.util.Arrays.copyOf(d, Math.min(d.length, keep));
        }

        private void checkCameraMatrix(double[] k, CalNode at) throws CalibrationFileException {
            if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1) {
                throw new CalibrationFileException(file, at.line, "camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew), got "
                        + java.util.Arrays.toString(k));
            }
        }

        private CameraCalibration kalibr(CalNode cam) throws CalibrationFileException {
            CalNode modelNode = cam.get("camera_model");
            String camModel = modelNode == null ? "pinhole" : text(modelNode, "camera_model");
            if (!camModel.equals("pinhole")) {
                throw new CalibrationFileException(file, modelNode.line, "camera_model '" + camModel + "' is not supported (pinhole)");
            }
            CalNode in = cam.get("intrinsics");
            double[] k = numbers(in, "intrinsics");
            if (k.length != 4) throw new CalibrationFileException(file, in.line, "intrinsics: expected [fu, fv, pu, pv], got " + k.length + " values");
            CalNode dm = cam.get("distortion_model");
            String dname = dm == null ? "none" : text(dm, "distortion_model");
            Distortion model = switch (dname) {
                case "radtan" -> Distortion.RADTAN;
                case "equidistant" -> Distortion.EQUIDISTANT;
                case "none" -> Distortion.NONE;
                default -> throw new CalibrationFileException(file, dm.line, "distortion_model '" + dname
                        + "' is not supported (radtan, equidistant, none)");
            };
            CalNode dc = cam.get("distortion_coeffs");
            double[] d = dc == null ? new double[0] : numbers(dc, "distortion_coeffs");
            int want = model == Distortion.RADTAN ? 4 : model == Distortion.EQUIDISTANT ? 4 : 0;
            if (d.length != want) {
                throw new CalibrationFileException(file, dc == null ? cam.line : dc.line, "distortion_coeffs: " + dname + " takes "
                        + want + " values (" + (model == Distortion.RADTAN ? "k1 k2 r1 r2" : "k1 k2 k3 k4") + "), got " + d.length);
            }
            int w = 0;
            int h = 0;
            CalNode res = cam.get("resolution");
            if (res != null) {
                double[] r = numbers(res, "resolution");
                if (r.length != 2 || r[0] != Math.rint(r[0]) || r[1] != Math.rint(r[1]) || r[0] < 1 || r[1] < 1) {
                    throw new CalibrationFileException(file, res.line, "resolution: expected [width, height], got " + java.util.Arrays.toString(r));
                }
                w = (int) r[0];
                h = (int) r[1];
            }
            CameraCalibration c = build(k[0], k[1], k[2], k[3], model, d, w, h, "Kalibr camchain", cam.line);
            CalNode t = cam.get("T_cam_imu");
            if (t == null) return c;
            double[] tm = matrix(t, "T_cam_imu", 4, 4);
            if (tm[12] != 0 || tm[13] != 0 || tm[14] != 0 || tm[15] != 1) {
                throw new CalibrationFileException(file, t.line, "T_cam_imu: the last row must be [0, 0, 0, 1]");
            }
            double[] r = {tm[0], tm[1], tm[2], tm[4], tm[5], tm[6], tm[8], tm[9], tm[10]};
            CalNode ts = cam.get("timeshift_cam_imu");
            double shiftUs = ts == null ? 0 : number(ts, "timeshift_cam_imu") * 1e6;
            try {
                return c.withImu(r, shiftUs).withSource(file + " (Kalibr camchain-imucam)");
            } catch (IllegalArgumentException e) {
                throw new CalibrationFileException(file, t.line, "T_cam_imu: " + e.getMessage());
            }
        }

        private CameraCalibration build(double fx, double fy, double cx, double cy, Distortion model, double[] d, int w, int h,
                                        String format, int line) throws CalibrationFileException {
            try {
                return CameraCalibration.of(fx, fy, cx, cy, model, d, w, h, file + " (" + format + ")");
            } catch (IllegalArgumentException e) {
                throw new CalibrationFileException(file, line, e.getMessage());
            }
        }

        // ---- values ------------------------------------------------------------------------

        /**
         * A matrix: an OpenCV or ROS map (rows, cols, [dt,] data), or a list of numbers or of rows.
         * {@code rows, cols} of -1 take any size (a vector).
         */
        private double[] matrix(CalNode n, String what, int rows, int cols) throws CalibrationFileException {
            double[] data;
            if (n.kind == CalNode.Kind.MAP) {
                CalNode dn = n.get("data");
                if (dn == null) throw new CalibrationFileException(file, n.line, what + ": a matrix needs 'data'");
                data = numbers(dn, what + ".data");
                int r = n.has("rows") ? integer(n.get("rows"), what + ".rows") : -1;
                int c = n.has("cols") ? integer(n.get("cols"), what + ".cols") : -1;
                if (r >= 0 && c >= 0 && (long) r * c != data.length) {
                    throw new CalibrationFileException(file, dn.line, what + ": " + r + "x" + c + " declared, but data holds " + data.length + " values");
                }
                if (rows > 0 && r >= 0 && (r != rows || c != cols)) {
                    throw new CalibrationFileException(file, n.line, what + ": expected a " + rows + "x" + cols + " matrix, got " + r + "x" + c);
                }
                CalNode dt = n.get("dt");
                if (dt != null && dt.kind == CalNode.Kind.SCALAR && !dt.scalar.strip().matches("[dfiusc]")) {
                    throw new CalibrationFileException(file, dt.line, what + ": element type dt '" + dt.scalar + "' is not one of OpenCV's (d, f, i, u, s, c)");
                }
            } else {
                data = numbers(n, what);
            }
            if (rows > 0 && data.length != rows * cols) {
                throw new CalibrationFileException(file, n.line, what + ": expected " + rows + "x" + cols + " = " + rows * cols
                        + " values, got " + data.length);
            }
            return data;
        }

        /** Numbers of a list (nested lists flattened) or of a scalar holding them separated by spaces or commas (XML). */
        private double[] numbers(CalNode n, String what) throws CalibrationFileException {
            List<Double> out = new ArrayList<>();
            collect(n, what, out);
            double[] a = new double[out.size()];
            for (int i = 0; i < a.length; i++) a[i] = out.get(i);
            return a;
        }

        private void collect(CalNode n, String what, List<Double> out) throws CalibrationFileException {
            switch (n.kind) {
                case LIST -> { for (CalNode c : n.list) collect(c, what, out); }
                case SCALAR -> {
                    for (String s : n.scalar.strip().split("[\\s,]+")) if (!s.isEmpty()) out.add(parse(s, n, what));
                }
                default -> throw new CalibrationFileException(file, n.line, what + ": expected numbers, got a mapping");
            }
        }

        private double number(CalNode n, String what) throws CalibrationFileException {
            if (n.kind != CalNode.Kind.SCALAR) throw new CalibrationFileException(file, n.line, what + ": expected a number");
            return parse(n.scalar.strip(), n, what);
        }

        private int integer(CalNode n, String what) throws CalibrationFileException {
            double v = number(n, what);
            if (v != Math.rint(v) || v < 0 || v > 32767) throw new CalibrationFileException(file, n.line, what + ": expected a whole number 0..32767, got " + n.scalar);
            return (int) v;
        }

        private String text(CalNode n, String what) throws CalibrationFileException {
            if (n.kind != CalNode.Kind.SCALAR) throw new CalibrationFileException(file, n.line, what + ": expected a name");
            return n.scalar.strip();
        }

        private double parse(String s, CalNode n, String what) throws CalibrationFileException {
            try {
                double v = Double.parseDouble(s);
                if (Double.isFinite(v)) return v;
            } catch (NumberFormatException e) {
                // reported below
            }
            throw new CalibrationFileException(file, n.line, what + ": '" + s + "' is not a finite number");
        }
    }
}
