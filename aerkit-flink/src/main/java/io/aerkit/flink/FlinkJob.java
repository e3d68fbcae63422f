package io.aerkit.flink;

import io.aerkit.camera.CameraCalibration;
import io.aerkit.cli.ReplayParts;
import io.aerkit.io.dvnet.LiveOptions;
import org.apache.flink.api.common.eventtime.WatermarkStrategy;
import org.apache.flink.api.common.typeinfo.TypeInformation;
import org.apache.flink.streaming.api.datastream.DataStream;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;

import java.nio.file.Path;
import java.util.List;
import java.util.function.UnaryOperator;

/**
 * The aerkit job: recordings source → keyed by recording → chain operator → result-file sink.
 * Parallel across recordings (the source's readers and the operator's subtasks take different
 * recordings), each recording in time order on one subtask.
 */
public final class FlinkJob {
    private FlinkJob() { }

    /**
     * What a job runs: recordings and live DV streams (addresses; {@code live}, how they are
     * read), the chain (in ChainFile form), where results go.
     */
    public record Spec(List<ReplayParts.Input> inputs, List<String> streams, LiveOptions live, String chainText, Path out,
                       int packetEvents, CameraCalibration calibration) {
        /** Recordings only. */
        public Spec(List<ReplayParts.Input> inputs, String chainText, Path out, int packetEvents, CameraCalibration calibration) {
            this(inputs, List.of(), LiveOptions.DEFAULT, chainText, out, packetEvents, calibration);
        }

        /** Streams read with the default live options but {@code reconnectSeconds}. */
        public Spec(List<ReplayParts.Input> inputs, List<String> streams, double reconnectSeconds, String chainText, Path out,
                    int packetEvents, CameraCalibration calibration) {
            this(inputs, streams, LiveOptions.DEFAULT.withReconnectSeconds(reconnectSeconds), chainText, out, packetEvents, calibration);
        }
    }

    /** Adds the job to {@code env}. */
    public static void build(StreamExecutionEnvironment env, Spec spec) {
        build(env, spec, UnaryOperator.identity());
    }

    /** The same, with {@code tap} between the source and the chain (tests inject failures there). */
    public static void build(StreamExecutionEnvironment env, Spec spec, UnaryOperator<DataStream<Chunk>> tap) {
        if (spec.inputs().isEmpty() && spec.streams().isEmpty()) throw new IllegalArgumentException("no recordings to run");
        RecordingSource source = new RecordingSource(spec.inputs(), spec.streams(), spec.live(), spec.packetEvents(), spec.calibration());
        DataStream<Chunk> chunks = env.fromSource(source,
                WatermarkStrategy.<Chunk>forMonotonousTimestamps().withTimestampAssigner((c, t) -> c.timeUs), "aerkit recordings");
        if (env.getParallelism() > RecordingSource.MAX_PARALLELISM) {
            throw new IllegalArgumentException("parallelism " + env.getParallelism() + ": at most " + RecordingSource.MAX_PARALLELISM);
        }
        // No shuffle between the source and the chain: a reader's chunks carry a key of its own
        // subtask (Chunk.route), so the keyed chain operator runs in the same task as the reader,
        // chained to it, and records are handed over as objects (object reuse: nothing downstream
        // keeps a record it was given) instead of being serialised and sent.
        env.setMaxParallelism(RecordingSource.MAX_PARALLELISM);
        env.getConfig().enableObjectReuse();
        org.apache.flink.streaming.api.datastream.DataStreamUtils.reinterpretAsKeyedStream(tap.apply(chunks), c -> c.route,
                        org.apache.flink.api.common.typeinfo.Types.INT)
                .transform("aerkit chain", TypeInformation.of(Rows.class), new ChainOperator(spec.chainText(),
                        ReplayParts.settingsDigest(spec.chainText(), new io.aerkit.io.ReadOptions(spec.packetEvents(), 0), spec.calibration())))
                .uid("aerkit-chain")
                .sinkTo(new ResultSink(spec.out())).name("aerkit result files").uid("aerkit-result-files");
    }
}
