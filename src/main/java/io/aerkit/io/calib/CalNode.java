package io.aerkit.io.calib;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A calibration file's content as a small tree, whatever its syntax (YAML or OpenCV XML): a map,
 * a list or a scalar, each with the 1-based line it starts on, so the interpreter's errors can
 * name the line. {@code tag} is the YAML tag or XML {@code type_id} ("opencv-matrix"), else "".
 */
final class CalNode {
    enum Kind { MAP, LIST, SCALAR }

    final Kind kind;
    final int line;
    final String tag;
    final Map<String, CalNode> map = new LinkedHashMap<>();
    final List<CalNode> list = new ArrayList<>();
    final String scalar;

    private CalNode(Kind kind, int line, String tag, String scalar) {
        this.kind = kind;
        this.line = line;
        this.tag = tag == null ? "" : tag;
        this.scalar = scalar;
    }

    static CalNode map(int line, String tag) { return new CalNode(Kind.MAP, line, tag, null); }
    static CalNode list(int line, String tag) { return new CalNode(Kind.LIST, line, tag, null); }
    static CalNode scalar(int line, String tag, String value) { return new CalNode(Kind.SCALAR, line, tag, value); }

    CalNode get(String key) { return kind == Kind.MAP ? map.get(key) : null; }

    boolean has(String key) { return get(key) != null; }

    /** The first map at or below this node (depth-first) holding {@code key}, or null. */
    CalNode findMapWith(String key) {
        if (kind == Kind.MAP) {
            if (map.containsKey(key)) return this;
            for (CalNode c : map.values()) {
                CalNode f = c.findMapWith(key);
                if (f != null) return f;
            }
        } else if (kind == Kind.LIST) {
            for (CalNode c : list) {
                CalNode f = c.findMapWith(key);
                if (f != null) return f;
            }
        }
        return null;
    }
}
