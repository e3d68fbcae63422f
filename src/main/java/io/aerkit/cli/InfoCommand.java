package io.aerkit.cli;

import picocli.CommandLine.Command;

import java.util.concurrent.Callable;

/** {@code aerkit info}: not implemented yet (its issue fills it in). */
@Command(name = "info", mixinStandardHelpOptions = true, description = "Describe a recording (format, sensor, counts, time range).")
final class InfoCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("'info' is not available in this build yet");
    }
}
