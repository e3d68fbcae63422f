package io.aerkit.flink;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.net.ServerSocket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * A real standalone Flink session cluster on this machine: a JobManager and two TaskManagers,
 * each its own JVM started from Flink's entry points (StandaloneSessionClusterEntrypoint,
 * TaskManagerRunner) with the jars Maven resolved for this module's tests, every port bound to
 * 127.0.0.1. The job is submitted to its REST port by {@code aerkit flink --cluster} with a jar of
 * this module's classes (the aerkit core and its libraries are on the cluster's class path, as in
 * a Flink lib/ folder), and writes what {@code aerkit run} writes. The processes are stopped after the test, also when it fails.
 */
class StandaloneClusterTest {
    @TempDir
    static Path tmp;
    static final List<Process> processes = new ArrayList<>();
    static int restPort;

    @BeforeAll
    static void startCluster() throws Exception {
        Path conf = Files.createDirectories(tmp.resolve("conf"));
        int rpc = freePort();
        restPort = freePort();
        Files.writeString(conf.resolve("config.yaml"), String.join("\n",
                "jobmanager.rpc.address: 127.0.0.1",
                "jobmanager.rpc.port: " + rpc,
                "jobmanager.bind-host: 127.0.0.1",
                "rest.address: 127.0.0.1",
                "rest.bind-address: 127.0.0.1",
                "rest.port: " + restPort,
                "blob.server.port: " + freePort(),
                "taskmanager.host: 127.0.0.1",
                "taskmanager.bind-host: 127.0.0.1",
                "taskmanager.rpc.port: 0",
                "taskmanager.data.port: 0",
                "taskmanager.numberOfTaskSlots: 1",
                "taskmanager.cpu.cores: 1",
                "taskmanager.memory.framework.heap.size: 64m",
                "taskmanager.memory.task.heap.size: 320m",
                "taskmanager.memory.managed.size: 16m",
                "taskmanager.memory.framework.off-heap.size: 64m",
                "taskmanager.memory.task.off-heap.size: 0m",
                "taskmanager.memory.network.min: 32m",
                "taskmanager.memory.network.max: 32m",
                "taskmanager.memory.jvm-metaspace.size: 192m",
                "taskmanager.memory.jvm-overhead.min: 64m",
                "taskmanager.memory.jvm-overhead.max: 64m",
                "jobmanager.memory.process.size: 768m",
                // OpenCV's native library and its loader from the cluster's class path: loaded once per TaskManager JVM
                "classloader.parent-first-patterns.additional: org.opencv.;nu.pattern.;io.aerkit.marker.OpenCvNative",
                "parallelism.default: 2", ""));
        // OpenCV's loader (nu.pattern) says at FINEST each time it loads the native library: counted in the TaskManagers' logs
        Files.writeString(conf.resolve("jul.properties"), String.join("\n", "handlers=java.util.logging.ConsoleHandler",
                "java.util.logging.ConsoleHandler.level=FINEST", ".level=WARNING", "nu.pattern.level=FINEST", ""));
        String cp = clusterClassPath();
        processes.add(start("jobmanager", cp, conf, "-Xmx384m", "org.apache.flink.runtime.entrypoint.StandaloneSessionClusterEntrypoint"));
        for (int i = 1; i <= 2; i++) {
            processes.add(start("taskmanager-" + i, cp, conf, "-Xmx400m", "org.apache.flink.runtime.taskexecutor.TaskManagerRunner",
                    "-XX:MaxDirectMemorySize=160m", "-Djava.util.logging.config.file=" + conf.resolve("jul.properties")));
        }
        awaitTaskManagers(2, Duration.ofSeconds(90));
    }

    @AfterAll
    static void stopCluster() throws InterruptedException {
        for (Process p : processes) p.destroy();
        for (Process p : processes) {
            if (!p.waitFor(15, java.util.concurrent.TimeUnit.SECONDS)) p.destroyForcibly().waitFor();
        }
    }

