package io.aerkit.cli;

import java.util.function.Supplier;

/**
 * Bad usage found by the library rather than by picocli: an unknown filter, parameter or scene, a
 * value outside its range. The CLI prints the library's message as it is and exits with 2.
 */
final class UsageException extends RuntimeException {
    UsageException(IllegalArgumentException cause) {
        super(cause.getMessage(), cause);
    }

    /** Runs {@code action}; an IllegalArgumentException from it is bad usage. */
    static <T> T check(Supplier<T> action) {
        try {
            return action.get();
        } catch (IllegalArgumentException e) {
            throw new UsageException(e);
        }
    }

    static void check(Runnable action) {
        check(() -> {
            action.run();
            return null;
        });
    }
}
