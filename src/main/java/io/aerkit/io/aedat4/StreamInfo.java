package io.aerkit.io.aedat4;

import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.w3c.dom.NodeList;
import org.xml.sax.InputSource;

import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import java.io.StringReader;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * One stream declared in the IOHeader's infoNode XML: {@code <node name="outInfo"><node
 * name="ID">} with attributes {@code typeIdentifier}, {@code originalOutputName} and an
 * {@code info} child with {@code sizeX}, {@code sizeY}, {@code source}. Sizes are 0 when absent.
 */
record StreamInfo(int id, String type, String name, int sizeX, int sizeY, String source) {

    /**
     * One parser per thread, made once: making a factory and a builder for each file took about
     * 1 ms, as long as reading a million events (a builder is not thread-safe; reset before use).
     */
    private static final ThreadLocal<DocumentBuilder> BUILDER = ThreadLocal.withInitial(() -> {
        try {
            DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
            // the XML comes from the file: no DTDs, no external entities
            f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setExpandEntityReferences(false);
            return f.newDocumentBuilder();
        } catch (javax.xml.parsers.ParserConfigurationException e) {
            throw new IllegalStateException("the JDK's XML parser cannot be configured safely", e);
        }
    });

    /** Parses the infoNode; throws IllegalArgumentException with the reason when it is not usable. */
    static Map<Integer, StreamInfo> parse(String xml) {
        Document doc;
        try {
            DocumentBuilder b = BUILDER.get();
            b.reset();
            b.setErrorHandler(null);
            doc = b.parse(new InputSource(new StringReader(xml)));
        } catch (Exception e) {
            throw new IllegalArgumentException("infoNode is not well-formed XML (" + e.getMessage() + ")");
        }
        Element outInfo = null;
        for (Element n : children(doc.getDocumentElement(), "node")) {
            if ("outInfo".equals(n.getAttribute("name"))) outInfo = n;
        }
        if (outInfo == null) throw new IllegalArgumentException("infoNode has no <node name=\"outInfo\"> (no streams declared)");
        Map<Integer, StreamInfo> streams = new LinkedHashMap<>();
        for (Element s : children(outInfo, "node")) {
            int id;
            try {
                id = Integer.parseInt(s.getAttribute("name").trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("infoNode stream name '" + s.getAttribute("name") + "' is not a stream number");
            }
            Map<String, String> a = attrs(s);
            Map<String, String> info = Map.of();
            for (Element c : children(s, "node")) if ("info".equals(c.getAttribute("name"))) info = attrs(c);
            String type = a.getOrDefault("typeIdentifier", "");
            streams.put(id, new StreamInfo(id, type, a.getOrDefault("originalOutputName", ""),
                    intAttr(info, "sizeX"), intAttr(info, "sizeY"), info.getOrDefault("source", "")));
        }
        return streams;
    }

    private static int intAttr(Map<String, String> m, String key) {
        String v = m.get(key);
        if (v == null) return 0;
        try {
            int i = Integer.parseInt(v.trim());
            return i > 0 && i <= 32767 ? i : 0;
        } catch (NumberFormatException e) {
            return 0;
        }
    }

    private static Map<String, String> attrs(Element node) {
        Map<String, String> m = new LinkedHashMap<>();
        for (Element a : children(node, "attr")) m.put(a.getAttribute("key"), a.getTextContent());
        return m;
    }

    private static Iterable<Element> children(Element parent, String tag) {
        java.util.List<Element> l = new java.util.ArrayList<>();
        if (parent == null) return l;
        NodeList nl = parent.getChildNodes();
        for (int i = 0; i < nl.getLength(); i++) {
            Node n = nl.item(i);
            if (n instanceof Element e && e.getTagName().equals(tag)) l.add(e);
        }
        return l;
    }

    /** The infoNode a writer stores for the given streams (DV's layout). */
    static String write(Iterable<StreamInfo> streams, String compression) {
        StringBuilder sb = new StringBuilder("<dv version=\"2.0\">\n    <node name=\"outInfo\" path=\"/outInfo/\">\n");
        for (StreamInfo s : streams) {
            String p = "/outInfo/" + s.id + "/";
            sb.append("        <node name=\"").append(s.id).append("\" path=\"").append(p).append("\">\n");
            attr(sb, 12, "compression", "string", compression);
            attr(sb, 12, "originalModuleName", "string", "aerkit");
            attr(sb, 12, "originalOutputName", "string", s.name);
            attr(sb, 12, "typeDescription", "string", description(s.type));
            attr(sb, 12, "typeIdentifier", "string", s.type);
            sb.append("            <node name=\"info\" path=\"").append(p).append("info/\">\n");
            if (s.sizeX > 0) attr(sb, 16, "sizeX", "int", Integer.toString(s.sizeX));
            if (s.sizeY > 0) attr(sb, 16, "sizeY", "int", Integer.toString(s.sizeY));
            attr(sb, 16, "source", "string", s.source);
            sb.append("            </node>\n        </node>\n");
        }
        return sb.append("    </node>\n</dv>\n").toString();
    }

    private static String description(String type) {
        return switch (type) {
            case "EVTS" -> "Array of events (polarity ON/OFF).";
            case "FRME" -> "Standard frame (8-bit image).";
            case "IMUS" -> "Inertial Measurement Unit data samples.";
            case "TRIG" -> "External triggers and special signals.";
            default -> "Custom data type output.";
        };
    }

    private static void attr(StringBuilder sb, int indent, String key, String type, String value) {
        sb.append(" ".repeat(indent)).append("<attr key=\"").append(key).append("\" type=\"").append(type).append("\">")
                .append(escape(value)).append("</attr>\n");
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
