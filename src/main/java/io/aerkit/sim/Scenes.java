package io.aerkit.sim;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

/** The built-in scenes by name ({@code aerkit simulate SCENE}). */
public final class Scenes {
    private static final Map<String, Supplier<Scene>> BY_NAME = new LinkedHashMap<>();

    static {
        BY_NAME.put("rotating-bar", RotatingBarScene::new);
        BY_NAME.put("translating-bars", TranslatingBarsScene::new);
        BY_NAME.put("rotating-star", RotatingStarScene::new);
        BY_NAME.put("marker", MarkerScene::new);
        BY_NAME.put("independent-object", IndependentObjectScene::new);
        BY_NAME.put("scattered-blobs", ScatteredBlobsScene::new);
        BY_NAME.put("camera-rotation", CameraRotationScene::new);
        BY_NAME.put("stop-and-go-square", StopAndGoSquareScene::new);
        BY_NAME.put("flicker-bars", FlickerBarsScene::new);
    }

    private Scenes() { }

    /** Names of all scenes, in a stable order. */
    public static List<String> names() { return new ArrayList<>(BY_NAME.keySet()); }

    /** A new scene with default parameters; the error lists the known names. */
    public static Scene create(String name) {
        Supplier<Scene> s = BY_NAME.get(name);
        if (s == null) {
            throw new IllegalArgumentException("unknown scene '" + name + "' (known: " + String.join(", ", BY_NAME.keySet()) + ")");
        }
        return s.get();
    }
}
