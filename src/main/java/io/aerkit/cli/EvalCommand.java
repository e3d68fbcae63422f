package io.aerkit.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** {@code aerkit eval}: scores results against ground truth, one subcommand per kind of result. */
@Command(name = "eval", mixinStandardHelpOptions = true, description = "Score results against ground truth.",
        subcommands = {EvalLinesCommand.class, EvalTracksCommand.class, EvalMarkersCommand.class, EvalSegmentsCommand.class})
final class EvalCommand implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
