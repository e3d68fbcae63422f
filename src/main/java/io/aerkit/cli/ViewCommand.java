package io.aerkit.cli;

import picocli.CommandLine.Command;

import java.util.concurrent.Callable;

/** {@code aerkit view}: not implemented yet (its issue fills it in). */
@Command(name = "view", mixinStandardHelpOptions = true, description = "Open the desktop event viewer.")
final class ViewCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("'view' is not available in this build yet");
    }
}