    @Test
    void aJobSubmittedToTheClusterWritesWhatAerkitRunWrites() throws Exception {
        Path rec = Recordings.generate(tmp.resolve("rec"), 0.3);
        Path runOut = tmp.resolve("run");
        Recordings.aerkit("run", rec.toString(), "--chain", FlinkJobTest.CHAIN, "--out", runOut.toString(), "--jobs", "1", "--no-plots");
        Path out = tmp.resolve("flink");
        Path jar = jobJar(tmp.resolve("aerkit-flink-test-job.jar"));
        // submitted as `aerkit flink --cluster HOST:PORT` does it
        java.io.StringWriter text = new java.io.StringWriter();
        int code = FlinkMain.execute(new String[]{"--cluster", "127.0.0.1:" + restPort, "--jar", jar.toString(), "--input", rec.toString(),
                "--chain", FlinkJobTest.CHAIN, "--out", out.toString(), "--parallelism", "2", "--checkpoint-ms", "500"},
                new java.io.PrintWriter(text, true), new java.io.PrintWriter(text, true));
        assertEquals(0, code, text::toString);
        assertTrue(text.toString().contains("3 recordings, 0 failed"), text::toString);
        Recordings.assertSameOutputs(runOut, out);
        String tms = get("/taskmanagers");
        assertEquals(2, count(tms, "\"id\""), "two task managers: " + tms);
        assertTrue(tms.contains("127.0.0.1"), "task managers on loopback: " + tms);
    }

    /**
     * Two jobs of the OpenCV-using tracker (icp, on two recordings of the rotating star with frames)
     * on the same cluster: both write what aerkit run writes, and each TaskManager loaded OpenCV's
     * native library at most once, however many of the jobs' tasks it ran.
     */
    @Test
    void openCvLoadsOncePerTaskManagerOverTwoJobs() throws Exception {
        Path rec = Files.createDirectories(tmp.resolve("stars"));
        Recordings.aerkit("simulate", "rotating-star", "--out", rec.resolve("a.aedat4").toString(), "--truth", tmp.resolve("star.json").toString(),
                "--duration", "0.4");
        Files.copy(rec.resolve("a.aedat4"), rec.resolve("b.aedat4"));
        Path runOut = tmp.resolve("stars-run");
        Recordings.aerkit("run", rec.toString(), "--chain", "icp", "--out", runOut.toString(), "--jobs", "1", "--no-plots");
        // this job jar holds OpenCV (and its loader) too, as aerkit-flink-job.jar does: without the
        // parent-first patterns each job's class loader would load the classes and the native
        // library again, so a TaskManager that ran tasks of both jobs would count two loads
        Path jar = jobJar(tmp.resolve("aerkit-flink-test-job-2.jar"), org.opencv.core.Core.class, io.aerkit.marker.OpenCvNative.class);
        for (int job = 1; job <= 2; job++) {
            Path out = tmp.resolve("stars-flink-" + job);
            java.io.StringWriter text = new java.io.StringWriter();
            int code = FlinkMain.execute(new String[]{"--cluster", "127.0.0.1:" + restPort, "--jar", jar.toString(), "--input", rec.toString(),
                    "--chain", "icp", "--out", out.toString(), "--parallelism", "2"}, new java.io.PrintWriter(text, true), new java.io.PrintWriter(text, true));
            assertEquals(0, code, text::toString);
            Recordings.assertSameOutputs(runOut, out);
            assertTrue(Files.size(out.resolve("a.aedat4/tracks.txt")) > 100, "tracks were written");
        }
        int total = 0;
        for (int i = 1; i <= 2; i++) {
            int loads = count(Files.readString(tmp.resolve("taskmanager-" + i + ".log")), "loaded from extracted copy");
            assertTrue(loads <= 1, "taskmanager-" + i + " loaded OpenCV " + loads + " times");
            total += loads;
        }
        assertTrue(total >= 1, "OpenCV was loaded by a TaskManager (its loader's log line was seen): " + tail());
    }

    /** The class path of the cluster's JVMs: what Maven resolved for this test, without this module's own classes (they come in the job jar). */
    static String clusterClassPath() {
        List<String> keep = new ArrayList<>();
        for (String e : System.getProperty("java.class.path").split(File.pathSeparator)) {
            Path p = Path.of(e);
            if (p.endsWith("classes") || p.endsWith("test-classes")) continue;
            if (p.getFileName().toString().startsWith("surefire")) continue;
            keep.add(e);
        }
        return String.join(File.pathSeparator, keep);
    }

