package io.aerkit.io.dvnet;

/** The loopback tests' helpers, for tests in other packages. */
public final class DvLoopbackTestAccess {
    private DvLoopbackTestAccess() { }

    public static void awaitClients(DvStreamServer s, int n) throws InterruptedException { DvLoopbackTest.awaitClients(s, n); }
}
