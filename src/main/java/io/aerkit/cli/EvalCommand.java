package io.aerkit.cli;

import picocli.CommandLine.Command;

import java.util.concurrent.Callable;

/** {@code aerkit eval}: not implemented yet (its issue fills it in). */
@Command(name = "eval", mixinStandardHelpOptions = true, description = "Score results against ground truth.")
final class EvalCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("'eval' is not available in this build yet");
    }
}
