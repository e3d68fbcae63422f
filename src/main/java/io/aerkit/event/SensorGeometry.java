package io.aerkit.event;

/** Sensor size in pixels and the camera's name; pixel (0,0) is top-left, x right, y down. */
public record SensorGeometry(int width, int height, String camera) {
    public SensorGeometry {
        if (width <= 0 || height <= 0 || width > 32767 || height > 32767) {
            throw new IllegalArgumentException("sensor size must be 1..32767, got " + width + "x" + height);
        }
        if (camera == null) camera = "";
    }

    public static SensorGeometry of(int width, int height) { return new SensorGeometry(width, height, ""); }

    public static final SensorGeometry DVS128 = new SensorGeometry(128, 128, "DVS128");
    public static final SensorGeometry DAVIS240 = new SensorGeometry(240, 180, "DAVIS240");
    public static final SensorGeometry DAVIS346 = new SensorGeometry(346, 260, "DAVIS346");

    public int pixels() { return width * height; }
    public boolean contains(int x, int y) { return x >= 0 && y >= 0 && x < width && y < height; }
}
