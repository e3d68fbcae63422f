package io.aerkit.cli;

import picocli.CommandLine.Command;

import java.util.concurrent.Callable;

/** {@code aerkit simulate}: not implemented yet (its issue fills it in). */
@Command(name = "simulate", mixinStandardHelpOptions = true, description = "Generate a synthetic recording with exact ground truth.")
final class SimulateCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("'simulate' is not available in this build yet");
    }
}
