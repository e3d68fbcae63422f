package io.aerkit.flink;

import io.aerkit.cli.ReplayParts;
import io.aerkit.io.ReadOptions;
import io.aerkit.io.dvnet.LiveOptions;
import io.aerkit.pipeline.ChainFile;
import io.aerkit.pipeline.FilterChain;
import io.aerkit.pipeline.FilterRegistry;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code aerkit flink}: the chain over a directory of recordings as a Flink job, on a local
 * MiniCluster or ({@code --cluster HOST:PORT}) submitted with its jar to a running Flink cluster.
 * Thin: it builds the chain and the inputs as {@code aerkit run} does and hands them to {@link FlinkJob}.
 */
@Command(name = "flink", mixinStandardHelpOptions = true,
        description = {"Replay recordings through a filter chain as an Apache Flink job: one recording per task at a time, in parallel across recordings.",
                "Writes per recording the folder `aerkit run` writes (result files and summary.json; no plots or renders)."})
public final class FlinkMain implements Callable<Integer> {
    @Option(names = {"-i", "--input"}, required = true, description = {"Recording, directory (searched recursively) or glob; repeatable. Every task manager must see the same paths.",
            "Or a live DV network stream, one camera: tcp://HOST:PORT or unix:/path (several servers of it: tcp://h:7777,tcp://h:7778)."})
    List<String> inputs = new ArrayList<>();

    @CommandLine.Mixin
    io.aerkit.cli.LiveInputOptions liveInput = new io.aerkit.cli.LiveInputOptions();

    @Option(names = {"-c", "--chain"}, description = "Comma-separated filter names (default: ${DEFAULT-VALUE}).", defaultValue = "elised")
    String chain;

    @Option(names = "--chain-file", description = "Chain file (see docs/viewer.md); --set applies after it.")
    Path chainFile;

    @Option(names = "--set", description = "Set a parameter: filter.param=value (repeatable).")
    List<String> settings = new ArrayList<>();

    @Option(names = {"-o", "--out"}, description = "Output folder, one sub-folder per recording (default: ${DEFAULT-VALUE}).", defaultValue = "out")
    Path out;

    @Option(names = {"-p", "--parallelism"}, description = "Parallel tasks (default: ${DEFAULT-VALUE}).", defaultValue = "1")
    int parallelism;

    @Option(names = "--packet-events", description = "Events per packet (default: ${DEFAULT-VALUE}, as aerkit run).", defaultValue = "65536")
    int packetEvents;

    @Option(names = "--checkpoint-ms", description = "Checkpoint interval in ms; 0: no checkpoints (default: ${DEFAULT-VALUE}).", defaultValue = "10000")
    long checkpointMs;

    @Option(names = "--cluster", paramLabel = "HOST:PORT", description = "Submit to this Flink cluster's REST endpoint instead of a local MiniCluster.")
    String cluster;

