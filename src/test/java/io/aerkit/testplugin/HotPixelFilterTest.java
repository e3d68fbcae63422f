package io.aerkit.testplugin;

import io.aerkit.pipeline.EventFilter;
import io.aerkit.pipeline.EventFilterContractTest;
import org.junit.jupiter.api.Test;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The worked example of docs/plugins.md, kept here so that the suite runs it: it passes the whole
 * contract, and the guide shows exactly this source (with the package org.example.aerkit).
 */
class HotPixelFilterTest extends EventFilterContractTest {
    @Override
    protected EventFilter newFilter() { return new HotPixelFilter(); }

    @Test
    void theGuideShowsThisSource() throws Exception {
        String src = Files.readString(Path.of("src/test/java/io/aerkit/testplugin/HotPixelFilter.java"));
        String body = src.substring(src.indexOf('\n') + 1);
        String guide = Files.readString(Path.of("docs/plugins.md"));
        assertTrue(guide.contains("package org.example.aerkit;\n" + body),
                "docs/plugins.md's worked example differs from src/test/java/io/aerkit/testplugin/HotPixelFilter.java");
    }
}
