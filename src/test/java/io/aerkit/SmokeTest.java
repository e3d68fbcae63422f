package io.aerkit;
import org.junit.jupiter.api.Test;
class SmokeTest { @Test void ok() { org.junit.jupiter.api.Assertions.assertEquals(2, 1 + 1); } }
