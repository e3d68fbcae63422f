package io.aerkit.cli;

import io.aerkit.io.dvnet.LiveOptions;
import picocli.CommandLine.Option;

import java.util.Locale;

/**
 * How a live input ({@code tcp://} or {@code unix:}, docs/formats.md "DV network streams") is
 * read: the options every command that reads live streams takes (run and view through
 * {@link LiveOption}, {@code aerkit flink} in its own module), as a picocli mixin.
 */
public final class LiveInputOptions {
    @Option(names = "--live-overflow", paramLabel = "block|drop", defaultValue = "block",
            description = {"Live input, when the chain is slower than the stream: block (default: stop reading until it catches up;",
                    "the server then drops for this client as it does for any slow client) or drop (drop packets here, counted",
                    "in summary.json's dropped as live_overflow_packets, ..._events)."})
    String overflow;

    @Option(names = "--reconnect-s", paramLabel = "SECONDS", defaultValue = "5",
            description = "Live input: keep retrying a lost connection this long, with back-off (0: a lost connection ends the stream; default: ${DEFAULT-VALUE}).")
    double reconnectSeconds;

    @Option(names = "--stall-s", paramLabel = "SECONDS", defaultValue = "10",
            description = "Live input: a server silent this long is stalled, handled as a lost connection (default: ${DEFAULT-VALUE}).")
    double stallSeconds;

    @Option(names = "--live-queue", paramLabel = "PACKETS", defaultValue = "64",
            description = "Live input: decoded packets queued per connection ahead of the chain (default: ${DEFAULT-VALUE}).")
    int queuePackets;

    /** The reading options; an IllegalArgumentException naming the option for a bad value. */
    public LiveOptions parse() {
        LiveOptions.Overflow o = LiveOptions.Overflow.parse(overflow, "--live-overflow");
        return new LiveOptions(o, queuePackets, reconnectSeconds, stallSeconds, LiveOptions.DEFAULT.mergeWaitMs());
    }

    /** The overflow policy as given, in lower case (summary.json's live "overflow"). */
    String overflowWord() { return overflow.toLowerCase(Locale.ROOT); }
}
