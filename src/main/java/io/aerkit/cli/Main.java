package io.aerkit.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.nio.file.NoSuchFileException;

/**
 * The {@code aerkit} command line. Each subcommand lives in its own class and stays thin: it
 * parses arguments and calls the library. Errors print one line on stderr (a stack trace only
 * with {@code --debug}); exit codes: 0 success, 1 failure, 2 bad usage.
 */
@Command(name = "aerkit", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
        description = "Event-camera recordings, filters and algorithms.",
        subcommands = {InfoCommand.class, RunCommand.class, ConvertCommand.class, SimulateCommand.class,
                EvalCommand.class, BenchCommand.class, ViewCommand.class, CommandLine.HelpCommand.class})
public final class Main implements Runnable {
    /** Declared for the help and the parser; picocli resets it while parsing, so the handler reads {@link #debug}. */
    @Option(names = "--debug", scope = CommandLine.ScopeType.INHERIT, description = "Show stack traces of errors.")
    static boolean debugOption;

    /** True when the arguments hold {@code --debug} (found before parsing, wherever it stands). */
    static boolean debug;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    public static void main(String[] args) {
        System.exit(execute(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /** Runs the CLI with the given streams and returns the exit code (used by tests). */
    public static int execute(String[] args, PrintWriter out, PrintWriter err) {
        debug = false;
        for (String a : args) if (a.equals("--debug")) debug = true;
        CommandLine cl = new CommandLine(new Main());
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((ex, cmd, parsed) -> {
            Throwable t = ex;
            if (debug) t.printStackTrace(err);
            err.println("aerkit " + cmd.getCommandName() + ": " + message(t));
            err.flush();
            // an option a format does not take, an unknown filter, parameter or scene: bad usage, like an unknown option
            return t instanceof io.aerkit.io.FormatOptionException || t instanceof UsageException ? 2 : 1;
        });
        cl.setParameterExceptionHandler((ex, a) -> {
            err.println("aerkit: " + ex.getMessage());
            err.println("Try 'aerkit " + (ex.getCommandLine().getCommandName().equals("aerkit") ? "" : ex.getCommandLine().getCommandName() + " ") + "--help'.");
            err.flush();
            return 2;
        });
        int code = cl.execute(args);
        out.flush();
        err.flush();
        return code;
    }

    /** One readable line for an exception. */
    static String message(Throwable t) {
        if (t instanceof NoSuchFileException n) {
            // an output in a folder that does not exist fails the same way: say which it is
            java.nio.file.Path parent = n.getFile() == null ? null : java.nio.file.Path.of(n.getFile()).toAbsolutePath().getParent();
            boolean noFolder = parent != null && !java.nio.file.Files.isDirectory(parent);
            return n.getFile() + ": no such file" + (noFolder ? " (its folder " + parent + " does not exist)" : "");
        }
        if (t instanceof java.nio.file.AccessDeniedException a) return a.getFile() + ": permission denied";
        String m = t.getMessage();
        if (m == null || m.isBlank()) m = t.getClass().getSimpleName();
        return m.replace('\n', ' ');
    }

    /** Version from the jar manifest, else the build's. */
    public static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            String v = Main.class.getPackage().getImplementationVersion();
            return new String[]{"aerkit " + (v != null ? v : VERSION) + " (Java " + System.getProperty("java.version") + ")"};
        }
    }

    public static final String VERSION = "0.1.0";
}
