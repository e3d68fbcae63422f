package io.aerkit.cli;

import picocli.CommandLine.Command;

import java.util.concurrent.Callable;

/** {@code aerkit convert}: not implemented yet (its issue fills it in). */
@Command(name = "convert", mixinStandardHelpOptions = true, description = "Convert a recording to another format.")
final class ConvertCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("'convert' is not available in this build yet");
    }
}