    /**
     * A jar of this module's classes (the job's code), and of every class of the jars or folders
     * that hold {@code alsoFrom} (their META-INF left out), as a job jar that bundles its libraries.
     */
    static Path jobJar(Path jar, Class<?>... alsoFrom) throws IOException {
        java.util.Set<String> names = new java.util.HashSet<>();
        try (OutputStream os = Files.newOutputStream(jar); JarOutputStream j = new JarOutputStream(os)) {
            List<Class<?>> sources = new ArrayList<>(List.of(FlinkJob.class));
            sources.addAll(List.of(alsoFrom));
            for (Class<?> c : sources) {
                Path where = Path.of(c.getProtectionDomain().getCodeSource().getLocation().getPath());
                if (Files.isDirectory(where)) {
                    try (Stream<Path> s = Files.walk(where)) {
                        for (Path p : (Iterable<Path>) s.filter(Files::isRegularFile)::iterator) {
                            String name = where.relativize(p).toString().replace(File.separatorChar, '/');
                            if (!names.add(name)) continue;
                            j.putNextEntry(new JarEntry(name));
                            Files.copy(p, j);
                            j.closeEntry();
                        }
                    }
                } else {
                    try (java.util.jar.JarFile in = new java.util.jar.JarFile(where.toFile())) {
                        for (JarEntry e : (Iterable<JarEntry>) in.stream()::iterator) {
                            if (e.isDirectory() || e.getName().startsWith("META-INF/") || otherPlatformsNative(e.getName())
                                    || !names.add(e.getName())) continue;
                            j.putNextEntry(new JarEntry(e.getName()));
                            try (java.io.InputStream is = in.getInputStream(e)) {
                                is.transferTo(j);
                            }
                            j.closeEntry();
                        }
                    }
                }
            }
        }
        return jar;
    }

    /**
     * A native library of another platform than this JVM's (OpenCV's jar holds seven, 280 MB):
     * left out of the test's job jar, which need not be shipped twice at that size. (A resource
     * the job jar lacks is still found on the cluster's class path.)
     */
    static boolean otherPlatformsNative(String name) {
        if (!(name.endsWith(".so") || name.endsWith(".dylib") || name.endsWith(".dll"))) return false;
        String os = System.getProperty("os.name").toLowerCase(java.util.Locale.ROOT);
        String arch = System.getProperty("os.arch");
        String osKey = os.contains("win") ? "/windows/" : os.contains("mac") ? "/osx/" : "/linux/";
        String archKey = arch.equals("amd64") || arch.equals("x86_64") ? "x86_64/" : arch.equals("aarch64") ? "ARMv8/" : arch + "/";
        return !(name.contains(osKey) && name.contains(osKey + archKey));
    }

    static Process start(String name, String cp, Path conf, String heap, String mainClass, String... jvm) throws IOException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add(heap);
        cmd.addAll(List.of(jvm));
        Path tmpDir = Files.createDirectories(tmp.resolve(name + "-tmp"));
        cmd.add("-Djava.io.tmpdir=" + tmpDir);
        cmd.add("-Djava.awt.headless=true");
        cmd.addAll(List.of("-cp", cp, mainClass, "--configDir", conf.toString()));
        Path log = tmp.resolve(name + ".log");
        return new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
    }

    static void awaitTaskManagers(int n, Duration timeout) throws Exception {
        long end = System.nanoTime() + timeout.toNanos();
        String last = "";
        while (System.nanoTime() < end) {
            for (Process p : processes) {
                if (!p.isAlive()) fail("a cluster process exited with " + p.exitValue() + "; logs in " + tmp + ": " + tail());
            }
            try {
                last = get("/taskmanagers");
                if (count(last, "\"id\"") >= n) return;
            } catch (IOException e) {
                last = e.toString();
            }
            Thread.sleep(500);
        }
        fail("the cluster did not offer " + n + " task managers within " + timeout + ": " + last + "; " + tail());
    }

    static String tail() {
        StringBuilder sb = new StringBuilder();
        try (Stream<Path> s = Files.list(tmp)) {
            for (Path p : (Iterable<Path>) s.filter(f -> f.toString().endsWith(".log"))::iterator) {
                List<String> lines = Files.readAllLines(p);
                sb.append("\n--- ").append(p.getFileName()).append('\n');
                for (String l : lines.subList(Math.max(0, lines.size() - 15), lines.size())) sb.append(l).append('\n');
            }
        } catch (IOException e) {
            sb.append(e);
        }
        return sb.toString();
    }

    static String get(String path) throws IOException, InterruptedException {
        HttpResponse<String> r = HttpClient.newHttpClient().send(
                HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + restPort + path)).timeout(Duration.ofSeconds(5)).build(),
                HttpResponse.BodyHandlers.ofString());
        if (r.statusCode() != 200) throw new IOException(path + ": HTTP " + r.statusCode() + " " + r.body());
        return r.body();
    }

    static int count(String s, String what) {
        int n = 0;
        for (int i = s.indexOf(what); i >= 0; i = s.indexOf(what, i + 1)) n++;
        return n;
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }
}