    @Option(names = "--jar", description = "The job jar to ship to the cluster (default: aerkit-flink-job.jar, from -Daerkit.flink.jobJar or beside this class).")
    Path jar;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    public static void main(String[] args) {
        System.exit(execute(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    public static int execute(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new FlinkMain());
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((e, c, p) -> {
            c.getErr().println("aerkit flink: " + ReplayParts.message(rootCause(e)));
            return 1;
        });
        return cl.execute(args);
    }

    private static Throwable rootCause(Throwable t) {
        Throwable c = t;
        while (c.getCause() != null && c.getCause() != c && (c.getMessage() == null || c instanceof java.util.concurrent.ExecutionException
                || c.getClass().getName().startsWith("org.apache.flink."))) c = c.getCause();
        return c;
    }

    @Override
    public Integer call() throws Exception {
        PrintWriter o = spec.commandLine().getOut();
        if (parallelism < 1) throw new CommandLine.ParameterException(spec.commandLine(), "--parallelism must be at least 1, got " + parallelism);
        FilterRegistry registry = FilterRegistry.discover();
        FilterChain fc;
        if (chainFile != null) {
            fc = ChainFile.parse(Files.readString(chainFile), chainFile.toString(), registry);
            for (String s : settings) FilterRegistry.applySetting(fc, s);
        } else {
            try {
                fc = registry.chain(chain, settings);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.ParameterException(spec.commandLine(), e.getMessage());
            }
        }
        List<String> files = new ArrayList<>();
        List<String> streams = new ArrayList<>();
        for (String i : inputs) (RecordingSource.isStream(i) ? streams : files).add(i);
        List<ReplayParts.Input> in = files.isEmpty() ? List.of() : ReplayParts.expand(files);
        LiveOptions live;
        try {
            live = liveInput.parse();
        } catch (IllegalArgumentException e) {
            throw new CommandLine.ParameterException(spec.commandLine(), e.getMessage());
        }
        FlinkJob.Spec job = new FlinkJob.Spec(in, streams, live, ChainFile.format(fc), out.toAbsolutePath(),
                new ReadOptions(packetEvents, 0).maxEvents(), null);
        List<String> folders = new ArrayList<>();
        for (ReplayParts.Input i : in) folders.add(i.relativeName());
        for (String a : streams) folders.add(RecordingSource.folderName(a));
        Configuration conf = new Configuration();
        // a failure that repeats (a result file gone, a full disk) must end the command, not restart
        // it forever as Flink's default (exponential delay, unbounded attempts) would
        conf.set(org.apache.flink.configuration.RestartStrategyOptions.RESTART_STRATEGY, "fixed-delay");
        conf.set(org.apache.flink.configuration.RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_ATTEMPTS, 3);
        conf.set(org.apache.flink.configuration.RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_DELAY, java.time.Duration.ofSeconds(1));
        StreamExecutionEnvironment env;
        if (cluster == null) {
            env = StreamExecutionEnvironment.createLocalEnvironment(parallelism, conf);
        } else {
            int colon = cluster.lastIndexOf(':');
            if (colon <= 0) throw new CommandLine.ParameterException(spec.commandLine(), "--cluster wants HOST:PORT (the REST port, 8081 by default), got " + cluster);
            Path j = jar != null ? jar : defaultJar();
            if (!Files.isRegularFile(j)) throw new CommandLine.ParameterException(spec.commandLine(), j + ": no such job jar (build it: mvn -f aerkit-flink/pom.xml package, or give --jar)");
            env = StreamExecutionEnvironment.createRemoteEnvironment(cluster.substring(0, colon), Integer.parseInt(cluster.substring(colon + 1)), conf, j.toString());
            env.setParallelism(parallelism);
        }
        if (checkpointMs > 0) env.enableCheckpointing(checkpointMs);
        FlinkJob.build(env, job);
        long t0 = System.nanoTime();
        org.apache.flink.api.common.JobExecutionResult r = env.execute("aerkit " + fc.stages().stream().map(s -> s.label()).toList()
                + " over " + folders.size() + " recordings");
        double secs = (System.nanoTime() - t0) / 1e9;
        double jobSecs = r.getNetRuntime() / 1e3;
        long events = 0;
        int failed = 0;
        int truncated = 0;
        for (String folder : folders) {
            Path s = job.out().resolve(folder).resolve("summary.json");
            Object parsed = Files.isRegularFile(s) ? io.aerkit.io.Json.parse(Files.readString(s), s.toString()) : null;
            if (!(parsed instanceof java.util.Map<?, ?> m)) {
                failed++;
                o.printf(Locale.ROOT, "%-48s no summary.json%n", folder);
                continue;
            }
            Object st = m.get("status");
            if ("failed".equals(st)) failed++;
            if ("truncated".equals(st)) truncated++;
            if (m.get("events") instanceof Number n) events += n.longValue();
            o.printf(Locale.ROOT, "%-48s %-10s %,14d%s%n", folder, st, m.get("events") instanceof Number n ? n.longValue() : 0,
                    m.get("error") != null ? "  " + m.get("error") : "");
        }
        o.printf(Locale.ROOT, "%d recordings, %d failed, %d truncated, %,d events in %.2f s (the job itself %.2f s: %.2f M events/s) with parallelism %d; results in %s%n",
                folders.size(), failed, truncated, events, secs, jobSecs, events / jobSecs / 1e6, parallelism, job.out());
        return failed > 0 ? 1 : 0;
    }

    private static Path defaultJar() throws Exception {
        String p = System.getProperty("aerkit.flink.jobJar");
        if (p != null) return Path.of(p);
        Path here = Path.of(FlinkMain.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        return (Files.isDirectory(here) ? here.getParent() : here.getParent()).resolve("aerkit-flink-job.jar");
    }
}
