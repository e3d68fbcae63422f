package io.aerkit.marker;

import io.aerkit.event.EventPacket;
import io.aerkit.event.Frame;
import io.aerkit.event.SensorGeometry;
import io.aerkit.pipeline.AbstractEventFilter;
import io.aerkit.pipeline.StateReader;
import io.aerkit.pipeline.StateWriter;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.ArucoDetector;
import org.opencv.objdetect.DetectorParameters;
import org.opencv.objdetect.Objdetect;

import java.util.ArrayList;
import java.util.List;

/**
 * The {@code aruco-frames} filter, the frame baseline of {@code aruco}: OpenCV's ArucoDetector on
 * each APS frame, with the same dictionary, border and bit-error parameters and the same output.
 * Each frame is one packet of packets.csv, {@code [exposure start, exposure end]}, whose end is the
 * t_us of its rows in markers.csv; the corners are OpenCV's (pixel centres at integers), shifted by
 * the frame's position on the sensor. {@code maxBitErrors} becomes OpenCV's
 * {@code errorCorrectionRate = maxBitErrors / maxCorrectionBits} (capped at 1; 0 for an exact match).
 * packets.csv's events are 0 (frames have none), its candidates OpenCV's (accepted and rejected).
 * Events pass unchanged and are not looked at (only those outside the sensor counted); the state is
 * those counts.
 */
public final class ArucoFramesFilter extends AbstractEventFilter {
    private final MarkerParameters common = new MarkerParameters(params);
    private final List<MarkerDetections.Marker> found = new ArrayList<>();
    private final List<ArucoDetector> detectors = new ArrayList<>();
    private final List<MarkerDictionary> detectorDicts = new ArrayList<>();
    private String detectorKey = "";

    public ArucoFramesFilter() {
        super("aruco-frames", "Square binary markers on the APS frames by OpenCV's ArucoDetector (the baseline of aruco); passes events");
        MarkerParameters.declare(results);
    }

    @Override
    public String exampleScene() { return "marker"; }

    @Override
    public boolean wantsFrames() { return true; }

    @Override
    protected void onInitialize(SensorGeometry g) {
        OpenCvNative.load();
    }

    @Override
    public void reset() { }

    /** Passes the events; those outside the sensor are counted as "outside_sensor", as every filter does. */
    @Override
    public EventPacket filterPacket(EventPacket in) {
        SensorGeometry g = geometry();
        short[] xs = in.xs();
        short[] ys = in.ys();
        int outside = 0;
        for (int j = in.offset(), end = in.offset() + in.size(); j < end; j++) {
            if ((xs[j] & 0xFFFF) >= g.width() || (ys[j] & 0xFFFF) >= g.height()) outside++;
        }
        if (outside > 0) drops.add("outside_sensor", outside);
        return in;
    }

    private void detectors() {
        String key = common.dictionary.get() + "|" + common.maxBitErrors.get() + "|" + common.borderRate.get();
        if (key.equals(detectorKey)) return;
        detectors.clear();
        detectorDicts.clear();
        for (MarkerDictionary d : common.dictionaries()) {
            DetectorParameters p = new DetectorParameters();
            p.set_maxErroneousBitsInBorderRate(common.borderRate.get());
            int bits = common.maxBitErrors.get();
            p.set_errorCorrectionRate(d.maxCorrectionBits() == 0 ? 0 : Math.min(1.0, (double) bits / d.maxCorrectionBits()));
            detectors.add(new ArucoDetector(Objdetect.getPredefinedDictionary(d.openCvId()), p));
            detectorDicts.add(d);
        }
        detectorKey = key;
    }

    @Override
    public void acceptFrame(Frame f) {
        detectors();
        Mat gray = gray(f);
        found.clear();
        int candidates = 0;
        for (int k = 0; k < detectors.size(); k++) {
            List<Mat> corners = new ArrayList<>();
            List<Mat> rejected = new ArrayList<>();
            Mat ids = new Mat();
            detectors.get(k).detectMarkers(gray, corners, ids, rejected);
            candidates += corners.size() + rejected.size();
            for (Mat r : rejected) r.release();
            String dict = detectorDicts.get(k).name();
            for (int i = 0; i < ids.rows(); i++) {
                int id = (int) ids.get(i, 0)[0];
                float[] c = new float[8];
                corners.get(i).get(0, 0, c);
                double[] cc = new double[8];
                for (int j = 0; j < 4; j++) {
                    cc[2 * j] = c[2 * j] + f.positionX();
                    cc[2 * j + 1] = c[2 * j + 1] + f.positionY();
                }
                boolean dup = false;
                for (MarkerDetections.Marker m : found) dup |= m.id() == id && m.dictionary().equals(dict);
                if (!dup) found.add(new MarkerDetections.Marker(dict, id, cc));
                corners.get(i).release();
            }
            ids.release();
        }
        gray.release();
        common.publish(results, calibration(), f.exposureStartUs(), f.exposureEndUs(), 0, candidates, found, drops);
    }

    /** The frame as one 8-bit gray Mat (16-bit scaled down, colour converted). */
    private static Mat gray(Frame f) {
        int w = f.width();
        int h = f.height();
        int ch = f.channels();
        Mat m;
        if (f.bitsPerSample() == 8) {
            m = new Mat(h, w, CvType.CV_8UC(ch));
            m.put(0, 0, f.data8());
        } else {
            Mat m16 = new Mat(h, w, CvType.CV_16UC(ch));
            m16.put(0, 0, f.data16());
            m = new Mat();
            m16.convertTo(m, CvType.CV_8U, 1.0 / 257);
            m16.release();
        }
        if (ch == 1) return m;
        Mat g = new Mat();
        Imgproc.cvtColor(m, g, ch == 3 ? Imgproc.COLOR_BGR2GRAY : Imgproc.COLOR_BGRA2GRAY);
        m.release();
        return g;
    }

    @Override
    public void saveState(StateWriter out) {
        writeStateHeader(out, 1);
        out.dropCounts(drops);
    }

    @Override
    public void restoreState(StateReader in) {
        readStateHeader(in, 1);
        in.dropCounts(drops);
    }
}
