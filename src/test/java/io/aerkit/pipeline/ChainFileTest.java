package io.aerkit.pipeline;

import io.aerkit.filters.BackgroundActivityFilter;
import io.aerkit.filters.RefractoryFilter;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class ChainFileTest {
    private static FilterRegistry registry() {
        FilterRegistry r = new FilterRegistry();
        r.register(new FilterRegistry.Entry("refractory", "", RefractoryFilter.class, RefractoryFilter::new));
        r.register(new FilterRegistry.Entry("ba", "", BackgroundActivityFilter.class, BackgroundActivityFilter::new));
        return r;
    }

    @Test
    void roundTripKeepsOrderFlagsAndValues() {
        FilterRegistry r = registry();
        FilterChain c = r.chain("ba,refractory,refractory", List.of("refractory.periodUs=1234", "refractory-2.periodUs=77"));
        c.stages().get(1).setEnabled(false);
        String text = ChainFile.format(c);
        FilterChain back = ChainFile.parse(text, "chain.txt", r);
        assertEquals(3, back.size());
        assertEquals(List.of("ba", "refractory", "refractory-2"), back.stages().stream().map(FilterChain.Stage::label).toList());
        assertTrue(back.stages().get(0).enabled());
        assertFalse(back.stages().get(1).enabled());
        assertEquals("1234", back.stages().get(1).filter().parameters().get("periodUs").valueAsString());
        assertEquals("77", back.stages().get(2).filter().parameters().get("periodUs").valueAsString());
        assertEquals(c.stages().get(0).filter().parameters().values(), back.stages().get(0).filter().parameters().values());
        assertEquals(text, ChainFile.format(back));
    }

    /** A filter with a free-text parameter, to check escaping. */
    static final class Labeller extends AbstractEventFilter {
        final Parameter.StringParam label = params.stringParam("label", "a", "free text");
        Labeller() { super("labeller", "test"); }
        @Override protected void onInitialize(io.aerkit.event.SensorGeometry g) { }
        @Override public io.aerkit.event.EventPacket filterPacket(io.aerkit.event.EventPacket in) { return in; }
        @Override public void reset() { }
    }

    @Test
    void stringValuesSurviveNewlinesBackslashesAndEquals() {
        FilterRegistry r = registry();
        r.register(new FilterRegistry.Entry("labeller", "", Labeller.class, Labeller::new));
        FilterChain c = r.chain("labeller", List.of());
        String odd = "x = 1\\n\nsecond line\r";
        ((Labeller) c.stages().get(0).filter()).label.set(odd);
        FilterChain back = ChainFile.parse(ChainFile.format(c), "t", r);
        assertEquals(odd, ((Labeller) back.stages().get(0).filter()).label.get());
    }

    @Test
    void missingParametersKeepDefaultsAndCommentsAreIgnored() {
        FilterChain c = ChainFile.parse("# mine\n\n[refractory]\n  # none set\n", "x", registry());
        assertEquals("1000", c.stages().get(0).filter().parameters().get("periodUs").valueAsString());
        assertTrue(c.stages().get(0).enabled());
    }

    @Test
    void errorsNameSourceLineAndProblem() {
        FilterRegistry r = registry();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ChainFile.parse("[refractory]\nperiodUs = -5\n", "my.chain", r));
        assertTrue(e.getMessage().startsWith("my.chain, line 2: "), e.getMessage());
        assertTrue(e.getMessage().contains("periodUs"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ChainFile.parse("\n[nosuch]\n", "f", r));
        assertTrue(e.getMessage().startsWith("f, line 2: no filter named 'nosuch'"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ChainFile.parse("periodUs = 3\n", "f", r));
        assertTrue(e.getMessage().contains("line 1") && e.getMessage().contains("before the first"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ChainFile.parse("[refractory]\nenabled = maybe\n", "f", r));
        assertTrue(e.getMessage().contains("line 2") && e.getMessage().contains("true or false"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ChainFile.parse("[refractory]\njunk\n", "f", r));
        assertTrue(e.getMessage().contains("line 2"), e.getMessage());
    }

    /** Options of the whole chain (calib) stand before the first section; the chain itself ignores them. */
    @Test
    void chainOptionsBeforeTheFirstSection() {
        FilterChain c = new FilterChain(List.of(new RefractoryFilter()));
        String text = ChainFile.format(c, java.util.Map.of("calib", "cam/ost.yaml"));
        assertTrue(text.startsWith("# aerkit chain\ncalib = cam/ost.yaml\n"), text);
        assertEquals(java.util.Map.of("calib", "cam/ost.yaml"), ChainFile.options(text, "u.chain"));
        FilterChain back = ChainFile.parse(text, "u.chain", registry());
        assertEquals("refractory", back.stages().get(0).filter().name());
        assertEquals(java.util.Map.of(), ChainFile.options("[refractory]\nperiodUs = 3\n", "f"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ChainFile.options("# x\nlens = 3\n[roi]\n", "f"));
        assertTrue(e.getMessage().startsWith("f, line 2: before the first [filter] section only [calib] may be set"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> ChainFile.format(c, java.util.Map.of("lens", "x")));
    }
}
