package io.aerkit.io.calib;

import org.snakeyaml.engine.v2.api.LoadSettings;
import org.snakeyaml.engine.v2.api.lowlevel.Compose;
import org.snakeyaml.engine.v2.exceptions.Mark;
import org.snakeyaml.engine.v2.exceptions.MarkedYamlEngineException;
import org.snakeyaml.engine.v2.exceptions.YamlEngineException;
import org.snakeyaml.engine.v2.nodes.MappingNode;
import org.snakeyaml.engine.v2.nodes.Node;
import org.snakeyaml.engine.v2.nodes.NodeTuple;
import org.snakeyaml.engine.v2.nodes.ScalarNode;
import org.snakeyaml.engine.v2.nodes.SequenceNode;
import org.xml.sax.Attributes;
import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParserFactory;
import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Optional;

/** Parses YAML (with OpenCV's {@code %YAML:1.0} dialect) and OpenCV FileStorage XML into {@link CalNode} trees. */
final class CalTrees {
    private CalTrees() { }

    /**
     * YAML as written by OpenCV's FileStorage, ROS's camera_calibration and Kalibr. OpenCV starts
     * with {@code %YAML:1.0}, which is not a valid YAML directive (YAML says {@code %YAML 1.0}): it is
     * blanked, keeping the line numbers. Tags such as {@code !!opencv-matrix} are kept on the nodes.
     */
    static CalNode yaml(String text, Path file) throws CalibrationFileException {
        String t = text;
        if (t.startsWith("%YAML:")) {
            int eol = t.indexOf('\n');
            t = eol < 0 ? "" : t.substring(eol);
        }
        Compose compose = new Compose(LoadSettings.builder().setLabel(file.toString()).build());
        Optional<Node> root;
        try {
            root = compose.composeString(t);
        } catch (MarkedYamlEngineException e) {
            int line = e.getProblemMark().map(m -> m.getLine() + 1).orElse(-1);
            throw new CalibrationFileException(file, line, "not valid YAML: " + e.getProblem(), e);
        } catch (YamlEngineException e) {
            throw new CalibrationFileException(file, -1, "not valid YAML: " + e.getMessage(), e);
        }
        if (root.isEmpty()) throw new CalibrationFileException(file, 1, "empty YAML document");
        return convert(root.get());
    }

    private static int line(Node n) {
        return n.getStartMark().map(Mark::getLine).orElse(-1) + 1;
    }

    private static String tag(Node n) {
        String v = n.getTag().getValue();
        // the schema's own tags (str, int, map, seq, ...) say nothing about the content's meaning
        if (v.startsWith("tag:yaml.org,2002:")) {
            String local = v.substring("tag:yaml.org,2002:".length());
            return switch (local) {
                case "str", "int", "float", "bool", "null", "map", "seq" -> "";
                default -> local;
            };
        }
        return v.startsWith("!") ? v.substring(1) : v;
    }

    private static CalNode convert(Node n) {
        if (n instanceof MappingNode m) {
            CalNode c = CalNode.map(line(n), tag(n));
            for (NodeTuple t : m.getValue()) {
                String key = t.getKeyNode() instanceof ScalarNode s ? s.getValue() : String.valueOf(t.getKeyNode());
                c.map.put(key, convert(t.getValueNode()));
            }
            return c;
        }
        if (n instanceof SequenceNode s) {
            CalNode c = CalNode.list(line(n), tag(n));
            for (Node x : s.getValue()) c.list.add(convert(x));
            return c;
        }
        return CalNode.scalar(line(n), tag(n), ((ScalarNode) n).getValue());
    }

    /**
     * OpenCV FileStorage XML: {@code <opencv_storage>} holding elements; an element with child
     * elements is a map, one with text only a scalar; {@code type_id="opencv-matrix"} becomes the tag.
     */
    static CalNode xml(String text, Path file) throws CalibrationFileException {
        SAXParserFactory f = SAXParserFactory.newInstance();
        Handler h = new Handler();
        try {
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            f.newSAXParser().parse(new InputSource(new StringReader(text)), h);
        } catch (SAXParseException e) {
            throw new CalibrationFileException(file, e.getLineNumber(), "not valid XML: " + e.getMessage(), e);
        } catch (SAXException | ParserConfigurationException | IOException e) {
            throw new CalibrationFileException(file, -1, "not valid XML: " + e.getMessage(), e);
        }
        return h.root;
    }

    private static final class Handler extends DefaultHandler {
        /** An open element: its name, type_id, line, text so far, and its map once it has a child element. */
        private static final class Open {
            final String name;
            final String tag;
            final int line;
            final StringBuilder text = new StringBuilder();
            CalNode node;

            Open(String name, String tag, int line) {
                this.name = name;
                this.tag = tag;
                this.line = line;
            }
        }

        private Locator locator;
        private final Deque<Open> open = new ArrayDeque<>();
        CalNode root;

        @Override public void setDocumentLocator(Locator l) { locator = l; }

        @Override
        public void startElement(String uri, String local, String qName, Attributes atts) {
            Open parent = open.peek();
            if (parent != null && parent.node == null) parent.node = CalNode.map(parent.line, parent.tag);
            String type = atts.getValue("type_id");
            open.push(new Open(qName, type == null ? "" : type, locator == null ? -1 : locator.getLineNumber()));
        }

        @Override
        public void characters(char[] ch, int start, int length) {
            if (!open.isEmpty()) open.peek().text.append(ch, start, length);
        }

        @Override
        public void endElement(String uri, String local, String qName) {
            Open e = open.pop();
            CalNode n = e.node != null ? e.node : CalNode.scalar(e.line, e.tag, e.text.toString().strip());
            if (open.isEmpty()) {
                root = n.kind == CalNode.Kind.MAP ? n : CalNode.map(e.line, "");
                if (n.kind != CalNode.Kind.MAP) root.map.put(e.name, n);
            } else {
                open.peek().node.map.put(e.name, n);
            }
        }
    }
}
