package io.aerkit.io.dvnet;

/**
 * How a live stream is read. Serializable, so a job's source (Flink's) carries it to its tasks.
 *
 * @param overflow        what happens when the chain is slower than the stream: {@link Overflow#BLOCK}
 *                        (default: the connection stops reading until the chain catches up; TCP then
 *                        holds the server back, and the server, DV or dv-processing, drops for a slow
 *                        client as it does), or {@link Overflow#DROP} (packets that find the queue full
 *                        are dropped here and counted as {@code live_overflow_packets} and
 *                        {@code live_overflow_events})
 * @param queuePackets    decoded packets queued per connection between the socket and the chain
 * @param reconnectSeconds after a lost connection, how long to keep retrying (back-off from 50 ms,
 *                        doubling to 1 s); 0: a lost connection ends the stream
 * @param stallSeconds    no byte for this long on a connection is a stalled peer (then as a lost connection)
 * @param mergeWaitMs     with several servers: how long a server that sent nothing may hold back the
 *                        others' data for time order
 */
public record LiveOptions(Overflow overflow, int queuePackets, double reconnectSeconds, double stallSeconds, double mergeWaitMs)
        implements java.io.Serializable {
    public enum Overflow {
        BLOCK, DROP;

        /** The option's word ({@code block} or {@code drop}, any case); else an error naming {@code option}. */
        public static Overflow parse(String word, String option) {
            return switch (word.toLowerCase(java.util.Locale.ROOT)) {
                case "block" -> BLOCK;
                case "drop" -> DROP;
                default -> throw new IllegalArgumentException(option + " must be block or drop, not '" + word + "'");
            };
        }
    }

    public static final LiveOptions DEFAULT = new LiveOptions(Overflow.BLOCK, 64, 5, 10, 20);

    public LiveOptions {
        if (queuePackets < 1) throw new IllegalArgumentException("the live queue must hold at least 1 packet, not " + queuePackets);
        if (!(reconnectSeconds >= 0)) throw new IllegalArgumentException("reconnect time must be >= 0 s, not " + reconnectSeconds);
        if (!(stallSeconds > 0)) throw new IllegalArgumentException("stall timeout must be > 0 s, not " + stallSeconds);
        if (!(mergeWaitMs >= 0)) throw new IllegalArgumentException("merge wait must be >= 0 ms, not " + mergeWaitMs);
    }

    public LiveOptions withOverflow(Overflow o) { return new LiveOptions(o, queuePackets, reconnectSeconds, stallSeconds, mergeWaitMs); }
    public LiveOptions withReconnectSeconds(double s) { return new LiveOptions(overflow, queuePackets, s, stallSeconds, mergeWaitMs); }
    public LiveOptions withStallSeconds(double s) { return new LiveOptions(overflow, queuePackets, reconnectSeconds, s, mergeWaitMs); }
    public LiveOptions withQueuePackets(int n) { return new LiveOptions(overflow, n, reconnectSeconds, stallSeconds, mergeWaitMs); }
}
